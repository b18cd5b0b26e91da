#include <gtest/gtest.h>

#include "tests/test_support.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {

TEST(ResizeFilter, HalvesTheSizeKeepsTheMeanAndScalesTheDomain) {
  const cv::Mat original = testing::randomMap(40, 30);
  FilterImage image{original.clone(), SamplingDomain{100, {10, 4}}};
  parseFilterSpec("resize=0.5").run(image);
  EXPECT_EQ(image.pixels.cols, 20);
  EXPECT_EQ(image.pixels.rows, 15);
  EXPECT_NEAR(cv::mean(image.pixels)[0], cv::mean(original)[0], 1e-5);
  EXPECT_DOUBLE_EQ(image.domain.referenceSize, 50);
  EXPECT_DOUBLE_EQ(image.domain.origin.x, 5);
  EXPECT_DOUBLE_EQ(image.domain.origin.y, 2);
}

TEST(ResizeFilter, AWidthKeepsTheAspectRatio) {
  const FilterImage image = testing::filtered("resize=width:80", testing::randomMap(40, 30));
  EXPECT_EQ(image.pixels.cols, 80);
  EXPECT_EQ(image.pixels.rows, 60);
  EXPECT_DOUBLE_EQ(image.domain.referenceSize, 80);
  EXPECT_THROW(testing::filtered("resize=width:80,height:10", testing::randomMap(40, 30)), UserError);
}

TEST(ResizeFilter, RefusesAnAbsurdSize) {
  EXPECT_THROW(testing::filtered("resize=width:100000", testing::randomMap(40, 30)), UserError);
}

TEST(ResizeFilter, HalvingAveragesEachTwoByTwoBlock) {
  const cv::Mat original = testing::randomMap(8, 6);
  const FilterImage image = testing::filtered("resize=0.5", original.clone());
  const float block = (original.at<float>(2, 4) + original.at<float>(2, 5) + original.at<float>(3, 4) +
                       original.at<float>(3, 5)) / 4;
  EXPECT_NEAR(testing::at(image, 2, 1), block, 1e-6f);
}

}  // namespace
}  // namespace stipple
