#pragma once
#include "filters/filter.hpp"

namespace stipple {
// Importance: black and white points, clipped to [0, 1].
FilterInfo levelsFilter();
}  // namespace stipple
