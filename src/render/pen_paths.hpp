#pragma once
// Marks as pen paths (--plotter): each dot a tiny closed loop or a short
// pen-down tick (`pendots`), strokes as lines, other shapes as their
// outlines; in the order of plotterOrder().
#include "render/scene.hpp"

namespace stipple {

struct PenOrder {
  PenLayer layer;
  double travelBefore = 0, travelAfter = 0;  // pen-up travel between marks, map pixels, from home and back
};

// The pen's width and the treatment of dots come from the scene.
PenOrder penPathsInPlotterOrder(const MarkLayer& layer, const Scene& scene, double timeLimitSeconds);

}  // namespace stipple
