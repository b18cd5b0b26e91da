#include <gtest/gtest.h>

#include "tests/test_support.hpp"

namespace stipple {
namespace {

TEST(BlurFilter, KeepsTheMean) {
  const cv::Mat original = testing::randomMap(64, 48);
  const FilterImage blurred = testing::filtered("blur=sigma:3", original.clone());
  EXPECT_NEAR(cv::mean(blurred.pixels)[0], cv::mean(original)[0], 2e-3);
}

TEST(BlurFilter, SmoothsNoiseAndLeavesAFlatMapFlat) {
  const cv::Mat original = testing::randomMap(64, 48);
  cv::Scalar meanBefore, sdBefore, meanAfter, sdAfter;
  cv::meanStdDev(original, meanBefore, sdBefore);
  cv::meanStdDev(testing::filtered("blur=2", original.clone()).pixels, meanAfter, sdAfter);
  EXPECT_LT(sdAfter[0], sdBefore[0] / 3);
  const FilterImage flat = testing::filtered("blur=5", testing::constant(20, 10, 0.4f));
  EXPECT_LT(cv::norm(flat.pixels - 0.4f, cv::NORM_INF), 1e-6);
}

// An impulse spreads into the Gaussian itself: total 1, variance sigma^2 per axis
// (a box blur, or a sigma passed wrongly, would give another spread).
TEST(BlurFilter, SpreadsAnImpulseWithVarianceSigmaSquared) {
  cv::Mat impulse = testing::constant(41, 41, 0.0f);
  impulse.at<float>(20, 20) = 1;
  const FilterImage blurred = testing::filtered("blur=2", impulse);
  double total = 0, variance = 0;
  for (int y = 0; y < 41; ++y)
    for (int x = 0; x < 41; ++x) {
      total += testing::at(blurred, x, y);
      variance += testing::at(blurred, x, y) * (x - 20) * (x - 20);
    }
  EXPECT_NEAR(total, 1.0, 1e-5);
  EXPECT_NEAR(variance, 4.0, 0.02);
}

}  // namespace
}  // namespace stipple
