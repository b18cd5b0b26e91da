#include "core/sampler.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/exact_count.hpp"
#include "core/fresh_memory.hpp"
#include "core/parallel_for.hpp"
#include "core/tiling.hpp"

namespace stipple {

namespace {

double rootArea(const SamplingDomain& domain) { return triangleArea(rootTile(domain.referenceSize)); }

// F_{2L+Offset} for every level L, clamped at F_93 (the deepest level never subdivides).
template <int Offset>
constexpr std::array<uint64_t, kDeepestLevel + 1> fibonacciByLevel() {
  std::array<uint64_t, kDeepestLevel + 1> t{};
  for (int level = 0; level <= kDeepestLevel; ++level)
    t[static_cast<size_t>(level)] = fibonacci(std::min(2 * level + Offset, kLargestFibonacciIndex));
  return t;
}

// Values a triangle's descendants can take (section 5, tightened): a point
// born below a level-L triangle t gets t's digits plus a non-zero pair of
// level L+1 or deeper, so its value is at least t.value + F_{2L+2}; and every
// descendant but t's own point child (level L+1) is at least t.value + F_{2L+4}.
// The doc prunes on F_{2L+2} alone; adding t.value (up to another F_{2L+2})
// prunes the same points, exactly, while visiting fewer triangles.
struct DescendantValues {
  static constexpr auto kF2L2 = fibonacciByLevel<2>(), kF2L4 = fibonacciByLevel<4>();
  // Integer sums rounded once to double: rounding is monotone, so a descendant
  // value v >= bound gives double(v) >= double(bound), and a pruned triangle
  // never holds a point the emission test double(v) < m·I would accept.
  static double anyPoint(const Tile& t) { return static_cast<double>(t.value + kF2L2[t.level]); }
  static double belowPointChild(const Tile& t) { return static_cast<double>(t.value + kF2L4[t.level]); }
};

// The prune decision: what a triangle's bound says about its descendants.
struct PruneDecision {
  enum Verdict { Prune, PointChildOnly, Subdivide };
  double magnitude;

  Verdict operator()(const Tile& t, float bound) const {
    const double reach = magnitude * bound;
    if (reach < DescendantValues::anyPoint(t)) return Prune;
    if (reach < DescendantValues::belowPointChild(t)) return PointChildOnly;
    return Subdivide;
  }
};

// Points whose pixel is on its way to the cache: sparse points miss the cache
// on every pixel, so each waits in a short queue, its pixel prefetched, while
// the traversal goes on. First in, first out, so the output order is unchanged.
class PrefetchQueue {
 public:
  struct WaitingPoint {
    Vec2 position;
    const float* pixel;
    uint64_t value;
    uint8_t level, dir;
    uint16_t digits;
  };

  // Queues `w`, deciding the point that waited longest once the queue is full.
  template <class Decide>
  void push(const WaitingPoint& w, Decide&& decide) {
    __builtin_prefetch(w.pixel);
    WaitingPoint& slot = queue_[queued_ % kQueue];
    if (queued_ >= kQueue) decide(slot);
    slot = w;
    ++queued_;
  }

  template <class Decide>
  void drain(Decide&& decide) {
    for (size_t i = queued_ - std::min(queued_, kQueue); i < queued_; ++i) decide(queue_[i % kQueue]);
    queued_ = 0;
  }

 private:
  static constexpr size_t kQueue = 16;
  std::array<WaitingPoint, kQueue> queue_{};
  size_t queued_ = 0;  // points ever queued; those decided are queued - min(queued, kQueue)
};

// One band's depth-first traversal: the prune decision on every triangle, the
// prefetch queue on every point that needs its pixel.
struct Traversal {
  Traversal(const MaxPyramid& map, double m, Vec2 mapOrigin, double top, double bottom, std::vector<Sample>& output,
            SamplingStats& counters)
      : importance(map), magnitude(m), origin(mapOrigin), bandTop(top), bandBottom(bottom), out(output),
        stats(counters), prune{m} {}

  const MaxPyramid& importance;
  double magnitude;
  Vec2 origin;
  double bandTop, bandBottom;  // rows [bandTop, bandBottom) of the map: this traversal's share
  std::vector<Sample>& out;
  SamplingStats& stats;
  PruneDecision prune;
  PrefetchQueue waiting;

  struct Pending {
    Tile tile;      // its p1 is the first corner
    Vec2 p2, p3;    // the other corners, computed once
    float bound;    // upper bound of I over the triangle
    TriangleVertices corners() const { return {tile.p1, p2, p3}; }
  };

