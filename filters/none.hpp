#pragma once
#include "filters/filter.hpp"

namespace stipple {
// Turns off every automatic default step; changes nothing itself.
FilterInfo noneFilter();
}  // namespace stipple
