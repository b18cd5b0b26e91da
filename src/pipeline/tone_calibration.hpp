#pragma once
// Optional tone calibration (`calibrate=N`): the tone rule's overlap table is
// measured for dots; other shapes overlap differently. Each round renders the
// layer's marks, compares their coverage with the layer's darkness through
// the same Gaussian eye filter, and scales each mark's area by the local ratio.
#include "model/drawing.hpp"

namespace stipple {

void calibrateTone(MarkLayer& marks, const Layer& layer, int width, int height, int rounds);

}  // namespace stipple
