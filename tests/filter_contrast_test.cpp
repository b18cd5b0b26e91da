#include <gtest/gtest.h>

#include "tests/test_support.hpp"

namespace stipple {
namespace {

TEST(ContrastFilter, ScalesAboutThePivot) {
  EXPECT_NEAR(testing::at(testing::filtered("contrast=2", testing::constant(1, 1, 0.6f)), 0, 0), 0.7f, 1e-6f);
  EXPECT_NEAR(testing::at(testing::filtered("contrast=2", testing::constant(1, 1, 0.5f)), 0, 0), 0.5f, 1e-6f);
  EXPECT_NEAR(testing::at(testing::filtered("contrast=factor:0.5,pivot:0", testing::constant(1, 1, 0.6f)), 0, 0),
              0.3f, 1e-6f);
}

TEST(ContrastFilter, ClipsToZeroOne) {
  EXPECT_FLOAT_EQ(testing::at(testing::filtered("contrast=10", testing::constant(1, 1, 0.9f)), 0, 0), 1.0f);
  EXPECT_FLOAT_EQ(testing::at(testing::filtered("contrast=10", testing::constant(1, 1, 0.1f)), 0, 0), 0.0f);
}


// Declared pixel by pixel (a streamed run runs it on each band alone): any band of rows
// is the same rows of the whole map, bit for bit.
TEST(ContrastFilter, StreamsPixelByPixel) { testing::expectStreamsAsDeclared("contrast=factor:1.8,pivot:0.4", testing::randomMap(23, 40)); }

}  // namespace
}  // namespace stipple
