#pragma once
// How far a halftone is from its original, as seen by an eye that blurs
// (docs/quality-metrics.md, "Images"). All images are CV_32FC1 darkness in [0, 1].
#include <opencv2/core.hpp>

namespace stipple {

// The eye: a Gaussian of `sigma` pixels (the kernel spans ±4σ), mirrored at the borders;
// each channel of a CV_32F image on its own.
cv::Mat eyeFilter(const cv::Mat& image, double sigma);

double meanSquaredError(const cv::Mat& a, const cv::Mat& b);
// 10 log10(1 / MSE) for images in [0, 1]; +infinity for identical images.
double peakSignalToNoise(double mse);

// `moved` translated by (dx, dy) pixels with bilinear interpolation (the
// content at x appears at x + dx), borders replicated.
cv::Mat translated(const cv::Mat& moved, double dx, double dy);

struct ShiftedError {
  double mse = 0;
  double dx = 0, dy = 0;  // the shift applied to the rendering
};
// The smallest MSE of `rendering` translated by every (dx, dy) on a grid of
// `step` in [-maxShift, maxShift]² against `reference` (both already blurred).
// The grid includes (0, 0), so the result never exceeds the unshifted MSE.
ShiftedError bestShiftError(const cv::Mat& reference, const cv::Mat& rendering, double maxShift = 1.0,
                            double step = 0.25);

// Mean SSIM (Wang, Bovik, Sheikh, Simoncelli 2004): 11 x 11 Gaussian window
// of σ = 1.5, C1 = 0.01², C2 = 0.03² (dynamic range 1), over the positions
// where the window lies inside the image.
double structuralSimilarity(const cv::Mat& a, const cv::Mat& b);

// mean(rendering) − mean(reference): positive when the rendering is too dark.
double toneError(const cv::Mat& reference, const cv::Mat& rendering);

struct ImageError {
  double mse = 0, psnr = 0;
  ShiftedError shifted;
  double shiftedPsnr = 0;
  double ssim = 0;
  double tone = 0;
};
// Everything above for an original and its halftone (neither blurred yet).
ImageError compareImages(const cv::Mat& original, const cv::Mat& halftone, double sigma);

}  // namespace stipple
