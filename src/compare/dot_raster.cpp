#include "compare/dot_raster.hpp"

#include <cmath>
#include <numbers>

namespace stipple {

double coverageMatchedRadius(double darknessIntegral, size_t count) {
  if (count == 0 || !(darknessIntegral > 0)) return 0;
  return std::sqrt(darknessIntegral / (static_cast<double>(count) * std::numbers::pi));
}

}  // namespace stipple
