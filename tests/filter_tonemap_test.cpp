#include "filters/tonemap.hpp"

#include <gtest/gtest.h>

#include "tests/filter_test_support.hpp"

namespace stipple {
namespace {

// Five decades of light: a sky gradient from 0.01 to 10 and a sun at 1000.
cv::Mat hdrScene() {
  cv::Mat light(16, 64, CV_32FC3);
  for (int x = 0; x < light.cols; ++x) {
    const float v = 0.01f * std::pow(1000.0f, x / 63.0f);
    light.col(x).setTo(cv::Scalar(v, v * 0.9f, v * 0.8f));
  }
  light(cv::Rect(60, 6, 4, 4)).setTo(cv::Scalar(1000, 1000, 1000));
  return light;
}

float luminanceAt(const cv::Mat& light, int x, int y) {
  const cv::Vec3f c = light.at<cv::Vec3f>(y, x);
  return 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2];
}

class EveryOperator : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryOperator, MapsFiveDecadesIntoZeroOneKeepingTheOrder) {
  const FilterImage mapped = testing::filtered(std::string("tonemap=") + GetParam(), hdrScene());
  double lo = 0, hi = 0;
  cv::minMaxLoc(mapped.pixels.reshape(1), &lo, &hi);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_EQ(cv::countNonZero(mapped.pixels.reshape(1) != mapped.pixels.reshape(1)), 0);  // no NaN
  EXPECT_LT(luminanceAt(mapped.pixels, 2, 2), luminanceAt(mapped.pixels, 30, 2));
  EXPECT_LT(luminanceAt(mapped.pixels, 30, 2), luminanceAt(mapped.pixels, 58, 2));
  // The sky keeps visible tone, instead of all light going to the sun.
  EXPECT_GT(luminanceAt(mapped.pixels, 30, 2), 0.02f);
}

TEST_P(EveryOperator, LeavesBlackBlackAndWorksOnGrey) {
  const FilterImage black = testing::filtered(std::string("tonemap=") + GetParam(), testing::constant(8, 8, 0.0f));
  EXPECT_EQ(cv::norm(black.pixels, cv::NORM_INF), 0);
  cv::Mat grey = testing::constant(8, 8, 0.5f);
  grey.at<float>(4, 4) = 500;
  const FilterImage mapped = testing::filtered(std::string("tonemap=") + GetParam(), grey);
  EXPECT_EQ(mapped.pixels.channels(), 1);
  EXPECT_GT(testing::at(mapped, 4, 4), testing::at(mapped, 0, 0));
}

INSTANTIATE_TEST_SUITE_P(Tonemap, EveryOperator, ::testing::Values("reinhard", "drago", "mantiuk", "log"));

TEST(TonemapFilter, LogMapsThePeakToWhite) {
  cv::Mat grey = testing::constant(2, 1, 0.0f);
  grey.at<float>(0, 1) = 99;
  const FilterImage mapped = testing::filtered("tonemap=log", grey);
  EXPECT_NEAR(testing::at(mapped, 1, 0), 1.0f, 1e-6f);
  EXPECT_NEAR(testing::at(mapped, 0, 0), 0.0f, 1e-6f);
}

TEST(TonemapFilter, CountsItsRuns) {
  const long before = toneMappingRuns();
  testing::filtered("tonemap=log", testing::constant(2, 2, 3.0f));
  EXPECT_EQ(toneMappingRuns(), before + 1);
}

}  // namespace
}  // namespace stipple
