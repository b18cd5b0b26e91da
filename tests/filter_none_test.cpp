#include <gtest/gtest.h>

#include "tests/test_support.hpp"

namespace stipple {
namespace {

TEST(NoneFilter, ChangesNothing) {
  const cv::Mat original = testing::randomMap(7, 5);
  const FilterImage image = testing::filtered("none", original.clone());
  EXPECT_EQ(cv::norm(image.pixels, original, cv::NORM_INF), 0);
}

}  // namespace
}  // namespace stipple
