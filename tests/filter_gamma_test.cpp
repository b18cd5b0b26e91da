#include <gtest/gtest.h>

#include "tests/test_support.hpp"

namespace stipple {
namespace {
using testing::constant;
using testing::filtered;

TEST(GammaFilter, SquaresAQuarterToOneSixteenth) {
  EXPECT_NEAR(testing::at(filtered("gamma=2", constant(3, 2, 0.25f)), 2, 1), 0.0625f, 1e-6f);
}

TEST(GammaFilter, KeepsBlackAndWhiteAndLightensMidtones) {
  EXPECT_FLOAT_EQ(testing::at(filtered("gamma=1.8", constant(1, 1, 0.0f)), 0, 0), 0.0f);
  EXPECT_FLOAT_EQ(testing::at(filtered("gamma=1.8", constant(1, 1, 1.0f)), 0, 0), 1.0f);
  EXPECT_LT(testing::at(filtered("gamma=1.8", constant(1, 1, 0.5f)), 0, 0), 0.5f);
}


// Declared pixel by pixel (a streamed run runs it on each band alone): any band of rows
// is the same rows of the whole map, bit for bit.
TEST(GammaFilter, StreamsPixelByPixel) { testing::expectStreamsAsDeclared("gamma=1.7", testing::randomMap(23, 40)); }

}  // namespace
}  // namespace stipple
