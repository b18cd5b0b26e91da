#include <gtest/gtest.h>

#include "tests/test_support.hpp"

namespace stipple {
namespace {

TEST(InvertFilter, TurnsDarknessIntoLightness) {
  EXPECT_NEAR(testing::at(testing::filtered("invert", testing::constant(1, 1, 0.3f)), 0, 0), 0.7f, 1e-6f);
}

TEST(InvertFilter, TwiceIsTheIdentity) {
  const cv::Mat original = testing::randomMap(17, 9);
  const FilterImage once = testing::filtered("invert", original.clone());
  const FilterImage twice = testing::filtered("invert", once.pixels.clone());
  EXPECT_LT(cv::norm(twice.pixels, original, cv::NORM_INF), 1e-6);
}


// Declared pixel by pixel (a streamed run runs it on each band alone): any band of rows
// is the same rows of the whole map, bit for bit.
TEST(InvertFilter, StreamsPixelByPixel) { testing::expectStreamsAsDeclared("invert", cv::Mat(testing::randomMap(23, 40) * 1.5)); }

}  // namespace
}  // namespace stipple
