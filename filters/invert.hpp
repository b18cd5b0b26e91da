#pragma once
#include "filters/filter.hpp"

namespace stipple {
// Importance: 1 - I, white dots on black.
FilterInfo invertFilter();
}  // namespace stipple
