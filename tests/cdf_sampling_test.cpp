// Sampling the cumulative density: exact counts, and density that follows importance.
#include "methods/cdf_sampling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace stipple {
namespace {

using Sampler = std::function<std::vector<Vec2>(const InverseCdf&, size_t)>;

std::vector<std::pair<std::string, Sampler>> samplers() {
  return {{"white", [](const InverseCdf& c, size_t n) { return whiteNoiseCdfPoints(c, n, 11); }},
          {"stratified", [](const InverseCdf& c, size_t n) { return stratifiedCdfPoints(c, n, 11); }},
          {"halton", [](const InverseCdf& c, size_t n) { return haltonCdfPoints(c, n); }}};
}

// Left half density 1, right half 3, and a white (zero) stripe in rows 10..13.
cv::Mat twoToneMap() {
  cv::Mat map(32, 64, CV_32FC1, cv::Scalar(1));
  map(cv::Rect(32, 0, 32, 32)).setTo(3);
  map(cv::Rect(0, 10, 64, 4)).setTo(0);
  return map;
}

TEST(CdfSampling, RadicalInverseMirrorsTheDigits) {
  EXPECT_DOUBLE_EQ(radicalInverse(1, 2), 0.5);
  EXPECT_DOUBLE_EQ(radicalInverse(2, 2), 0.25);
  EXPECT_DOUBLE_EQ(radicalInverse(3, 2), 0.75);
  EXPECT_DOUBLE_EQ(radicalInverse(1, 3), 1.0 / 3);
  EXPECT_DOUBLE_EQ(radicalInverse(5, 3), 7.0 / 9);  // 5 = 12 in base 3 -> 0.21
}

TEST(CdfSampling, ExactCountInsideTheMap) {
  const InverseCdf cdf(twoToneMap());
  for (const auto& [name, sample] : samplers())
    for (size_t n : {size_t{0}, size_t{1}, size_t{7}, size_t{1000}, size_t{1024}}) {
      const std::vector<Vec2> points = sample(cdf, n);
      EXPECT_EQ(points.size(), n) << name;
      for (const Vec2& p : points) ASSERT_TRUE(p.x >= 0 && p.x < 64 && p.y >= 0 && p.y < 32) << name;
    }
}

TEST(CdfSampling, DensityFollowsImportance) {
  const InverseCdf cdf(twoToneMap());
  const size_t n = 4000;
  for (const auto& [name, sample] : samplers()) {
    size_t right = 0, inStripe = 0;
    for (const Vec2& p : sample(cdf, n)) {
      right += p.x >= 32;
      inStripe += p.y >= 10 && p.y < 14;
    }
    EXPECT_EQ(inStripe, 0u) << name << ": points where the importance is zero";
    // 3/4 of the mass is on the right; 4 binomial deviations for white noise.
    const double tolerance = name == "white" ? 4 * std::sqrt(0.75 * 0.25 / n) : 0.01;
    EXPECT_NEAR(static_cast<double>(right) / n, 0.75, tolerance) << name;
  }
}

TEST(CdfSampling, StratifiedPutsOnePointInEveryCellOfAUniformMap) {
  // On a uniform map the inverse CDF is a scaling, so the strata stay visible.
  const InverseCdf cdf(cv::Mat(40, 40, CV_32FC1, cv::Scalar(0.5)));
  cv::Mat count(20, 20, CV_32SC1, cv::Scalar(0));
  for (const Vec2& p : stratifiedCdfPoints(cdf, 400, 3)) ++count.at<int>(static_cast<int>(p.y / 2), static_cast<int>(p.x / 2));
  EXPECT_EQ(cv::countNonZero(count != 1), 0);
}

TEST(CdfSampling, HaltonIsEvenOnAUniformMap) {
  const InverseCdf cdf(cv::Mat(36, 36, CV_32FC1, cv::Scalar(1)));
  cv::Mat count(6, 6, CV_32SC1, cv::Scalar(0));
  for (const Vec2& p : haltonCdfPoints(cdf, 3600)) ++count.at<int>(static_cast<int>(p.y / 6), static_cast<int>(p.x / 6));
  double lo, hi;
  cv::minMaxLoc(count, &lo, &hi);
  EXPECT_GE(lo, 95);  // 100 expected per cell; white noise would spread about ±30
  EXPECT_LE(hi, 105);
}

TEST(CdfSampling, SameSeedSamePoints) {
  const InverseCdf cdf(twoToneMap());
  const auto a = whiteNoiseCdfPoints(cdf, 50, 4), b = whiteNoiseCdfPoints(cdf, 50, 4);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].x == b[i].x && a[i].y == b[i].y);
}

TEST(CdfSampling, AllWhiteMapIsRejected) {
  EXPECT_THROW(InverseCdf(cv::Mat(4, 4, CV_32FC1, cv::Scalar(0))), std::invalid_argument);
}

}  // namespace
}  // namespace stipple
