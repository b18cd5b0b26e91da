#pragma once
#include "filters/filter.hpp"

namespace stipple {
// Importance: contrast about a pivot.
FilterInfo contrastFilter();
}  // namespace stipple
