// Ordered dither: Bayer matrices are permutations with the recursive
// structure, and a matrix of n² levels renders grey g to within 1/n².
#include "methods/ordered_dither.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace stipple {
namespace {

bool isPermutation(const cv::Mat& m) {
  std::vector<int> values(m.begin<int>(), m.end<int>());
  std::sort(values.begin(), values.end());
  std::vector<int> expected(values.size());
  std::iota(expected.begin(), expected.end(), 0);
  return values == expected;
}

TEST(OrderedDither, BayerMatricesArePermutations) {
  for (int n : {1, 2, 4, 8, 16, 32}) EXPECT_TRUE(isPermutation(bayerMatrix(n))) << n;
}

TEST(OrderedDither, BayerTwoIsTheClassicMatrix) {
  const cv::Mat b = bayerMatrix(2);
  EXPECT_EQ(b.at<int>(0, 0), 0);
  EXPECT_EQ(b.at<int>(0, 1), 2);
  EXPECT_EQ(b.at<int>(1, 0), 3);
  EXPECT_EQ(b.at<int>(1, 1), 1);
}

TEST(OrderedDither, BayerMatricesFollowTheRecursion) {
  for (int n : {2, 4, 8}) {
    const cv::Mat small = bayerMatrix(n), big = bayerMatrix(2 * n), two = bayerMatrix(2);
    for (int y = 0; y < 2 * n; ++y)
      for (int x = 0; x < 2 * n; ++x) {
        EXPECT_EQ(big.at<int>(y, x) / 4, small.at<int>(y % n, x % n));
        EXPECT_EQ(big.at<int>(y, x) % 4, two.at<int>(y / n, x / n));
      }
  }
}

TEST(OrderedDither, NonPowersOfTwoAreRejected) {
  for (int n : {0, 3, 6, -4, 2048}) EXPECT_THROW(bayerMatrix(n), std::invalid_argument) << n;
}

TEST(OrderedDither, ConstantGreyGivesItsFractionOfDots) {
  for (int n : {2, 4, 8, 16}) {
    const cv::Mat matrix = bayerMatrix(n);
    for (int step = 0; step <= 20; ++step) {
      const double g = step / 20.0;
      const cv::Mat dots = thresholdDither(cv::Mat(3 * n, 2 * n, CV_32FC1, cv::Scalar(g)), matrix);
      EXPECT_LE(std::abs(cv::mean(dots)[0] - g), 1.0 / (n * n)) << "n=" << n << " g=" << g;
    }
  }
}

TEST(OrderedDither, ThresholdDitherIsMonotoneInDarkness) {
  const cv::Mat matrix = bayerMatrix(8);
  cv::Mat previous = thresholdDither(cv::Mat(8, 8, CV_32FC1, cv::Scalar(0)), matrix);
  for (int step = 1; step <= 64; ++step) {
    const cv::Mat dots = thresholdDither(cv::Mat(8, 8, CV_32FC1, cv::Scalar(step / 64.0)), matrix);
    EXPECT_EQ(cv::countNonZero(previous > dots), 0) << "a dot disappeared at level " << step;
    previous = dots;
  }
}

TEST(OrderedDither, WhiteNoiseDitherIsUnbiasedAndRepeatable) {
  const cv::Mat grey(200, 200, CV_32FC1, cv::Scalar(0.3));
  const cv::Mat a = whiteNoiseDither(grey, 7), b = whiteNoiseDither(grey, 7);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
  const double sd = std::sqrt(0.3 * 0.7 / grey.total());
  EXPECT_NEAR(cv::mean(a)[0], 0.3, 4 * sd);
  EXPECT_GT(cv::countNonZero(a != whiteNoiseDither(grey, 8)), 0);
}

}  // namespace
}  // namespace stipple
