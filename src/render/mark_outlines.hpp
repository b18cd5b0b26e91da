#pragma once
// The geometry of marks (model/marks.hpp) the back ends draw and the tone rule measures.
#include <vector>

#include "model/marks.hpp"

namespace stipple {

// Area a mark of this shape covers, for the tone rule.
double markArea(const MarkLayer& layer, const Mark& mark);

// The mark's filled outline(s) as closed polygons (for Stroke: the open
// centre line), with segments no longer than `maxSegment` map pixels.
std::vector<Polyline> markOutlines(const MarkLayer& layer, const Mark& mark, double maxSegment);

}  // namespace stipple
