#include <gtest/gtest.h>

#include "tests/filter_test_support.hpp"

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

}  // namespace
}  // namespace stipple
