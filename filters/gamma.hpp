#pragma once
#include "filters/filter.hpp"

namespace stipple {
// Importance: I^gamma.
FilterInfo gammaFilter();
}  // namespace stipple
