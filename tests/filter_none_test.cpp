#include <gtest/gtest.h>

#include "tests/test_support.hpp"

namespace stipple {
namespace {

TEST(NoneFilter, ChangesNothing) {
  const cv::Mat original = testing::randomMap(7, 5);
  const FilterImage image = testing::filtered("none", original.clone());
  EXPECT_EQ(cv::norm(image.pixels, original, cv::NORM_INF), 0);
}


// Declared pixel by pixel (a streamed run runs it on each band alone): any band of rows
// is the same rows of the whole map, bit for bit.
TEST(NoneFilter, StreamsPixelByPixel) { testing::expectStreamsAsDeclared("none", testing::randomMap(23, 40)); }

}  // namespace
}  // namespace stipple
