#pragma once
#include "filters/filter.hpp"

namespace stipple {
// Importance: Gaussian blur.
FilterInfo blurFilter();
}  // namespace stipple
