#include <gtest/gtest.h>

#include "tests/test_support.hpp"

namespace stipple {
namespace {

TEST(ExposureFilter, OneStopDoublesTheLight) {
  EXPECT_FLOAT_EQ(testing::at(testing::filtered("exposure=1", testing::constant(1, 1, 0.2f)), 0, 0), 0.4f);
  EXPECT_FLOAT_EQ(testing::at(testing::filtered("exposure=-2", testing::constant(1, 1, 8.0f)), 0, 0), 2.0f);
}


// Declared pixel by pixel (a streamed run runs it on each band alone): any band of rows
// is the same rows of the whole map, bit for bit.
TEST(ExposureFilter, StreamsPixelByPixel) { testing::expectStreamsAsDeclared("exposure=-1.5", cv::Mat(testing::randomMap(23, 40) * 6)); }

}  // namespace
}  // namespace stipple
