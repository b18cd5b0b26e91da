#pragma once
#include "filters/filter.hpp"

namespace stipple {
// Importance: unsharp mask for edge emphasis.
FilterInfo unsharpFilter();
}  // namespace stipple
