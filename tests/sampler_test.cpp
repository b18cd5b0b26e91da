// Properties of the sampler (docs/penrose-sampling.md, section 5).
#include "core/sampler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <string>

#include "core/metrics.hpp"
#include "core/tiling.hpp"
#include "test_support.hpp"

namespace stipple {
namespace {

struct Map {
  int width, height;
  std::vector<float> pixels;
  Map(int w, int h, float value = 0) : width(w), height(h), pixels(static_cast<size_t>(w) * h, value) {}
  float& at(int x, int y) { return pixels[static_cast<size_t>(y) * width + x]; }
  ImportanceView view() const { return {pixels.data(), width, height, width}; }
};

Map smoothTestImage(int w, int h) {
  Map m(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      m.at(x, y) = static_cast<float>(0.02 + 0.98 * std::pow(std::sin(0.05 * x) * std::cos(0.03 * y), 2));
  return m;
}

// EveryBorderBandHoldsItsShareOfRawPoints: measured worst 0.105 (600 x 400,
// 8000 points, top: 49 points where 54.8; one point is 2 %). Unturned: 1.0.
constexpr double kRawBandTolerance = 0.12;

std::map<uint64_t, Vec2> byValue(const SampleSet& set) {
  std::map<uint64_t, Vec2> out;
  for (const Sample& s : set.samples) out[s.value] = s.position;
  return out;
}

// positionsOf: every sample's position, in the samples' order.
TEST(Sampler, PositionsOfKeepsEverySampleInOrder) {
  std::vector<Sample> samples(3);
  samples[0].position = {1.5, 2}, samples[1].position = {0, 7.25}, samples[2].position = {4, 0.5};
  const std::vector<Vec2> points = positionsOf(samples);
  ASSERT_EQ(points.size(), 3u);
  for (size_t i = 0; i < 3; ++i) EXPECT_TRUE(points[i].x == samples[i].position.x && points[i].y == samples[i].position.y);
  EXPECT_TRUE(positionsOf({}).empty());
}

TEST(Sampler, ConstantImportanceCountFollowsMagnitudeOverFourDecades) {
  const Map grey(256, 256, 0.5f);
  const MaxPyramid pyramid(grey.view());
  const SamplingDomain domain = SamplingDomain::forImage(256, 256);
  for (double expected : {2e3, 6e3, 2e4, 6e4, 2e5, 6e5, 2e6, 6e6}) {
    const double m = magnitudeForCount(pyramid.sum(), expected, domain);
    const SampleSet set = sampleByMagnitude(pyramid, m, domain);
    EXPECT_NEAR(static_cast<double>(set.samples.size()) / expected, 1.0, 0.02) << "m*I = " << m * 0.5;
  }
}

TEST(Sampler, DensityIsProportionalToImportance) {
  Map m(400, 200);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 400; ++x) m.at(x, y) = x < 200 ? 0.25f : 1.0f;
  const MaxPyramid pyramid(m.view());
  const SampleSet set = sampleCount(pyramid, 50000, SamplingDomain::forImage(400, 200));
  size_t left = 0, right = 0;
  for (const Sample& s : set.samples) (s.position.x < 200 ? left : right)++;
  EXPECT_NEAR(static_cast<double>(right) / static_cast<double>(left), 4.0, 4.0 * 0.03);
}

TEST(Sampler, HighDynamicRangeDensityFollowsImportanceOverSixDecades) {
  // Six bands whose importance spans 1e-3 .. 1e2; each band's count follows m * I * area.
  Map m(600, 100);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 600; ++x) m.at(x, y) = static_cast<float>(std::pow(10.0, x / 100 - 3));
  const MaxPyramid pyramid(m.view());
  const SamplingDomain domain = SamplingDomain::forImage(600, 100);
  const double magnitude = magnitudeForCount(100 * 100 * 1e2, 4e5, domain);  // 400k points in the brightest band
  const SampleSet set = sampleByMagnitude(pyramid, magnitude, domain);
  std::array<size_t, 6> bands{};
  for (const Sample& s : set.samples) bands[static_cast<size_t>(s.position.x / 100)]++;
  for (int b = 1; b < 6; ++b) {
    const double expected = expectedCount(100 * 100 * std::pow(10.0, b - 3), magnitude, domain);
    EXPECT_NEAR(static_cast<double>(bands[static_cast<size_t>(b)]) / expected, 1.0, 0.05) << b;
  }
  EXPECT_NEAR(static_cast<double>(bands[0]), expectedCount(100 * 100 * 1e-3, magnitude, domain), 3.0);
}

// Every point of a uniform subdivision deep enough, thresholded one by one.
std::set<uint64_t> bruteForceValues(const MaxPyramid& pyramid, double magnitude, const SamplingDomain& domain) {
  const int depth = localLevel(magnitude * pyramid.maximum()) + 1;
  std::set<uint64_t> values;
  std::vector<Tile> stack{rootTile(domain.referenceSize)};
  std::array<Tile, 4> children;
  while (!stack.empty()) {
    const Tile t = stack.back();
    stack.pop_back();
    if (t.level >= depth) continue;
    const int n = subdivide(t, children);
    for (int i = 0; i < n; ++i) {
      if (!isPointTile(children[i].type)) {
        stack.push_back(children[i]);
      } else if (static_cast<double>(children[i].value) < magnitude * pyramid.valueAt(children[i].p1)) {
        values.insert(children[i].value);
      }
    }
  }
  return values;
}

std::set<uint64_t> valuesOf(const SampleSet& set) {
  std::set<uint64_t> values;
  for (const Sample& s : set.samples) values.insert(s.value);
  return values;
}

TEST(Sampler, PruningIsExactAgainstBruteForce) {
  const Map image = smoothTestImage(64, 48);
  const MaxPyramid pyramid(image.view());
  const SamplingDomain domain = SamplingDomain::forImage(64, 48);
  const SampleSet pruned = sampleByMagnitude(pyramid, 30000, domain);
  ASSERT_GT(pruned.samples.size(), 100u);
  EXPECT_EQ(valuesOf(pruned), bruteForceValues(pyramid, 30000, domain));
  EXPECT_LT(pruned.stats.trianglesVisited, 4 * pruned.samples.size()) << "visits grow with points emitted";
}

TEST(Sampler, PruningIsExactOnHighDynamicRange) {
  // Six decades of importance, log-uniform, and one pixel a decade above the
  // rest: points from level 0 to 15, so every pruning bound is used.
  Map image(16, 12);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> decades(-3, 3);
  for (float& v : image.pixels) v = static_cast<float>(std::pow(10.0, decades(random)));
  image.at(11, 5) = 1e4f;
  const MaxPyramid pyramid(image.view());
  const SamplingDomain domain = SamplingDomain::forImage(16, 12);
  for (double magnitude : {3.0, 30.0, 150.0}) {
    const SampleSet pruned = sampleByMagnitude(pyramid, magnitude, domain);
    EXPECT_EQ(valuesOf(pruned), bruteForceValues(pyramid, magnitude, domain)) << magnitude;
    EXPECT_GE(pruned.stats.deepestLevel, 11) << magnitude;  // 11, 13 and 15 (measured)
  }
}

TEST(Sampler, VisitsLittleMoreThanOneTrianglePerPoint) {
  // Pruning on t.value + F_{2L+2} (docs/sampler.md) rather than F_{2L+2} alone:
  // 1.10 to 1.28 triangles per point from 3000 to 3 million points (measured);
  // the doc's bound visits 1.6 to 3.4.
  const Map grey(256, 256, 0.5f);
  const MaxPyramid pyramid(grey.view());
  const SamplingDomain domain = SamplingDomain::forImage(256, 256);
  for (double count : {3e3, 1e4, 3e4, 1e5, 3e5, 1e6, 3e6}) {
    const SampleSet set = sampleByMagnitude(pyramid, magnitudeForCount(pyramid.sum(), count, domain), domain);
    EXPECT_LT(static_cast<double>(set.stats.trianglesVisited), 1.35 * static_cast<double>(set.samples.size())) << count;
  }
}

TEST(Sampler, BandsAndThreadsDoNotChangeTheSet) {
  // About 400 000 points: traversed as four bands of rows.
  const Map image = smoothTestImage(300, 200);
  const MaxPyramid pyramid(image.view());
  const SamplingDomain domain = SamplingDomain::forImage(300, 200);
  const double magnitude = magnitudeForCount(pyramid.sum(), 4e5, domain);
  const SampleSet one = sampleByMagnitude(pyramid, magnitude, domain, 1);
  const SampleSet two = sampleByMagnitude(pyramid, magnitude, domain, 2);
  ASSERT_EQ(one.samples.size(), two.samples.size());
  for (size_t i = 0; i < one.samples.size(); ++i) ASSERT_EQ(one.samples[i].value, two.samples[i].value) << i;
  EXPECT_EQ(valuesOf(one), bruteForceValues(pyramid, magnitude, domain));
  EXPECT_EQ(sampleCount(pyramid, 123456, domain, 1).magnitude, sampleCount(pyramid, 123456, domain, 2).magnitude);
}

TEST(Sampler, ExactCountIsNestedAndProgressive) {
  const Map image = smoothTestImage(300, 200);
  const MaxPyramid pyramid(image.view());
  const SamplingDomain domain = SamplingDomain::forImage(300, 200);
  std::set<uint64_t> previous;
  for (size_t n : {1u, 7u, 100u, 1000u, 5000u, 20000u}) {
    const SampleSet set = sampleCount(pyramid, n, domain);
    ASSERT_EQ(set.samples.size(), n);
    std::set<uint64_t> values;
    for (const Sample& s : set.samples) {
      values.insert(s.value);
      EXPECT_LT(static_cast<double>(s.value), set.magnitude * s.importance);
    }
    EXPECT_TRUE(std::includes(values.begin(), values.end(), previous.begin(), previous.end())) << n;
    previous = values;
  }
}

TEST(Sampler, OneImportantPixelGetsThePointEvenWithOnePointOnALargeImage) {
  for (auto [w, h, px, py] : {std::array{4000, 3000, 1234, 2567}, std::array{1, 1, 0, 0}, std::array{7, 5000, 6, 4999}}) {
    Map m(w, h);
    m.at(px, py) = 1;
    const MaxPyramid pyramid(m.view());
    for (size_t n : {1u, 3u}) {
      const SampleSet set = sampleCount(pyramid, n, SamplingDomain::forImage(w, h));
      ASSERT_EQ(set.samples.size(), n) << w << "x" << h;
      for (const Sample& s : set.samples) {
        EXPECT_EQ(static_cast<int>(s.position.x), px);
        EXPECT_EQ(static_cast<int>(s.position.y), py);
      }
    }
  }
}

TEST(Sampler, ZeroImportanceGivesNoPoints) {
  const Map black(100, 80, 0.0f);
  const MaxPyramid pyramid(black.view());
  EXPECT_TRUE(sampleCount(pyramid, 1000, SamplingDomain::forImage(100, 80)).samples.empty());
  EXPECT_TRUE(sampleByMagnitude(pyramid, 1e9, SamplingDomain::forImage(100, 80)).samples.empty());
}

TEST(Sampler, DeterministicAcrossRuns) {
  const Map image = smoothTestImage(200, 150);
  const MaxPyramid pyramid(image.view());
  const SampleSet a = sampleCount(pyramid, 12345, SamplingDomain::forImage(200, 150));
  const SampleSet b = sampleCount(pyramid, 12345, SamplingDomain::forImage(200, 150));
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].value, b.samples[i].value);
    EXPECT_EQ(a.samples[i].position.x, b.samples[i].position.x);
    EXPECT_EQ(a.samples[i].position.y, b.samples[i].position.y);
  }
}

