#pragma once
// Image files in, linear light out (OpenImageIO).
#include <opencv2/core.hpp>
#include <string>

namespace stipple {

struct LinearImage {
  cv::Mat pixels;             // CV_32FC(channels), linear light, row 0 at the top
  int channels = 0;
  bool floatingPoint = false; // the file stores floats (taken as linear, maybe HDR)
  std::string colorSpace;     // as the file declares it ("sRGB", "Linear", ...)
};

// Throws UserError naming the file when it is missing or not a readable image.
LinearImage readLinearImage(const std::string& path);

// The sRGB transfer function, decoded (IEC 61966-2-1).
float srgbToLinear(float encoded);

}  // namespace stipple
