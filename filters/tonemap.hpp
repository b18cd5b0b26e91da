#pragma once
#include "filters/filter.hpp"

namespace stipple {
// Light: HDR tone mapping (OpenCV Reinhard, Drago, Mantiuk; plain log).
FilterInfo tonemapFilter();

// How often tone mapping has run in this process: lets tests prove that an
// 8-bit image never passes through HDR code.
long toneMappingRuns();
}  // namespace stipple
