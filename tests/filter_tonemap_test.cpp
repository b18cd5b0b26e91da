#include "filters/tonemap.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "tests/test_support.hpp"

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

// Flat light has no range: the brightest value becomes white (OpenCV's Mantiuk
// operator asserts on zero contrast; Reinhard's divides 0 by 0).
TEST_P(EveryOperator, MapsFlatLightToWhiteScaledByItsBrightest) {
  const FilterImage grey = testing::filtered(std::string("tonemap=") + GetParam(), testing::constant(6, 4, 5.0f));
  EXPECT_EQ(cv::norm(grey.pixels - 1.0, cv::NORM_INF), 0);
  const FilterImage colour =
      testing::filtered(std::string("tonemap=") + GetParam(), cv::Mat(4, 6, CV_32FC3, cv::Scalar(8, 4, 2)));
  EXPECT_EQ(colour.pixels.at<cv::Vec3f>(3, 5), cv::Vec3f(1, 0.5f, 0.25f));
}

INSTANTIATE_TEST_SUITE_P(Tonemap, EveryOperator, ::testing::Values("reinhard", "drago", "mantiuk", "log"));

TEST(TonemapFilter, LogMapsThePeakToWhite) {
  cv::Mat grey = testing::constant(2, 1, 0.0f);
  grey.at<float>(0, 1) = 99;
  const FilterImage mapped = testing::filtered("tonemap=log", grey);
  EXPECT_NEAR(testing::at(mapped, 1, 0), 1.0f, 1e-6f);
  EXPECT_NEAR(testing::at(mapped, 0, 0), 0.0f, 1e-6f);
}

// Each choice runs its own OpenCV operator with the parameters given (gamma 1):
// the filter's output is the operator's, channel order and all.
TEST(TonemapFilter, RunsTheNamedOpenCvOperator) {
  const cv::Mat light = hdrScene();
  cv::Mat bgr, expected;
  cv::cvtColor(light, bgr, cv::COLOR_RGB2BGR);
  const std::vector<std::pair<std::string, cv::Ptr<cv::Tonemap>>> cases{
      {"tonemap=reinhard", cv::createTonemapReinhard(1.0f, 0.0f, 1.0f, 0.0f)},
      {"tonemap=op:reinhard,intensity:-1,light_adapt:0.5", cv::createTonemapReinhard(1.0f, -1.0f, 0.5f, 0.0f)},
      {"tonemap=drago", cv::createTonemapDrago(1.0f, 1.0f, 0.85f)},
      {"tonemap=op:drago,bias:0.7", cv::createTonemapDrago(1.0f, 1.0f, 0.7f)},
      {"tonemap=mantiuk", cv::createTonemapMantiuk(1.0f, 0.7f, 1.0f)},
      {"tonemap=op:mantiuk,scale:0.8,saturation:1.2", cv::createTonemapMantiuk(1.0f, 0.8f, 1.2f)}};
  for (const auto& [spec, op] : cases) {
    op->process(bgr, expected);
    cv::cvtColor(expected, expected, cv::COLOR_BGR2RGB);
    cv::patchNaNs(expected, 0);
    cv::Mat clipped = cv::min(cv::max(expected, 0.0), 1.0);
    EXPECT_LT(cv::norm(testing::filtered(spec, light.clone()).pixels, clipped, cv::NORM_INF), 1e-6) << spec;
  }
}

// Why a streamed run refuses it (BandStreaming::Kind::WholePicture): a band of rows
// without the sun is mapped by its own peak, not the picture's, so its tones differ.
TEST_P(EveryOperator, ABandAloneIsNotTheWholePicturesRows) {
  const std::string spec = std::string("tonemap=") + GetParam();
  EXPECT_EQ(parseFilterSpec(spec).info->role.streaming.kind, BandStreaming::Kind::WholePicture);
  const cv::Mat scene = hdrScene();
  const cv::Mat whole = testing::filtered(spec, scene.clone()).pixels;
  EXPECT_GT(cv::norm(testing::filteredRows(spec, scene, 0, 4, 0), whole.rowRange(0, 4), cv::NORM_INF), 0.01);
}

}  // namespace
}  // namespace stipple
