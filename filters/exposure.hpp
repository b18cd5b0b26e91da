#pragma once
#include "filters/filter.hpp"

namespace stipple {
// Light: plain exposure, light times 2^stops.
FilterInfo exposureFilter();
}  // namespace stipple
