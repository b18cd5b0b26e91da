#include <gtest/gtest.h>

#include "tests/test_support.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {

TEST(CropFilter, KeepsTheRectangleAndMovesTheDomainOrigin) {
  const cv::Mat original = testing::randomMap(40, 30);
  FilterImage image{original.clone(), SamplingDomain::forImage(40, 30)};
  parseFilterSpec("crop=x:10,y:5,width:20,height:8").run(image);
  EXPECT_EQ(image.pixels.cols, 20);
  EXPECT_EQ(image.pixels.rows, 8);
  EXPECT_FLOAT_EQ(image.pixels.at<float>(0, 0), original.at<float>(5, 10));
  EXPECT_FLOAT_EQ(image.pixels.at<float>(7, 19), original.at<float>(12, 29));
  EXPECT_DOUBLE_EQ(image.domain.origin.x, 10);
  EXPECT_DOUBLE_EQ(image.domain.origin.y, 5);
  EXPECT_DOUBLE_EQ(image.domain.referenceSize, 40);  // the tiling stays the full image's
}

TEST(CropFilter, DefaultsToTheRestOfTheImage) {
  const FilterImage image = testing::filtered("crop=x:30", testing::randomMap(40, 30));
  EXPECT_EQ(image.pixels.cols, 10);
  EXPECT_EQ(image.pixels.rows, 30);
}

TEST(CropFilter, ARectangleOutsideTheImageIsAUserError) {
  EXPECT_THROW(testing::filtered("crop=x:40", testing::randomMap(40, 30)), UserError);
  EXPECT_THROW(testing::filtered("crop=x:30,width:11", testing::randomMap(40, 30)), UserError);
}

}  // namespace
}  // namespace stipple
