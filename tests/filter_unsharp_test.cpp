#include <gtest/gtest.h>

#include "tests/test_support.hpp"

namespace stipple {
namespace {

TEST(UnsharpFilter, LeavesFlatAreasAlone) {
  const FilterImage flat = testing::filtered("unsharp=2", testing::constant(20, 10, 0.4f));
  EXPECT_LT(cv::norm(flat.pixels - 0.4f, cv::NORM_INF), 1e-6);
}

TEST(UnsharpFilter, OvershootsOnTheDarkSideOfAnEdgeAndNeverGoesNegative) {
  const FilterImage sharp = testing::filtered("unsharp=sigma:2,amount:2", testing::stepEdge(40, 4, 0.2f, 0.8f));
  EXPECT_GT(testing::at(sharp, 20, 1), 0.8f);   // just inside the dark side: more dots at the edge
  EXPECT_LT(testing::at(sharp, 19, 1), 0.2f);   // just inside the light side: fewer
  EXPECT_NEAR(testing::at(sharp, 39, 1), 0.8f, 1e-4f);  // far away: unchanged
  double lowest = 0;
  cv::minMaxLoc(testing::filtered("unsharp=sigma:2,amount:20", testing::stepEdge(40, 4, 0.0f, 1.0f)).pixels, &lowest);
  EXPECT_GE(lowest, 0.0);
}

// Step 0.2 | 0.8 between x = 19 and 20: the blur at x = 20 is 0.2 + 0.6 Phi(0.5 / sigma),
// so unsharp gives 0.8 + amount (0.8 - blur) = 0.8 + 2 (0.6 - 0.6 Phi(0.25)) = 1.28155.
TEST(UnsharpFilter, MatchesTheFormulaAtAStepEdge) {
  const FilterImage sharp = testing::filtered("unsharp=sigma:2,amount:2", testing::stepEdge(40, 4, 0.2f, 0.8f));
  EXPECT_NEAR(testing::at(sharp, 20, 1), 1.28155f, 0.005f);
  EXPECT_EQ(testing::at(sharp, 19, 1), 0.0f);  // its mirror image, 0.2 - 0.48155, clipped at 0
}


// Declared band by band with the blur's rows around it.
TEST(UnsharpFilter, StreamsWithTheRowsItsBlurReaches) {
  testing::expectStreamsAsDeclared("unsharp=sigma:1.5,amount:2", testing::randomMap(31, 60));
}

}  // namespace
}  // namespace stipple
