#include <gtest/gtest.h>

#include "tests/test_support.hpp"

namespace stipple {
namespace {

TEST(BrightnessFilter, ABrighterPictureHasLessDarkness) {
  EXPECT_NEAR(testing::at(testing::filtered("brightness=0.2", testing::constant(1, 1, 0.5f)), 0, 0), 0.3f, 1e-6f);
  EXPECT_NEAR(testing::at(testing::filtered("brightness=-0.2", testing::constant(1, 1, 0.5f)), 0, 0), 0.7f, 1e-6f);
}

TEST(BrightnessFilter, ClipsToZeroOne) {
  EXPECT_FLOAT_EQ(testing::at(testing::filtered("brightness=0.5", testing::constant(1, 1, 0.2f)), 0, 0), 0.0f);
  EXPECT_FLOAT_EQ(testing::at(testing::filtered("brightness=-0.5", testing::constant(1, 1, 0.8f)), 0, 0), 1.0f);
}


// Declared pixel by pixel (a streamed run runs it on each band alone): any band of rows
// is the same rows of the whole map, bit for bit.
TEST(BrightnessFilter, StreamsPixelByPixel) { testing::expectStreamsAsDeclared("brightness=0.15", testing::randomMap(23, 40)); }

}  // namespace
}  // namespace stipple
