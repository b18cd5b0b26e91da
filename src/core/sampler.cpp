#include "core/sampler.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/tiling.hpp"

namespace stipple {

namespace {

double rootArea(const SamplingDomain& domain) { return triangleArea(rootTile(domain.referenceSize)); }

struct Traversal {
  const MaxPyramid& importance;
  double magnitude;
  Vec2 origin;
  std::vector<Sample>& out;
  SamplingStats& stats;

  // Section 5: a level-L triangle's descendants all have values >= F_{2L+2},
  // so it is subdivided iff m · (upper bound of max I over it) >= F_{2L+2}.
  bool worthSubdividing(const Tile& t) const {
    if (t.level >= kDeepestLevel) {
      stats.depthLimitReached = true;
      return false;
    }
    const TriangleVertices v = vertices(t);
    const double x0 = std::min({v.p1.x, v.p2.x, v.p3.x}) - origin.x;
    const double x1 = std::max({v.p1.x, v.p2.x, v.p3.x}) - origin.x;
    const double y0 = std::min({v.p1.y, v.p2.y, v.p3.y}) - origin.y;
    const double y1 = std::max({v.p1.y, v.p2.y, v.p3.y}) - origin.y;
    const double bound = importance.maxOver(x0, y0, x1, y1);
    return magnitude * bound >= static_cast<double>(fibonacci(2 * t.level + 2));
  }

  void emitIfBelowThreshold(const Tile& point) {
    const Vec2 p = point.p1 - origin;
    const float value = importance.valueAt(p);
    // Strict <, so that zero importance never emits (the 2004 prototype used >=
    // on integer importance).
    if (static_cast<double>(point.value) < magnitude * value) {
      out.push_back({p, point.value, value, point.level, point.dir, point.recentDigits});
      stats.deepestLevel = std::max<int>(stats.deepestLevel, point.level);
    }
  }

  void run(const Tile& root) {
    std::vector<Tile> stack;
    stack.reserve(4 * kDeepestLevel);
    if (worthSubdividing(root)) stack.push_back(root);
    std::array<Tile, 4> children;
    while (!stack.empty()) {
      const Tile tile = stack.back();
      stack.pop_back();
      ++stats.trianglesVisited;
      const int n = subdivide(tile, children);
      for (int i = n - 1; i >= 0; --i) {
        if (isPointTile(children[i].type))
          emitIfBelowThreshold(children[i]);
        else if (worthSubdividing(children[i]))
          stack.push_back(children[i]);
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

SampleSet sampleByMagnitude(const MaxPyramid& importance, double magnitude, const SamplingDomain& domain) {
  SampleSet set;
  set.magnitude = magnitude;
  const Tile root = rootTile(domain.referenceSize);
  set.rootScale = root.scale;
  if (!(magnitude > 0) || importance.base().empty()) return set;
  set.samples.reserve(static_cast<size_t>(std::min(1e8, 1.1 * expectedCount(importance.sum(), magnitude, domain) + 16)));
  Traversal{importance, magnitude, domain.origin, set.samples, set.stats}.run(root);
  set.stats.passes = 1;
  set.stats.candidates = set.samples.size();
  return set;
}

namespace {

// Keeps, in their original order, the `count` samples of smallest value / I.
// Returns the magnitude of the kept set: the smallest rejected ratio.
double keepSmallestRatios(std::vector<Sample>& samples, size_t count, double fallbackMagnitude) {
  if (samples.size() <= count) return fallbackMagnitude;
  struct Key {
    double ratio;
    uint64_t value;
    bool operator<(const Key& o) const { return ratio < o.ratio || (ratio == o.ratio && value < o.value); }
  };
  std::vector<Key> keys(samples.size());
  for (size_t i = 0; i < samples.size(); ++i)
    keys[i] = {static_cast<double>(samples[i].value) / samples[i].importance, samples[i].value};
  std::nth_element(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(count), keys.end());
  const Key firstRejected = keys[count];
  std::erase_if(samples, [&](const Sample& s) {
    return !(Key{static_cast<double>(s.value) / s.importance, s.value} < firstRejected);
  });
  return firstRejected.ratio;
}

}  // namespace

SampleSet sampleCount(const MaxPyramid& importance, size_t count, const SamplingDomain& domain) {
  const double integral = importance.sum();
  if (count == 0 || !(integral > 0)) {
    SampleSet empty;
    empty.rootScale = rootTile(domain.referenceSize).scale;
    return empty;
  }
  // A little more than the expected magnitude, so one pass nearly always suffices.
  const double margin = 1.05 + 4 / std::sqrt(static_cast<double>(count));
  double magnitude = magnitudeForCount(integral, static_cast<double>(count), domain) * margin;
  SampleSet set;
  int passes = 0;
  for (;;) {
    set = sampleByMagnitude(importance, magnitude, domain);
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
