// Image error measures: exact values on constructed pairs.
#include "compare/image_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stipple {
namespace {

// A smooth test image: a few low-frequency waves in [0.1, 0.9].
cv::Mat smoothImage(int w, int h) {
  cv::Mat m(h, w, CV_32FC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      m.at<float>(y, x) = static_cast<float>(0.5 + 0.2 * std::sin(x * 0.21) * std::cos(y * 0.13) + 0.2 * std::sin((x + y) * 0.07));
  return m;
}

cv::Mat noiseImage(int w, int h, int seed) {
  cv::Mat m(h, w, CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, 1);
  return m;
}

TEST(ImageError, IdenticalImagesHaveNoError) {
  const cv::Mat a = noiseImage(64, 48, 1);
  const ImageError e = compareImages(a, a, 1.5);
  EXPECT_EQ(e.mse, 0);
  EXPECT_TRUE(std::isinf(e.psnr));
  EXPECT_NEAR(e.ssim, 1, 1e-9);
  EXPECT_EQ(e.shifted.dx, 0);
  EXPECT_EQ(e.shifted.dy, 0);
  EXPECT_EQ(e.tone, 0);
}

TEST(ImageError, ConstantOffsetHasItsSquareAsMse) {
  const cv::Mat a = smoothImage(50, 40);
  const cv::Mat b = a + 0.1;
  EXPECT_NEAR(meanSquaredError(a, b), 0.01, 1e-7);
  EXPECT_NEAR(peakSignalToNoise(0.01), 20, 1e-12);
  EXPECT_NEAR(toneError(a, b), 0.1, 1e-6);
  EXPECT_NEAR(toneError(b, a), -0.1, 1e-6);
}

TEST(ImageError, MseOfAKnownDifference) {
  cv::Mat a(10, 10, CV_32FC1, cv::Scalar(0)), b = a.clone();
  b(cv::Rect(0, 0, 5, 10)).setTo(1);  // half the pixels differ by 1
  EXPECT_DOUBLE_EQ(meanSquaredError(a, b), 0.5);
}

TEST(ImageError, EyeFilterKeepsGreyAndAveragesACheckerboard) {
  cv::Mat board(64, 64, CV_32FC1);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) board.at<float>(y, x) = static_cast<float>((x + y) % 2);
  const cv::Mat seen = eyeFilter(board, 1.5);
  double lo, hi;
  cv::minMaxLoc(seen, &lo, &hi);
  EXPECT_NEAR(lo, 0.5, 1e-3);
  EXPECT_NEAR(hi, 0.5, 1e-3);
  const cv::Mat grey = eyeFilter(cv::Mat(20, 20, CV_32FC1, cv::Scalar(0.3)), 2.0);
  cv::minMaxLoc(grey, &lo, &hi);
  EXPECT_NEAR(lo, 0.3, 1e-6);
  EXPECT_NEAR(hi, 0.3, 1e-6);
}

TEST(ImageError, BestShiftRecoversAKnownHalfPixelShift) {
  const cv::Mat original = smoothImage(96, 80);
  const cv::Mat moved = translated(original, 0.5, -0.25);
  const ShiftedError best = bestShiftError(original, moved);
  EXPECT_DOUBLE_EQ(best.dx, -0.5);
  EXPECT_DOUBLE_EQ(best.dy, 0.25);
  EXPECT_LT(best.mse, 0.05 * meanSquaredError(original, moved));
}

TEST(ImageError, BestShiftNeverExceedsTheUnshiftedError) {
  const cv::Mat a = eyeFilter(noiseImage(40, 40, 2), 1.5), b = eyeFilter(noiseImage(40, 40, 3), 1.5);
  EXPECT_LE(bestShiftError(a, b).mse, meanSquaredError(a, b));
}

TEST(ImageError, SsimIsSymmetricAndBelowOneForDifferentImages) {
  const cv::Mat a = smoothImage(64, 64), b = eyeFilter(noiseImage(64, 64, 4), 1.0);
  const double ab = structuralSimilarity(a, b);
  EXPECT_NEAR(ab, structuralSimilarity(b, a), 1e-12);
  EXPECT_LT(ab, 0.5);
  EXPECT_LT(structuralSimilarity(a, a * 0.5f), 1.0);
}

TEST(ImageError, SsimOfAConstantPairFollowsTheLuminanceTerm) {
  // No variance anywhere: SSIM = (2 μx μy + C1) / (μx² + μy² + C1).
  const double x = 0.4, y = 0.6, c1 = 1e-4;
  const double expected = (2 * x * y + c1) / (x * x + y * y + c1);
  EXPECT_NEAR(structuralSimilarity(cv::Mat(30, 30, CV_32FC1, cv::Scalar(x)), cv::Mat(30, 30, CV_32FC1, cv::Scalar(y))),
              expected, 1e-6);
}

}  // namespace
}  // namespace stipple
