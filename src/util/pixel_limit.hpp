#pragma once
// The most pixels of a picture stipple holds (ImageMagick's policy is the model: a
// default that stops decompression bombs, an option to raise it). Checked from an
// image's header before any allocation (io/image_input), and before a filter makes a
// larger map (filters/resize), so that the pyramid built on the map keeps it too.
#include <string>

namespace stipple {

inline constexpr double kDefaultPixelLimit = 128e6;
void setPixelLimit(double pixels);  // --max-megapixels
double pixelLimit();

// Throws UserError "<what>: W x H is M megapixels, more than the limit of L (raise it
// with --max-megapixels)" when width * height (in double: no overflow) is above the limit.
void checkPixelLimit(double width, double height, const std::string& what);

// The same message for a picture of width x height that holds `pixels` (more than
// `limit`; a file's header may count depth or a band's rows as well).
[[noreturn]] void throwOverPixelLimit(const std::string& what, double width, double height, double pixels,
                                      double limit);

}  // namespace stipple