TEST(Sampler, CropSeesExactlyTheFullImagesPoints) {
  const Map full = smoothTestImage(320, 240);
  const MaxPyramid fullPyramid(full.view());
  const SamplingDomain fullDomain = SamplingDomain::forImage(320, 240);
  const double magnitude = magnitudeForCount(fullPyramid.sum(), 40000, fullDomain);
  const auto fullPoints = byValue(sampleByMagnitude(fullPyramid, magnitude, fullDomain));
  for (auto [x0, y0, w, h] : {std::array{37, 11, 100, 90}, std::array{0, 0, 320, 1}, std::array{250, 200, 70, 40}}) {
    const ImportanceView crop{full.pixels.data() + y0 * 320 + x0, w, h, 320};
    const MaxPyramid cropPyramid(crop);
    const SamplingDomain cropDomain{fullDomain.referenceSize, {static_cast<double>(x0), static_cast<double>(y0)}};
    const auto cropPoints = byValue(sampleByMagnitude(cropPyramid, magnitude, cropDomain));
    size_t inside = 0;
    for (const auto& [value, p] : fullPoints) {
      if (!(p.x >= x0 && p.x < x0 + w && p.y >= y0 && p.y < y0 + h)) continue;
      ++inside;
      const auto it = cropPoints.find(value);
      ASSERT_NE(it, cropPoints.end()) << "point " << value << " missing from crop";
      EXPECT_NEAR(it->second.x + x0, p.x, 1e-9);
      EXPECT_NEAR(it->second.y + y0, p.y, 1e-9);
    }
    EXPECT_EQ(cropPoints.size(), inside);
  }
}

