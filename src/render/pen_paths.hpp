#pragma once
// Marks as pen paths (--plotter): each dot a tiny closed loop (or, below the
// pen's width, a short pen-down tick), strokes as lines, other shapes as
// their outlines; in the order of plotterOrder().
#include "render/scene.hpp"

namespace stipple {

struct PenOrder {
  PenLayer layer;
  double travelBefore = 0, travelAfter = 0;  // pen-up travel between marks, map pixels, from home and back
};

PenOrder penPathsInPlotterOrder(const MarkLayer& layer, double penWidth, double timeLimitSeconds);

}  // namespace stipple
