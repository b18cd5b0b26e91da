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

  // F_{2L+2} as doubles: the smallest value a level-L triangle's points can have.
  static const std::array<double, kDeepestLevel + 2>& smallestDescendantValue() {
    static const auto table = [] {
      std::array<double, kDeepestLevel + 2> t{};
      for (int level = 0; level <= kDeepestLevel + 1; ++level)
        t[static_cast<size_t>(level)] = static_cast<double>(fibonacci(std::min(2 * level + 2, kLargestFibonacciIndex)));
      return t;
    }();
    return table;
  }
  const std::array<double, kDeepestLevel + 2>& needed = smallestDescendantValue();

  // Section 5: a level-L triangle's descendants all have values >= F_{2L+2},
  // so it is subdivided iff m · (upper bound of max I over it) >= F_{2L+2}.
  // A child's bound never exceeds its parent's, so the parent's bound rejects
  // most deepest-level children before any geometry is computed.
  bool worthSubdividing(const Tile& t, float parentBound, Pending& pending) const {
    const double threshold = needed[t.level];
    if (magnitude * parentBound < threshold) return false;
    if (t.level >= kDeepestLevel) {
      stats.depthLimitReached = true;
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
    if (magnitude * bound < threshold) return false;
    pending.tile = t;
    pending.p2 = v.p2;
    pending.p3 = v.p3;
    pending.bound = bound;
    return true;
  }

  void emitIfBelowThreshold(const Tile& point, float parentBound) {
    if (static_cast<double>(point.value) >= magnitude * parentBound) return;  // no pixel lookup needed
    const Vec2 p = point.p1 - origin;
    if (!(p.y >= bandTop && p.y < bandBottom)) return;
    const float value = importance.valueAt(p);
    // Strict <, so that zero importance never emits (the 2004 prototype used >=
    // on integer importance).
    if (static_cast<double>(point.value) < magnitude * value) {
      out.push_back({p, point.value, value, point.level, point.dir, point.recentDigits});
      stats.deepestLevel = std::max<int>(stats.deepestLevel, point.level);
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
      if (magnitude * current.bound < needed[current.tile.level + 1u]) {
        // No child triangle can pass: only the new point matters.
        if (pointChild(current.tile, current.corners(), children[0])) emitIfBelowThreshold(children[0], current.bound);
        continue;
      }
      const int n = subdivide(current.tile, current.corners(), children);
      for (int i = n - 1; i >= 0; --i) {
        if (isPointTile(children[i].type))
          emitIfBelowThreshold(children[i], current.bound);
        else if (worthSubdividing(children[i], current.bound, stack[top]))
          ++top;
      }
    }
  }
};

}  // namespace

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
        auto& out = parts[static_cast<size_t>(b)];
        out.reserve(static_cast<size_t>(std::min(1e8, 1.1 * expected / bands + 16)));
        Traversal{importance, magnitude, domain.origin, top, bottom, out, stats[static_cast<size_t>(b)]}.run(root);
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
double keepSmallestRatios(std::vector<Sample>& samples, size_t count, double fallbackMagnitude) {
  if (samples.size() <= count) return fallbackMagnitude;
  auto ratioOf = [](const Sample& s) { return static_cast<double>(s.value) / s.importance; };
  std::vector<double> order(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) order[i] = ratioOf(samples[i]);
  std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count), order.end());
  const double firstRejected = order[count];
  const size_t below = static_cast<size_t>(
      std::count_if(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count), [&](double r) { return r < firstRejected; }));
  size_t tiesToKeep = count - below, kept = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    // The same division as above, so the same double: no second array needed.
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
// per corrected point, and the pow call was most of its cost.
double inversePhiPower(int level) {
  static const auto powers = [] {
    std::array<double, kDeepestLevel + 1> p{};
    for (int k = 0; k <= kDeepestLevel; ++k) p[static_cast<size_t>(k)] = std::pow(kPhi, -k);
    return p;
  }();
  return powers[static_cast<size_t>(level)];
}

}  // namespace

LocalFrame localFrame(const Sample& s, double magnitude, double rootScale) {
  LocalFrame f;
  f.threshold = magnitude * s.importance;
  // k >= birth level whenever value < T; the max only guards replacements.
  f.level = std::max<int>(localLevel(f.threshold), s.birthLevel);
  const int steps = f.level - s.birthLevel;
  // a -> b keeps the direction, b -> a turns it by 10 (section 6).
  f.dir = (s.birthDir + 10 * (steps / 2)) % 20;
  f.structure = structuralIndex(steps >= 3 ? 0 : static_cast<uint8_t>(s.birthDigits >> (2 * steps)));
  f.scale = rootScale * inversePhiPower(f.level);
  return f;
}

}  // namespace stipple