// Raw Penrose points keep their share at every border: a band of half the
// mean spacing along each edge holds as many points as the mean density puts
// there. The tiling's rows of points ran parallel to the image's edges (a row
// 1.25 px inside the top edge: top 1.42, bottom 0.73); turned by 9 degrees
// (core/tiling.hpp) every band cuts across many rows. Constant importance,
// three shapes, three counts; the worst edge is printed.
TEST(Sampler, EveryBorderBandHoldsItsShareOfRawPoints) {
  double worst = 0;
  for (auto [w, h] : {std::pair{500, 500}, std::pair{600, 400}, std::pair{400, 600}}) {
    const Map grey(w, h, 0.5f);
    const MaxPyramid pyramid(grey.view());
    for (size_t count : {8000u, 20000u, 60000u}) {
      const SampleSet set = sampleCount(pyramid, count, SamplingDomain::forImage(w, h));
      const std::vector<Vec2> points = positionsOf(set.samples);
      const double band = 0.5 * std::sqrt(static_cast<double>(w) * h / static_cast<double>(count));
      worst = std::max(worst, testing::expectEveryBorderBandNear(points, w, h, band, kRawBandTolerance));
    }
  }
  std::printf("worst |band density - 1|: %.3f\n", worst);
}

TEST(Sampler, LocalFrameCarriesThePointToItsLocalLevel) {
  const Map grey(128, 128, 1.0f);
  const MaxPyramid pyramid(grey.view());
  const SamplingDomain domain = SamplingDomain::forImage(128, 128);
  // T just below the top of level 12, so the patch holds codes of every structure.
  const SampleSet set = sampleByMagnitude(pyramid, 0.99 * static_cast<double>(fibonacci(26)), domain);
  std::set<int> structures;
  for (const Sample& s : set.samples) {
    const LocalFrame f = localFrame(s, set.magnitude, set.rootScale);
    // Every emitted point has birth level <= k(p), and F_{2k} <= T < F_{2k+2}.
    EXPECT_GE(f.level, s.birthLevel);
    EXPECT_LE(static_cast<double>(fibonacci(2 * f.level)), f.threshold);
    EXPECT_LT(f.threshold, static_cast<double>(fibonacci(2 * f.level + 2)));
    EXPECT_NEAR(f.scale, set.rootScale * std::pow(kPhi, -f.level), 1e-12 * f.scale);
    EXPECT_EQ(f.dir, (s.birthDir + 10 * ((f.level - s.birthLevel) / 2)) % 20);
    structures.insert(f.structure);
  }
  EXPECT_EQ(structures.size(), 21u) << "all structural indices occur near the top of a level";
}

