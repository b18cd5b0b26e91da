#pragma once
// Direction of the image structure at each point, for oriented marks
// (squares, ellipses, strokes): the dominant eigenvector of the structure
// tensor of the layer's importance map (Sobel gradients, Gaussian-smoothed).
#include <vector>

#include "styles/style.hpp"

namespace stipple {

// orient (edge | gradient | fixed), angle, sigma.
std::vector<ParamSpec> orientationParams(const std::string& orientDefault, double angleDefault);

// Angle of each point's mark, radians. Computed from the map once per call,
// and only when `orient` asks for it. Flat regions fall back to `angle`.
std::vector<double> markAngles(const StyleInput& input, const StyleOptions& options);

}  // namespace stipple
