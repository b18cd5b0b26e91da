#pragma once
#include "filters/filter.hpp"

namespace stipple {
// Geometry: a rectangle of the image; moves the sampling domain.
FilterInfo cropFilter();
}  // namespace stipple
