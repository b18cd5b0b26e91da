#include <gtest/gtest.h>

#include "tests/test_support.hpp"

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

// At a unit impulse the two Gaussians peak at 1/(2 pi s^2): the centre is
// gain * (1/(2 pi sigma^2) - 1/(2 pi (ratio sigma)^2)) = (1 - 1/4) / (8 pi) here.
TEST(DogFilter, AnImpulseGivesTheDifferenceOfTheGaussianPeaks) {
  cv::Mat impulse = testing::constant(61, 61, 0.0f);
  impulse.at<float>(30, 30) = 1;
  const FilterImage edges = testing::filtered("dog=sigma:2,ratio:2,gain:1", impulse);
  EXPECT_NEAR(testing::at(edges, 30, 30), 0.75 / (8 * CV_PI), 0.0298 * 0.02);
}


// Declared band by band with the outer blur's rows around it (the inner one reaches less).
TEST(DogFilter, StreamsWithTheRowsItsOuterBlurReaches) {
  testing::expectStreamsAsDeclared("dog=sigma:1,ratio:2.2,gain:3", testing::randomMap(31, 60));
}

}  // namespace
}  // namespace stipple