  // A triangle child t of a triangle with bound `parentBound`: pruned, or its
  // point child tested at once (when nothing deeper can pass), or pushed to be
  // subdivided. A child's bound never exceeds its parent's, so the parent's
  // bound rejects most deepest-level children before any geometry is computed.
  bool worthSubdividing(const Tile& t, float parentBound, Pending& pending) {
    const PruneDecision::Verdict byParent = prune(t, parentBound);
    if (byParent == PruneDecision::Prune) return false;
    if (t.level >= kDeepestLevel) {
      stats.depthLimitReached = true;
      return false;
    }
    if (byParent == PruneDecision::PointChildOnly) {
      // The point child at most: its pixel decides, so t's own bound is not needed.
      testPointChildOnly(t, parentBound);
      return false;
    }
    const TriangleVertices v = vertices(t);
    const double x0 = std::min(std::min(v.p1.x, v.p2.x), v.p3.x) - origin.x;
    const double x1 = std::max(std::max(v.p1.x, v.p2.x), v.p3.x) - origin.x;
    const double y0 = std::min(std::min(v.p1.y, v.p2.y), v.p3.y) - origin.y;
    const double y1 = std::max(std::max(v.p1.y, v.p2.y), v.p3.y) - origin.y;
    if (!(y0 < bandBottom && y1 >= bandTop)) return false;
    // Rows are whole: bandBottom - 1 lies in the band's last row.
    const float bound = importance.maxOver(x0, std::max(y0, bandTop), x1, std::min(y1, bandBottom - 1));
    switch (prune(t, bound)) {
      case PruneDecision::Prune: return false;
      case PruneDecision::PointChildOnly: testPointChildOnly(t, bound); return false;
      case PruneDecision::Subdivide: break;
    }
    pending.tile = t;
    pending.p2 = v.p2;
    pending.p3 = v.p3;
    pending.bound = bound;
    return true;
  }

  // Only t's point child can pass: its value decides before its position is computed.
  void testPointChildOnly(const Tile& t, float bound) {
    uint64_t value = 0;
    if (!pointChildValue(t, value) || static_cast<double>(value) >= magnitude * bound) return;
    ++stats.trianglesVisited;
    Tile point;
    if (pointChild(t, point)) emitIfBelowThreshold(point, bound);
  }

  void emitIfBelowThreshold(const Tile& point, float parentBound) {
    if (static_cast<double>(point.value) >= magnitude * parentBound) return;  // no pixel lookup needed
    const Vec2 p = point.p1 - origin;
    if (!(p.y >= bandTop && p.y < bandBottom)) return;
    const float* pixel = importance.pixelAt(p);
    if (pixel == nullptr) return;  // outside the map: importance 0
    waiting.push({p, pixel, point.value, point.level, point.dir, point.recentDigits}, [this](const auto& w) { decide(w); });
  }

  void decide(const PrefetchQueue::WaitingPoint& w) {
    const float value = *w.pixel;
    // Strict <, so that zero importance never emits (the 2004 prototype used >=
    // on integer importance).
    if (static_cast<double>(w.value) < magnitude * value) {
      out.push_back({w.position, w.value, value, w.level, w.dir, w.digits});
      stats.deepestLevel = std::max<int>(stats.deepestLevel, w.level);
    }
  }

