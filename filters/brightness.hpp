#pragma once
#include "filters/filter.hpp"

namespace stipple {
// Importance: a brighter or darker picture.
FilterInfo brightnessFilter();
}  // namespace stipple
