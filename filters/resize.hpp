#pragma once
#include "filters/filter.hpp"

namespace stipple {
// Geometry: scales the image and its sampling domain.
FilterInfo resizeFilter();
}  // namespace stipple