TEST(Tiling, ValuesStayExactFortyLevelsDeep) {
  // Follow one branch 44 levels down, tracking the F-code digits as text, and
  // check the integer value against the digit string: no 32-bit truncation.
  Tile t = rootTile(1000);
  std::string digits;
  std::array<Tile, 4> children;
  for (int level = 1; level <= kDeepestLevel - 1; ++level) {
    const int n = subdivide(t, children);
    const Tile& point = children[static_cast<size_t>(n - 1)];
    if (isPointTile(point.type)) {
      // The point's code is its parent's code with its own pair prepended.
      const uint64_t pair = point.value - t.value;
      const std::string pairText = pair == 0 ? "00" : pair == fibonacci(2 * level + 1) ? "10" : "01";
      EXPECT_EQ(fcodeValue(pairText + digits), point.value) << level;
    }
    // Descend into the first triangle child, extending the digit string.
    const Tile& next = children[0];
    const uint64_t pair = next.value - t.value;
    digits = (pair == 0 ? "00" : pair == fibonacci(2 * level + 1) ? "10" : "01") + digits;
    ASSERT_TRUE(pair == 0 || pair == fibonacci(2 * level + 1) || pair == fibonacci(2 * level));
    EXPECT_EQ(fcodeValue(digits), next.value);
    t = next;
  }
  EXPECT_EQ(t.level, kDeepestLevel - 1);
  EXPECT_GT(t.value, uint64_t{1} << 32) << "this branch's code no longer fits in 32 bits";
}

TEST(Tiling, PointChildMatchesSubdivide) {
  for (TileType type : {TileType::C, TileType::D, TileType::E, TileType::F}) {
    Tile parent;
    parent.type = type;
    parent.scale = 5;
    parent.dir = 13;
    parent.level = 3;
    parent.value = 17;
    std::array<Tile, 4> children;
    const int n = subdivide(parent, children);
    Tile point;
    const bool has = pointChild(parent, point);
    uint64_t valueBeforeGeometry = 0;
    ASSERT_EQ(has, isPointTile(children[static_cast<size_t>(n - 1)].type));
    ASSERT_EQ(pointChildValue(parent, valueBeforeGeometry), has);
    if (!has) continue;
    const Tile& expected = children[static_cast<size_t>(n - 1)];
    EXPECT_EQ(point.value, expected.value);
    EXPECT_EQ(valueBeforeGeometry, expected.value);
    EXPECT_EQ(point.dir, expected.dir);
    EXPECT_EQ(point.recentDigits, expected.recentDigits);
    EXPECT_DOUBLE_EQ(point.p1.x, expected.p1.x);
    EXPECT_DOUBLE_EQ(point.p1.y, expected.p1.y);
  }
}

}  // namespace
}  // namespace stipple
