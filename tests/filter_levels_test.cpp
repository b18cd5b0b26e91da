#include <gtest/gtest.h>

#include "tests/test_support.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {
using testing::constant;
using testing::filtered;

TEST(LevelsFilter, StretchesBlackToWhiteOntoZeroToOne) {
  const char* spec = "levels=black:0.2,white:0.6";
  EXPECT_NEAR(testing::at(filtered(spec, constant(1, 1, 0.4f)), 0, 0), 0.5f, 1e-6f);
  EXPECT_FLOAT_EQ(testing::at(filtered(spec, constant(1, 1, 0.1f)), 0, 0), 0.0f);
  EXPECT_FLOAT_EQ(testing::at(filtered(spec, constant(1, 1, 0.9f)), 0, 0), 1.0f);
}

TEST(LevelsFilter, DefaultsOnlyClipToZeroOne) {
  EXPECT_FLOAT_EQ(testing::at(filtered("levels", constant(1, 1, 1.7f)), 0, 0), 1.0f);
  EXPECT_FLOAT_EQ(testing::at(filtered("levels", constant(1, 1, 0.3f)), 0, 0), 0.3f);
}

TEST(LevelsFilter, WhiteBelowBlackIsAUserError) {
  EXPECT_THROW(filtered("levels=black:0.6,white:0.6", constant(1, 1, 0.5f)), UserError);
}


// Declared pixel by pixel (a streamed run runs it on each band alone): any band of rows
// is the same rows of the whole map, bit for bit.
TEST(LevelsFilter, StreamsPixelByPixel) { testing::expectStreamsAsDeclared("levels=black:0.1,white:0.7", testing::randomMap(23, 40)); }

}  // namespace
}  // namespace stipple
