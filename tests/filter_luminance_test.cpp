#include <gtest/gtest.h>

#include "tests/test_support.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {

cv::Mat rgb(float r, float g, float b) { return cv::Mat(2, 2, CV_32FC3, cv::Scalar(r, g, b)); }

TEST(LuminanceFilter, DefaultWeightsAreRec709) {
  const FilterImage y = testing::filtered("luminance", rgb(1, 0, 0));
  EXPECT_EQ(y.pixels.channels(), 1);
  EXPECT_NEAR(testing::at(y, 1, 1), 0.2126f, 1e-5f);
}

TEST(LuminanceFilter, WeightsAreNormalisedSoWhiteStaysWhite) {
  EXPECT_NEAR(testing::at(testing::filtered("luminance=r:1,g:1,b:0", rgb(1, 1, 1)), 0, 0), 1.0f, 1e-6f);
  EXPECT_NEAR(testing::at(testing::filtered("luminance=r:1,g:0,b:0", rgb(0.3f, 0.9f, 0.9f)), 0, 0), 0.3f, 1e-6f);
  EXPECT_THROW(testing::filtered("luminance=r:0,g:0,b:0", rgb(1, 1, 1)), UserError);
}


// Declared pixel by pixel: any band of rows of RGB light is the same rows of the whole.
TEST(LuminanceFilter, StreamsPixelByPixel) {
  cv::Mat light(40, 23, CV_32FC3);
  cv::RNG(3).fill(light, cv::RNG::UNIFORM, 0.0, 1.0);
  testing::expectStreamsAsDeclared("luminance=r:0.5,g:0.3,b:0.2", light);
}

}  // namespace
}  // namespace stipple
