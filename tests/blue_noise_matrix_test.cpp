// The void-and-cluster matrix: a permutation whose every threshold level is
// blue noise, i.e. has far less low-frequency power than white noise.
#include "methods/blue_noise_matrix.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace stipple {
namespace {

// Mean periodogram |DFT(pattern − mean)|² / ones over the frequencies 0 < |k| ≤ radius.
double lowFrequencyPower(const cv::Mat& pattern, double radius) {
  cv::Mat centred;
  pattern.convertTo(centred, CV_64F);
  const double ones = cv::sum(centred)[0];
  centred -= cv::mean(centred)[0];
  cv::Mat spectrum;
  cv::dft(centred, spectrum, cv::DFT_COMPLEX_OUTPUT);
  const int n = pattern.rows;
  double sum = 0;
  int count = 0;
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      const int ku = u <= n / 2 ? u : u - n, kv = v <= n / 2 ? v : v - n;
      const double k2 = ku * ku + kv * kv;
      if (k2 == 0 || k2 > radius * radius) continue;
      const cv::Vec2d c = spectrum.at<cv::Vec2d>(v, u);
      sum += (c[0] * c[0] + c[1] * c[1]) / ones;
      ++count;
    }
  return sum / count;
}

// The threshold level with `ones` pixels set, as 0 / 1 floats.
cv::Mat level(const cv::Mat& ranks, int ones) {
  cv::Mat set;
  cv::Mat(ranks < ones).convertTo(set, CV_32F, 1.0 / 255);
  return set;
}

cv::Mat whiteNoiseRanks(int n) {
  std::vector<int> values(static_cast<size_t>(n * n));
  std::iota(values.begin(), values.end(), 0);
  std::shuffle(values.begin(), values.end(), std::mt19937(3));
  return cv::Mat(n, n, CV_32SC1, values.data()).clone();
}

TEST(BlueNoiseMatrix, IsAPermutation) {
  for (const cv::Mat& m : {blueNoiseMatrix64(), voidAndClusterMatrix({16, 1.5, 5})}) {
    std::vector<int> values(m.begin<int>(), m.end<int>());
    std::sort(values.begin(), values.end());
    for (size_t i = 0; i < values.size(); ++i) ASSERT_EQ(values[i], static_cast<int>(i));
  }
}

TEST(BlueNoiseMatrix, IsDeterministic) {
  EXPECT_EQ(cv::countNonZero(voidAndClusterMatrix() != blueNoiseMatrix64()), 0);
}

TEST(BlueNoiseMatrix, EveryLevelHasLittleLowFrequencyPower) {
  const cv::Mat blue = blueNoiseMatrix64(), white = whiteNoiseRanks(64);
  for (double fraction : {0.05, 0.1, 0.25, 0.5, 0.75}) {
    const int ones = static_cast<int>(fraction * 64 * 64);
    const double b = lowFrequencyPower(level(blue, ones), 6), w = lowFrequencyPower(level(white, ones), 6);
    EXPECT_LT(b, 0.1 * w) << "fraction " << fraction << ": blue " << b << " white " << w;
  }
}

TEST(BlueNoiseMatrix, SparseLevelsKeepTheirDotsApart) {
  // 10 % of the pixels set: white noise puts neighbours side by side, blue noise does not.
  const cv::Mat ones = level(blueNoiseMatrix64(), 410);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      if (ones.at<float>(y, x) == 0) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (dx || dy) {
            EXPECT_EQ(ones.at<float>((y + dy + 64) % 64, (x + dx + 64) % 64), 0) << x << "," << y;
          }
    }
}

}  // namespace
}  // namespace stipple
