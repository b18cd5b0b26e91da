#pragma once
#include "filters/filter.hpp"

namespace stipple {
// Importance: difference of Gaussians, an edge map.
FilterInfo dogFilter();
}  // namespace stipple