  void run(const Tile& root) {
    // Depth-first, at most three triangles pushed per level: a fixed stack.
    std::array<Pending, 3 * kDeepestLevel + 4> stack;
    size_t top = 0;
    if (worthSubdividing(root, importance.maximum(), stack[top])) ++top;
    std::array<Tile, 4> children;
    while (top > 0) {
      const Pending current = stack[--top];
      ++stats.trianglesVisited;
      const int n = subdivide(current.tile, current.corners(), children);
      for (int i = n - 1; i >= 0; --i) {
        if (isPointTile(children[i].type))
          emitIfBelowThreshold(children[i], current.bound);
        else if (worthSubdividing(children[i], current.bound, stack[top]))
          ++top;
      }
    }
    waiting.drain([this](const auto& w) { decide(w); });
  }
};

}  // namespace

double expectedCount(double importanceIntegral, double magnitude, const SamplingDomain& domain) {
  return magnitude * importanceIntegral / (2 * rootArea(domain));
}

double densityPerImportance(double magnitude, double rootScale) {
  return magnitude / (2 * triangleArea(rootTile(rootScale / 2)));  // rootTile(s) has scale 2s
}

double magnitudeForCount(double importanceIntegral, double count, const SamplingDomain& domain) {
  return importanceIntegral > 0 ? count * 2 * rootArea(domain) / importanceIntegral : 0;
}

namespace {

// Bands of rows traversed separately: crop invariance makes their union the
// whole map's set. The split depends on the map and the expected count only,
// never on the thread count, so the output order is the same for any -j.
int bandCount(const MaxPyramid& importance, double expected) {
  return static_cast<int>(std::clamp(expected / 100000.0, 1.0, std::min(16.0, static_cast<double>(importance.base().height))));
}

void mergeStats(SamplingStats& total, const SamplingStats& part) {
  total.trianglesVisited += part.trianglesVisited;
  total.deepestLevel = std::max(total.deepestLevel, part.deepestLevel);
  total.depthLimitReached = total.depthLimitReached || part.depthLimitReached;
}

}  // namespace

std::vector<Vec2> positionsOf(const std::vector<Sample>& samples) {
  std::vector<Vec2> points;
  points.reserve(samples.size());
  for (const Sample& s : samples) points.push_back(s.position);
  return points;
}

SampleSet sampleByMagnitude(const MaxPyramid& importance, double magnitude, const SamplingDomain& domain,
                            unsigned threads) {
  SampleSet set;
  set.magnitude = magnitude;
  const Tile root = rootTile(domain.referenceSize);
  set.rootScale = root.scale;
  if (!(magnitude > 0) || importance.base().empty()) return set;
  const double expected = expectedCount(importance.sum(), magnitude, domain);
  const int bands = bandCount(importance, expected);
  const int height = importance.base().height;
  std::vector<SamplingStats> stats(static_cast<size_t>(bands));
  auto bandRows = [&](int b) {
    return std::pair{std::floor(static_cast<double>(height) * b / bands),
                     std::floor(static_cast<double>(height) * (b + 1) / bands)};
  };
  const unsigned workers = std::min<unsigned>(threads, static_cast<unsigned>(bands));
  if (workers <= 1) {
    // One thread: the bands in order, straight into the result (no copy).
    reserveFresh(set.samples, static_cast<size_t>(std::min(1e8, 1.1 * expected + 16)));
    for (int b = 0; b < bands; ++b) {
      const auto [top, bottom] = bandRows(b);
      Traversal{importance, magnitude, domain.origin, top, bottom, set.samples, stats[static_cast<size_t>(b)]}.run(root);
    }
  } else {
    std::vector<std::vector<Sample>> parts(static_cast<size_t>(bands));
    parallelFor(static_cast<size_t>(bands), workers, [&](size_t b) {
      const auto [top, bottom] = bandRows(static_cast<int>(b));
      // The output and the counters on this thread's own stack while it runs:
      // neighbouring elements of parts and stats share cache lines, and
      // writing them from two threads (on every point and every triangle)
      // made two threads slower than one.
      std::vector<Sample> out;
      reserveFresh(out, static_cast<size_t>(std::min(1e8, 1.1 * expected / bands + 16)));
      SamplingStats bandStats;
      Traversal{importance, magnitude, domain.origin, top, bottom, out, bandStats}.run(root);
      parts[b] = std::move(out);
      stats[b] = bandStats;
    });
    size_t total = 0;
    for (const auto& part : parts) total += part.size();
    reserveFresh(set.samples, total);
    for (auto& part : parts) {  // each band freed once copied: the bands and the result are not resident twice
      set.samples.insert(set.samples.end(), part.begin(), part.end());
      std::vector<Sample>().swap(part);
    }
  }
  for (const SamplingStats& part : stats) mergeStats(set.stats, part);
  set.stats.passes = 1;
  set.stats.candidates = set.samples.size();
  return set;
}

SampleSet sampleCount(const MaxPyramid& importance, size_t count, const SamplingDomain& domain, unsigned threads) {
  SampleSet set = sampleCandidates(importance, count, domain, threads);
  ExactCountRule rule(set.samples, count, set.magnitude);
  keepAdmitted(set.samples, rule);
  set.magnitude = rule.magnitude();
  return set;
}

namespace {

// φ^{−k} for every level, each from std::pow as before: localFrame runs once
// per corrected point, and the pow call was most of its cost. Initialised at
// start-up rather than on first use, so a lookup needs no guard.
const std::array<double, kDeepestLevel + 1> kInversePhiPowers = [] {
  std::array<double, kDeepestLevel + 1> p{};
  for (int k = 0; k <= kDeepestLevel; ++k) p[static_cast<size_t>(k)] = std::pow(kPhi, -k);
  return p;
}();

}  // namespace

double inversePhiPower(int level) { return kInversePhiPowers[static_cast<size_t>(level)]; }

LocalFrame localFrame(const Sample& s, double magnitude, double rootScale) {
  LocalFrame f;
  f.threshold = magnitude * s.importance;
  // k >= birth level whenever value < T (value >= F_{2L}); replacement points
  // of sampleCountCorrected may lie above T and are clamped to their birth level.
  f.level = std::max<int>(localLevel(f.threshold), s.birthLevel);
  const int steps = f.level - s.birthLevel;
  f.dir = frameDirection(s.birthDir, steps);  // a -> b keeps the direction, b -> a turns it by 10
  f.structure = structuralIndex(static_cast<uint8_t>(topDigitsAtFrame(s.birthDigits, steps, 6)));
  f.scale = rootScale * kInversePhiPowers[static_cast<size_t>(f.level)];
  return f;
}

}  // namespace stipple
