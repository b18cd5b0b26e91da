#pragma once
// Direction of the image structure at each point, for oriented marks
// (squares, ellipses, strokes): the dominant eigenvector of the structure
// tensor of the layer's importance map (Sobel gradients, Gaussian-smoothed).
#include <vector>

#include "styles/style.hpp"

namespace stipple {

// orient (edge | gradient | fixed), angle, sigma.
std::vector<ParamSpec> orientationParams(const std::string& orientDefault, double angleDefault);

// The map rows above and below a point's row that its angle reads (the Sobel gradient's
// and the Gaussian's reach); 0 for orient=fixed. A band's map that holds them, or the
// image's edge, gives the angles the whole map gives, bit for bit.
int orientationRows(const StyleOptions& options);
BandNeeds orientationNeeds(const StyleOptions& options);

// Angle of each point's mark, radians. Computed from the map once per call,
// and only when `orient` asks for it. Flat regions fall back to `angle`. The layer's
// map may be a band of the image's (Layer::mapTop), holding orientationRows() around
// every point that is not at the image's edge.
std::vector<double> markAngles(const StyleInput& input, const StyleOptions& options);

}  // namespace stipple
