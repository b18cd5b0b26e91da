#include <gtest/gtest.h>

#include "tests/filter_test_support.hpp"

namespace stipple {
namespace {

TEST(DogFilter, AFlatMapHasNoEdges) {
  const FilterImage edges = testing::filtered("dog", testing::constant(30, 10, 0.6f));
  EXPECT_LT(cv::norm(edges.pixels, cv::NORM_INF), 1e-5);
}

TEST(DogFilter, PeaksAtTheEdgeAndVanishesFarFromIt) {
  const FilterImage edges = testing::filtered("dog=sigma:1,ratio:2,gain:1", testing::stepEdge(60, 3, 0.0f, 1.0f));
  cv::Point peak;
  cv::minMaxLoc(edges.pixels.row(1), nullptr, nullptr, nullptr, &peak);
  EXPECT_NEAR(peak.x, 30, 3);
  EXPECT_LT(testing::at(edges, 2, 1), 1e-4f);
  EXPECT_LT(testing::at(edges, 57, 1), 1e-4f);
}

}  // namespace
}  // namespace stipple
