// The parts of image input that need no OpenImageIO: the transfer option (the sRGB curve is util/srgb), the
// --input-transfer option and the EXIF orientations. In the binary and in the module.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <opencv2/core.hpp>

#include "io/image_input.hpp"
#include "util/error.hpp"
#include "util/text.hpp"

namespace stipple {

InputTransfer parseInputTransfer(const std::string& text) {
  const std::string name = lowercase(text);
  if (name == "auto") return {InputTransfer::Kind::Auto};
  if (name == "srgb") return {InputTransfer::Kind::Srgb};
  if (name == "linear") return {InputTransfer::Kind::Linear};
  char* end = nullptr;
  const float gamma = std::strtof(text.c_str(), &end);
  if (!text.empty() && end == text.c_str() + text.size() && std::isfinite(gamma) && gamma >= 0.1f && gamma <= 10)
    return {InputTransfer::Kind::Gamma, gamma};
  throw UserError("bad input transfer '" + text + "': want auto, srgb, linear or a gamma between 0.1 and 10 (e.g. 2.2)");
}

cv::Mat orientedForDisplay(const cv::Mat& pixels, int orientation) {
  cv::Mat out;
  switch (orientation) {
    case 2: cv::flip(pixels, out, 1); return out;                        // mirrored left-right
    case 3: cv::rotate(pixels, out, cv::ROTATE_180); return out;
    case 4: cv::flip(pixels, out, 0); return out;                        // mirrored top-bottom
    case 5: cv::transpose(pixels, out); return out;                      // across the main diagonal
    case 6: cv::rotate(pixels, out, cv::ROTATE_90_CLOCKWISE); return out;
    case 7: cv::transpose(pixels, out), cv::rotate(out, out, cv::ROTATE_180); return out;  // anti-diagonal
    case 8: cv::rotate(pixels, out, cv::ROTATE_90_COUNTERCLOCKWISE); return out;
    default: return pixels;
  }
}

}  // namespace stipple
