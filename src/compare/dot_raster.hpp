#pragma once
// The nominal dot size of a stipple, for the report and for choosing N.
// (Stipples are drawn back to darkness by pipeline/drawing_output.hpp's drawingDarkness.)
#include <cstddef>

namespace stipple {

// The radius at which `count` round dots cover as much area as the map's
// darkness: count · π r² = ∫ darkness (0 when there is nothing to cover).
double coverageMatchedRadius(double darknessIntegral, size_t count);

}  // namespace stipple
