#include "core/reduced_density.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace stipple {
namespace {

// A random map with a fifth of its pixels zero, as a view over `values`.
ImportanceView randomMap(std::vector<float>& values, int width, int height, unsigned seed) {
  values.resize(static_cast<size_t>(width) * height);
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> value(0, 1);
  for (float& v : values) v = value(random) < 0.2f ? 0.0f : value(random);
  return {values.data(), width, height, width};
}

// Over the map pixels a coarse pixel covers (those inside the map): ∫w, ∫w x, ∫w y.
struct BlockMoments {
  double mass = 0, x = 0, y = 0;
};
BlockMoments blockMoments(ImportanceView map, int factor, int cx, int cy) {
  BlockMoments m;
  for (int y = cy * factor; y < std::min(map.height, (cy + 1) * factor); ++y)
    for (int x = cx * factor; x < std::min(map.width, (cx + 1) * factor); ++x) {
      m.mass += map.at(x, y);
      m.x += map.at(x, y) * (x + 0.5);
      m.y += map.at(x, y) * (y + 0.5);
    }
  return m;
}

TEST(ReducedDensity, EachCoarsePixelHoldsTheIntegralOfItsBlock) {
  // 37 x 22 is no multiple of 4: the last column and row of coarse pixels are partial.
  std::vector<float> values;
  const ImportanceView map = randomMap(values, 37, 22, 5);
  const ReducedDensity reduced = boxReduce(map, 4);
  ASSERT_EQ(reduced.width, 10);
  ASSERT_EQ(reduced.height, 6);
  for (int cy = 0; cy < reduced.height; ++cy)
    for (int cx = 0; cx < reduced.width; ++cx) {
      const BlockMoments m = blockMoments(map, 4, cx, cy);
      const double coarseMass = reduced.pixels[static_cast<size_t>(cy) * reduced.width + cx] * 16.0;  // area f²
      EXPECT_NEAR(coarseMass, m.mass, 1e-6 * std::max(1.0, m.mass)) << cx << ", " << cy;
    }
}

TEST(ReducedDensity, FirstMomentsMoveByAtMostHalfACoarsePixelTimesTheMass) {
  // Even over a coarse pixel, the density's first moment is the pixel's centre times its
  // mass; the map's own moments lie within f/2 of it each way.
  std::vector<float> values;
  const ImportanceView map = randomMap(values, 40, 24, 9);
  const int f = 8;
  const ReducedDensity reduced = boxReduce(map, f);
  for (int cy = 0; cy < reduced.height; ++cy)
    for (int cx = 0; cx < reduced.width; ++cx) {
      const BlockMoments m = blockMoments(map, f, cx, cy);
      const double mass = reduced.pixels[static_cast<size_t>(cy) * reduced.width + cx] * f * f;
      EXPECT_LE(std::abs(mass * (cx + 0.5) * f - m.x), f / 2.0 * m.mass + 1e-6);
      EXPECT_LE(std::abs(mass * (cy + 0.5) * f - m.y), f / 2.0 * m.mass + 1e-6);
    }
}

TEST(ReducedDensity, ReductionKeepsEnoughPixelsPerPoint) {
  for (const size_t pixels : {size_t{262144}, size_t{12'000'000}, size_t{100}})
    for (const size_t points : {size_t{1}, size_t{100}, size_t{20000}, size_t{100000}}) {
      const int f = relaxationReduction(pixels, points);
      ASSERT_GE(f, 1);
      if (f > 1) {
        EXPECT_GE(static_cast<double>(pixels) / (f * f) / points, kReducedPixelsPerPoint);
      }
      // The next factor would have too few.
      const double nextPerPoint = static_cast<double>(pixels) / ((f + 1.0) * (f + 1.0)) / points;
      EXPECT_LT(nextPerPoint, kReducedPixelsPerPoint) << pixels << " pixels, " << points << " points";
    }
  // The main job's photos: 512² at 20 000 points are relaxed on the map itself.
  EXPECT_EQ(relaxationReduction(512 * 512, 20000), 1);
  EXPECT_EQ(relaxationReduction(12'000'000, 100'000), 2);
}

TEST(ReducedDensity, MassivePixelsCountsNonZeroPixels) {
  std::vector<float> values;
  const ImportanceView map = randomMap(values, 33, 17, 3);
  size_t expected = 0;
  for (const float v : values) expected += v > 0;
  EXPECT_EQ(massivePixels(map), expected);
}

std::vector<Sample> randomSamples(ImportanceView map, size_t count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> x(0, map.width), y(0, map.height);
  std::vector<Sample> samples(count);
  for (Sample& s : samples) s.position = {x(random), y(random)};
  return samples;
}

TEST(ReducedDensity, WithoutAReductionTheRelaxationIsTheSameBitForBit) {
  std::vector<float> values;
  const ImportanceView map = randomMap(values, 64, 48, 1);
  std::vector<Sample> a = randomSamples(map, 300, 2), b = a;  // 10 pixels a point: no reduction
  RelaxOptions options;
  options.iterations = 3;
  relaxSamples(map, a, options);
  relaxSamplesReduced(map, b, options);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position.x, b[i].position.x);
    EXPECT_EQ(a[i].position.y, b[i].position.y);
    EXPECT_EQ(a[i].importance, b[i].importance);
  }
}

TEST(ReducedDensity, ReducedRelaxationLowersTheEnergyOnTheFullMap) {
  std::vector<float> values;
  const ImportanceView map = randomMap(values, 403, 301, 4);  // no multiple of the factor: edges stay inside
  for (size_t i = 0; i < values.size(); ++i) values[i] *= static_cast<int>(i % 403) < 201 ? 0.2f : 1.0f;
  std::vector<Sample> samples = randomSamples(map, 200, 7);  // 485 non-zero pixels a point: f = 5
  ASSERT_GT(relaxationReduction(massivePixels(map), samples.size()), 1);
  const std::vector<Vec2> before = positionsOf(samples);
  RelaxOptions options;
  options.iterations = 5;
  const RelaxReport report = relaxSamplesReduced(map, samples, options);
  EXPECT_FALSE(report.iterations.empty());
  for (const Sample& s : samples) {
    ASSERT_TRUE(s.position.x >= 0 && s.position.x < map.width && s.position.y >= 0 && s.position.y < map.height);
    EXPECT_EQ(s.importance, map.at(static_cast<int>(s.position.x), static_cast<int>(s.position.y)));
  }
  PixelLloyd full(map, samples.size());
  EXPECT_LT(full.energy(positionsOf(samples)), 0.7 * full.energy(before));
}

}  // namespace
}  // namespace stipple
