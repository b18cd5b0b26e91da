// Numerical stability on stiff inputs: huge dynamic range, a lone bright pixel,
// forty levels of subdivision, tiny and huge maps.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/sampler.hpp"
#include "core/tiling.hpp"

namespace stipple {
namespace {

void expectWellFormed(const SampleSet& set, int width, int height) {
  std::set<uint64_t> values;
  for (const Sample& s : set.samples) {
    ASSERT_TRUE(std::isfinite(s.position.x) && std::isfinite(s.position.y));
    EXPECT_GE(s.position.x, 0);
    EXPECT_LT(s.position.x, width);
    EXPECT_GE(s.position.y, 0);
    EXPECT_LT(s.position.y, height);
    EXPECT_LT(static_cast<double>(s.value), set.magnitude * s.importance);
    values.insert(s.value);
  }
  EXPECT_EQ(values.size(), set.samples.size()) << "no point emitted twice";
}

TEST(ExtremeCases, OneBrightPixelOverTwelveDecadesOfBackground) {
  const int w = 512, h = 512;
  std::vector<float> pixels(static_cast<size_t>(w) * h, 1e-3f);
  pixels[300 * w + 200] = 1e9f;
  const MaxPyramid pyramid({pixels.data(), w, h, w});
  const SampleSet set = sampleCount(pyramid, 2000, SamplingDomain::forImage(w, h));
  ASSERT_EQ(set.samples.size(), 2000u);
  expectWellFormed(set, w, h);
  size_t inPixel = 0;
  for (const Sample& s : set.samples) inPixel += static_cast<int>(s.position.x) == 200 && static_cast<int>(s.position.y) == 300;
  // The pixel holds 1e9 / (1e9 + 262 143 * 1e-3) of the importance: all but a fraction of a point.
  EXPECT_GE(inPixel, 1999u);
}

TEST(ExtremeCases, FortyLevelsDeepInATinyWindowOfAHugeReference) {
  // A 4x4 window of an image 3e8 pixels wide: ten points there sit at level
  // ~43, where values exceed 2^53 (exact only as integers) and tiles are far
  // below a pixel.
  std::vector<float> pixels(16, 1.0f);
  const MaxPyramid pyramid({pixels.data(), 4, 4, 4});
  const SamplingDomain domain{3e8, {1.5e8, 0.9e8}};
  const SampleSet set = sampleCount(pyramid, 10, domain);
  ASSERT_EQ(set.samples.size(), 10u);
  expectWellFormed(set, 4, 4);
  EXPECT_GE(set.stats.deepestLevel, 40);
  EXPECT_FALSE(set.stats.depthLimitReached);
  uint64_t largest = 0;
  for (const Sample& s : set.samples) largest = std::max(largest, s.value);
  EXPECT_GT(largest, uint64_t{1} << 53);
  EXPECT_LT(set.stats.trianglesVisited, 2000u) << "only the path to the window is subdivided";
}

TEST(ExtremeCases, DepthLimitIsReportedNotOverflowed) {
  std::vector<float> pixels(4, 1.0f);
  const MaxPyramid pyramid({pixels.data(), 2, 2, 2});
  const SamplingDomain domain{1e15, {1e14, 1e14}};
  const SampleSet set = sampleByMagnitude(pyramid, 1e30, domain);
  expectWellFormed(set, 2, 2);
  EXPECT_TRUE(set.stats.depthLimitReached);
  EXPECT_LE(set.stats.deepestLevel, kDeepestLevel);
}

TEST(ExtremeCases, TinyMaps) {
  for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 2}, std::pair{3, 1}}) {
    std::vector<float> pixels(static_cast<size_t>(w) * h, 0.7f);
    const MaxPyramid pyramid({pixels.data(), w, h, w});
    for (size_t n : {1u, 2u, 50u, 5000u}) {
      const SampleSet set = sampleCount(pyramid, n, SamplingDomain::forImage(w, h));
      ASSERT_EQ(set.samples.size(), n) << w << "x" << h;
      expectWellFormed(set, w, h);
    }
  }
}

TEST(ExtremeCases, HugeMapWithFewPoints) {
  const int w = 16384, h = 8192;  // 134 M pixels
  std::vector<float> pixels(static_cast<size_t>(w) * h, 0.0f);
  pixels[static_cast<size_t>(8000) * w + 16000] = 0.5f;
  pixels[static_cast<size_t>(10) * w + 10] = 0.5f;
  const MaxPyramid pyramid({pixels.data(), w, h, w});
  const SampleSet set = sampleCount(pyramid, 2, SamplingDomain::forImage(w, h));
  ASSERT_EQ(set.samples.size(), 2u);
  expectWellFormed(set, w, h);
}

}  // namespace
}  // namespace stipple
