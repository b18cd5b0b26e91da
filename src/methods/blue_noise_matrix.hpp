#pragma once
// A blue-noise threshold matrix by Ulichney's void-and-cluster method
// ("The void-and-cluster method for dither array generation", Proc. SPIE 1913, 1993).
#include <cstdint>
#include <opencv2/core.hpp>

namespace stipple {

struct VoidAndClusterOptions {
  int size = 64;         // the matrix is size x size and tiles the plane
  double sigma = 1.5;    // Gaussian of the cluster/void filter, in pixels (Ulichney's value)
  uint32_t seed = 1;     // of the initial random pattern: fixed, so the matrix is deterministic
};

// Ranks 0 .. size²-1 (CV_32SC1), for thresholdDither().
cv::Mat voidAndClusterMatrix(const VoidAndClusterOptions& options = {});

// The 64 x 64 matrix of the default options, made once per process.
const cv::Mat& blueNoiseMatrix64();

}  // namespace stipple
