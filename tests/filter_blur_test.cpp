#include <gtest/gtest.h>

#include "tests/test_support.hpp"

namespace stipple {
namespace {

TEST(BlurFilter, KeepsTheMean) {
  const cv::Mat original = testing::randomMap(64, 48);
  const FilterImage blurred = testing::filtered("blur=sigma:3", original.clone());
  EXPECT_NEAR(cv::mean(blurred.pixels)[0], cv::mean(original)[0], 2e-3);
}

TEST(BlurFilter, SmoothsNoiseAndLeavesAFlatMapFlat) {
  const cv::Mat original = testing::randomMap(64, 48);
  cv::Scalar meanBefore, sdBefore, meanAfter, sdAfter;
  cv::meanStdDev(original, meanBefore, sdBefore);
  cv::meanStdDev(testing::filtered("blur=2", original.clone()).pixels, meanAfter, sdAfter);
  EXPECT_LT(sdAfter[0], sdBefore[0] / 3);
  const FilterImage flat = testing::filtered("blur=5", testing::constant(20, 10, 0.4f));
  EXPECT_LT(cv::norm(flat.pixels - 0.4f, cv::NORM_INF), 1e-6);
}

// An impulse spreads into the Gaussian itself: total 1, variance sigma^2 per axis
// (a box blur, or a sigma passed wrongly, would give another spread).
TEST(BlurFilter, SpreadsAnImpulseWithVarianceSigmaSquared) {
  cv::Mat impulse = testing::constant(41, 41, 0.0f);
  impulse.at<float>(20, 20) = 1;
  const FilterImage blurred = testing::filtered("blur=2", impulse);
  double total = 0, variance = 0;
  for (int y = 0; y < 41; ++y)
    for (int x = 0; x < 41; ++x) {
      total += testing::at(blurred, x, y);
      variance += testing::at(blurred, x, y) * (x - 20) * (x - 20);
    }
  EXPECT_NEAR(total, 1.0, 1e-5);
  EXPECT_NEAR(variance, 4.0, 0.02);
}


// The rows a streamed run reads around a band are the kernel's reach: an impulse's blur
// is non-zero on exactly 2 r + 1 rows, r = gaussianReach(sigma).
TEST(BlurFilter, TheKernelReachesGaussianReachRows) {
  for (const double sigma : {0.1, 0.7, 1.0, 2.5, 3.3}) {
    cv::Mat impulse = testing::constant(9, 81, 0.0f);
    impulse.at<float>(40, 4) = 1;
    const FilterImage blurred = testing::filtered("blur=" + std::to_string(sigma), impulse);
    const int reach = gaussianReach(sigma);
    EXPECT_GT(testing::at(blurred, 4, 40 - reach), 0) << sigma;
    EXPECT_GT(testing::at(blurred, 4, 40 + reach), 0) << sigma;
    EXPECT_EQ(testing::at(blurred, 4, 40 - reach - 1), 0) << sigma;
    EXPECT_EQ(testing::at(blurred, 4, 40 + reach + 1), 0) << sigma;
  }
  EXPECT_EQ(gaussianReach(1), 4);
  EXPECT_EQ(gaussianReach(2.5), 10);
}

// Declared band by band with the kernel's rows around: mirrored at the map's own top
// and bottom, real rows elsewhere, any band equals the whole map's rows bit for bit.
// (At sigma 0.1 the kernel's outer taps weigh e^-50 and change no float: its one row
// around is then more than needed, so the smallest blur checked is 0.4.)
TEST(BlurFilter, StreamsWithTheRowsItsKernelReaches) {
  testing::expectStreamsAsDeclared("blur=2.5", testing::randomMap(31, 70));
  testing::expectStreamsAsDeclared("blur=0.4", testing::randomMap(31, 20));
}

}  // namespace
}  // namespace stipple
