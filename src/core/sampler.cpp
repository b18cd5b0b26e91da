#include "core/sampler.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <thread>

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

struct Traversal {
  const MaxPyramid& importance;
  double magnitude;
  Vec2 origin;
  double bandTop, bandBottom;  // rows [bandTop, bandBottom) of the map: this traversal's share
  std::vector<Sample>& out;
  SamplingStats& stats;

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
    const double parentReach = magnitude * parentBound;
    if (parentReach < DescendantValues::anyPoint(t)) return false;
    if (t.level >= kDeepestLevel) {
      stats.depthLimitReached = true;
      return false;
    }
    if (parentReach < DescendantValues::belowPointChild(t)) {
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
    const double reach = magnitude * bound;
    if (reach < DescendantValues::anyPoint(t)) return false;
    if (reach < DescendantValues::belowPointChild(t)) {
      testPointChildOnly(t, bound);
      return false;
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

  // A point whose pixel is on its way to the cache: sparse points miss the
  // cache on every pixel, so each waits in a short queue, its pixel
  // prefetched, while the traversal goes on (first in, first out, so the
  // output order is unchanged).
  struct WaitingPoint {
    Vec2 position;
    const float* pixel;
    uint64_t value;
    uint8_t level, dir;
    uint16_t digits;
  };
  static constexpr size_t kQueue = 16;
  std::array<WaitingPoint, kQueue> queue{};
  size_t queued = 0;  // points ever queued; those decided are queued - min(queued, kQueue)

  void emitIfBelowThreshold(const Tile& point, float parentBound) {
    if (static_cast<double>(point.value) >= magnitude * parentBound) return;  // no pixel lookup needed
    const Vec2 p = point.p1 - origin;
    if (!(p.y >= bandTop && p.y < bandBottom)) return;
    const float* pixel = importance.pixelAt(p);
    if (pixel == nullptr) return;  // outside the map: importance 0
    __builtin_prefetch(pixel);
    WaitingPoint& slot = queue[queued % kQueue];
    if (queued >= kQueue) decide(slot);
    slot = {p, pixel, point.value, point.level, point.dir, point.recentDigits};
    ++queued;
  }

  void decide(const WaitingPoint& w) {
    const float value = *w.pixel;
    // Strict <, so that zero importance never emits (the 2004 prototype used >=
    // on integer importance).
    if (static_cast<double>(w.value) < magnitude * value) {
      out.push_back({w.position, w.value, value, w.level, w.dir, w.digits});
      stats.deepestLevel = std::max<int>(stats.deepestLevel, w.level);
    }
  }

  void decideTheRest() {
    for (size_t i = queued - std::min(queued, kQueue); i < queued; ++i) decide(queue[i % kQueue]);
    queued = 0;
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
    decideTheRest();
  }
};

}  // namespace

double surelyAdmittedRatio(size_t candidates, size_t count, double magnitude) {
  if (candidates == 0 || count == 0) return 0;
  const double n = static_cast<double>(count);
  // 4 standard deviations of a Poisson count below the expected place, and 1 %.
  return std::max(0.0, magnitude * n / static_cast<double>(candidates) * (1 - 0.01 - 4 / std::sqrt(n)));
}

double expectedCount(double importanceIntegral, double magnitude, const SamplingDomain& domain) {
  return magnitude * importanceIntegral / (2 * rootArea(domain));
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
    set.samples.reserve(static_cast<size_t>(std::min(1e8, 1.1 * expected + 16)));
    for (int b = 0; b < bands; ++b) {
      const auto [top, bottom] = bandRows(b);
      Traversal{importance, magnitude, domain.origin, top, bottom, set.samples, stats[static_cast<size_t>(b)]}.run(root);
    }
  } else {
    std::vector<std::vector<Sample>> parts(static_cast<size_t>(bands));
    std::atomic<int> nextBand{0};
    auto work = [&] {
      for (int b; (b = nextBand++) < bands;) {
        const auto [top, bottom] = bandRows(b);
        // The output and the counters on this thread's own stack while it runs:
        // neighbouring elements of parts and stats share cache lines, and
        // writing them from two threads (on every point and every triangle)
        // made two threads slower than one.
        std::vector<Sample> out;
        out.reserve(static_cast<size_t>(std::min(1e8, 1.1 * expected / bands + 16)));
        SamplingStats bandStats;
        Traversal{importance, magnitude, domain.origin, top, bottom, out, bandStats}.run(root);
        parts[static_cast<size_t>(b)] = std::move(out);
        stats[static_cast<size_t>(b)] = bandStats;
      }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < workers; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    size_t total = 0;
    for (const auto& part : parts) total += part.size();
    set.samples.reserve(total);
    for (const auto& part : parts) set.samples.insert(set.samples.end(), part.begin(), part.end());
  }
  for (const SamplingStats& part : stats) mergeStats(set.stats, part);
  set.stats.passes = 1;
  set.stats.candidates = set.samples.size();
  return set;
}

namespace {

// Keeps, in their original order, the `count` samples of smallest value / I
// (ties at the boundary broken by order, so the result is deterministic).
// Returns the magnitude of the kept set: the smallest rejected ratio.
// Two passes over the samples and no array of all ratios: the samples do not
// fit in cache, so each pass over them costs more than the arithmetic.
double keepSmallestRatios(std::vector<Sample>& samples, size_t count, double candidateMagnitude) {
  if (samples.size() <= count) return candidateMagnitude;
  auto ratioOf = [](const Sample& s) { return static_cast<double>(s.value) / s.importance; };
  // Only the few ratios above the cut compete for the last places.
  double cut = surelyAdmittedRatio(samples.size(), count, candidateMagnitude);
  std::vector<double> contenders;
  contenders.reserve(samples.size() - std::min(samples.size(), count) + count / 16 + 16);
  size_t surelyKept = 0;
  for (const Sample& s : samples) {
    const double r = ratioOf(s);
    if (r < cut)
      ++surelyKept;
    else
      contenders.push_back(r);
  }
  if (surelyKept > count) {  // the cut was too high: every ratio contends
    cut = 0;
    surelyKept = 0;
    contenders.clear();
    for (const Sample& s : samples) contenders.push_back(ratioOf(s));
  }
  // The (count+1)-th smallest of all is the (count - surelyKept + 1)-th of the contenders.
  const auto place = contenders.begin() + static_cast<std::ptrdiff_t>(count - surelyKept);
  std::nth_element(contenders.begin(), place, contenders.end());
  const double firstRejected = *place;
  const size_t below =
      surelyKept + static_cast<size_t>(std::count_if(contenders.begin(), place, [&](double r) { return r < firstRejected; }));
  size_t tiesToKeep = count - below, kept = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    // The same division as above, so the same double.
    const double ratio = ratioOf(samples[i]);
    const bool keep = ratio < firstRejected || (ratio == firstRejected && tiesToKeep > 0 && tiesToKeep--);
    if (keep) samples[kept++] = samples[i];
  }
  samples.resize(kept);
  return firstRejected;
}

}  // namespace

SampleSet sampleCount(const MaxPyramid& importance, size_t count, const SamplingDomain& domain, unsigned threads) {
  const double integral = importance.sum();
  if (count == 0 || !(integral > 0)) {
    SampleSet empty;
    empty.rootScale = rootTile(domain.referenceSize).scale;
    return empty;
  }
  // A little more than the expected magnitude, so one pass nearly always suffices.
  const double margin = 1.03 + 4 / std::sqrt(static_cast<double>(count));
  double magnitude = magnitudeForCount(integral, static_cast<double>(count), domain) * margin;
  SampleSet set;
  int passes = 0;
  for (;;) {
    set = sampleByMagnitude(importance, magnitude, domain, threads);
    ++passes;
    if (set.samples.size() > count || set.stats.depthLimitReached || passes >= 64) break;
    const double have = static_cast<double>(std::max<size_t>(set.samples.size(), 1));
    magnitude *= std::clamp(1.2 * static_cast<double>(count + 1) / have, 1.5, 1e6);
  }
  set.stats.passes = passes;
  set.magnitude = keepSmallestRatios(set.samples, count, set.magnitude);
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
