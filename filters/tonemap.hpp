#pragma once
#include "filters/filter.hpp"

namespace stipple {
// Light: HDR tone mapping (OpenCV Reinhard, Drago, Mantiuk; plain log).
FilterInfo tonemapFilter();
}  // namespace stipple
