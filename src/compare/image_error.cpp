#include "compare/image_error.hpp"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace stipple {

cv::Mat eyeFilter(const cv::Mat& image, double sigma) {
  CV_Assert(image.depth() == CV_32F && sigma > 0);  // darkness, or linear RGB (colour_compare)
  const int radius = static_cast<int>(std::ceil(4 * sigma));
  cv::Mat blurred;
  cv::GaussianBlur(image, blurred, cv::Size(2 * radius + 1, 2 * radius + 1), sigma, sigma, cv::BORDER_REFLECT101);
  return blurred;
}

double meanSquaredError(const cv::Mat& a, const cv::Mat& b) {
  CV_Assert(a.size() == b.size() && a.type() == b.type() && !a.empty());
  const double norm = cv::norm(a, b, cv::NORM_L2);
  return norm * norm / static_cast<double>(a.total());
}

double peakSignalToNoise(double mse) {
  return mse > 0 ? 10 * std::log10(1 / mse) : std::numeric_limits<double>::infinity();
}

cv::Mat translated(const cv::Mat& moved, double dx, double dy) {
  const cv::Matx23d shift(1, 0, dx, 0, 1, dy);
  cv::Mat out;
  cv::warpAffine(moved, out, shift, moved.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

ShiftedError bestShiftError(const cv::Mat& reference, const cv::Mat& rendering, double maxShift, double step) {
  ShiftedError best{meanSquaredError(reference, rendering), 0, 0};
  const int steps = static_cast<int>(std::floor(maxShift / step + 1e-9));
  for (int iy = -steps; iy <= steps; ++iy)
    for (int ix = -steps; ix <= steps; ++ix) {
      if (ix == 0 && iy == 0) continue;
      const double mse = meanSquaredError(reference, translated(rendering, ix * step, iy * step));
      if (mse < best.mse) best = {mse, ix * step, iy * step};
    }
  return best;
}

double structuralSimilarity(const cv::Mat& a, const cv::Mat& b) {
  CV_Assert(a.size() == b.size() && a.type() == CV_32FC1 && b.type() == CV_32FC1);
  constexpr int kWindow = 11, kMargin = kWindow / 2;
  constexpr double kSigma = 1.5, c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  CV_Assert(a.cols > 2 * kMargin && a.rows > 2 * kMargin);
  cv::Mat x, y;
  a.convertTo(x, CV_64F);
  b.convertTo(y, CV_64F);
  auto window = [&](const cv::Mat& m) {
    cv::Mat out;
    cv::GaussianBlur(m, out, cv::Size(kWindow, kWindow), kSigma, kSigma);
    return out;
  };
  const cv::Mat mx = window(x), my = window(y);
  const cv::Mat sxx = window(x.mul(x)) - mx.mul(mx), syy = window(y.mul(y)) - my.mul(my);
  const cv::Mat sxy = window(x.mul(y)) - mx.mul(my);
  cv::Mat numerator = (2 * mx.mul(my) + c1).mul(2 * sxy + c2);
  cv::Mat denominator = (mx.mul(mx) + my.mul(my) + c1).mul(sxx + syy + c2);
  const cv::Mat map = numerator / denominator;
  // Only where the window lies inside the image, as in the reference implementation.
  const cv::Rect valid(kMargin, kMargin, a.cols - 2 * kMargin, a.rows - 2 * kMargin);
  return cv::mean(map(valid))[0];
}

double toneError(const cv::Mat& reference, const cv::Mat& rendering) {
  return cv::mean(rendering)[0] - cv::mean(reference)[0];
}

ImageError compareImages(const cv::Mat& original, const cv::Mat& halftone, double sigma) {
  const cv::Mat reference = eyeFilter(original, sigma), seen = eyeFilter(halftone, sigma);
  ImageError e;
  e.mse = meanSquaredError(reference, seen);
  e.psnr = peakSignalToNoise(e.mse);
  e.shifted = bestShiftError(reference, seen);
  e.shiftedPsnr = peakSignalToNoise(e.shifted.mse);
  e.ssim = structuralSimilarity(reference, seen);
  e.tone = toneError(original, halftone);
  return e;
}

}  // namespace stipple
