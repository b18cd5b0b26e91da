#pragma once
// Ordered dither as data: a threshold matrix of ranks 0 .. n²-1 tiled over the image.
#include <cstdint>
#include <opencv2/core.hpp>

namespace stipple {

// Bayer's (1973) index matrix of size n = 2^k (CV_32SC1), built by the
// recursion B(2n) = [4B(n), 4B(n)+2; 4B(n)+3, 4B(n)+1], B(1) = [0].
// Throws std::invalid_argument unless n is a power of two in [1, 1024].
cv::Mat bayerMatrix(int n);

// Binary halftone (CV_32FC1, 1 = dot): a dot where darkness > (rank + 1/2) / (rows · cols),
// `ranks` (CV_32SC1, a permutation of 0 .. rows·cols-1) tiled from the top-left corner.
cv::Mat thresholdDither(const cv::Mat& darkness, const cv::Mat& ranks);

// Threshold against independent uniform noise (one value per pixel, from `seed`):
// the white-noise baseline every other halftone must beat.
cv::Mat whiteNoiseDither(const cv::Mat& darkness, uint32_t seed);

// Uniform in [0, 1) from a 32-bit generator output, the same on every platform
// (std::uniform_real_distribution is not).
inline double unitInterval(uint32_t bits) { return (bits >> 8) * (1.0 / 16777216.0); }

}  // namespace stipple
