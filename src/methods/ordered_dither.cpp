#include "methods/ordered_dither.hpp"

#include <random>
#include <stdexcept>

namespace stipple {

cv::Mat bayerMatrix(int n) {
  if (n < 1 || n > 1024 || (n & (n - 1)) != 0) throw std::invalid_argument("bayerMatrix: n must be a power of two");
  if (n == 1) return cv::Mat(1, 1, CV_32SC1, cv::Scalar(0));
  const cv::Mat half = bayerMatrix(n / 2);
  cv::Mat m(n, n, CV_32SC1);
  const int h = n / 2;
  // Quadrant offsets 0, 2 / 3, 1: each new level splits every rank class in
  // four and places the members as far apart as the previous level allows.
  const int offset[2][2] = {{0, 2}, {3, 1}};
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) m.at<int>(y, x) = 4 * half.at<int>(y % h, x % h) + offset[y / h][x / h];
  return m;
}

cv::Mat thresholdDither(const cv::Mat& darkness, const cv::Mat& ranks) {
  CV_Assert(darkness.type() == CV_32FC1 && ranks.type() == CV_32SC1 && !ranks.empty());
  const double levels = static_cast<double>(ranks.total());
  cv::Mat thresholds;
  ranks.convertTo(thresholds, CV_32F, 1.0 / levels, 0.5 / levels);
  cv::Mat dots(darkness.size(), CV_32FC1);
  for (int y = 0; y < darkness.rows; ++y) {
    const float* in = darkness.ptr<float>(y);
    const float* t = thresholds.ptr<float>(y % thresholds.rows);
    float* out = dots.ptr<float>(y);
    for (int x = 0, tx = 0; x < darkness.cols; ++x, tx = tx + 1 == thresholds.cols ? 0 : tx + 1)
      out[x] = in[x] > t[tx] ? 1.0f : 0.0f;
  }
  return dots;
}

cv::Mat whiteNoiseDither(const cv::Mat& darkness, uint32_t seed) {
  CV_Assert(darkness.type() == CV_32FC1);
  std::mt19937 rng(seed);
  cv::Mat dots(darkness.size(), CV_32FC1);
  for (int y = 0; y < darkness.rows; ++y)
    for (int x = 0; x < darkness.cols; ++x)
      dots.at<float>(y, x) = darkness.at<float>(y, x) > unitInterval(static_cast<uint32_t>(rng())) ? 1.0f : 0.0f;
  return dots;
}

}  // namespace stipple
