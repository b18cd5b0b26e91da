#include "util/pixel_limit.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>

#include "util/error.hpp"

namespace stipple {

namespace {
std::atomic<double> g_pixelLimit{kDefaultPixelLimit};
}  // namespace

void setPixelLimit(double pixels) { g_pixelLimit.store(pixels); }
double pixelLimit() { return g_pixelLimit.load(); }

void checkPixelLimit(double width, double height, const std::string& what) {
  const double limit = pixelLimit();
  if (width * height > limit) throwOverPixelLimit(what, width, height, width * height, limit);
}

namespace {
// A side in whole pixels as a whole number (100000, not 1e+05); anything else short.
std::string sideText(double side) {
  return side == std::floor(side) && std::abs(side) < 1e15 ? std::to_string(static_cast<long long>(side)) : shortNumber(side);
}
}  // namespace

void throwOverPixelLimit(const std::string& what, double width, double height, double pixels, double limit) {
  char megapixels[32];
  std::snprintf(megapixels, sizeof megapixels, "%.4g", pixels / 1e6);
  throw UserError(what + ": " + sideText(width) + " x " + sideText(height) + " is " + megapixels +
                  " megapixels, more than the limit of " + shortNumber(limit / 1e6) + " (raise it with --max-megapixels)");
}

}  // namespace stipple
