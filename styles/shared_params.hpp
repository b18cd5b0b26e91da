#pragma once
// Parameters every style shares (mark size, ink, plotter pen), declared once,
// and the mark sizes they imply.
#include <string>
#include <vector>

#include "styles/style.hpp"

namespace stipple {

// The style's own parameters followed by the shared ones. `modulateDefault`
// lets a style scale its marks by importance out of the box (glyphs do).
std::vector<ParamSpec> withSharedParams(std::vector<ParamSpec> own, const std::string& modulateDefault = "0");

// a followed by b, for styles assembling their table from shared groups.
std::vector<ParamSpec> joined(std::vector<ParamSpec> a, const std::vector<ParamSpec>& b);

// Area of each point's mark, in square map pixels. Default (tone rule): every
// mark has the area that makes the marks cover the map's mean darkness,
// N · area = ∫ min(I, 1) dA (for HDR maps ∫ I / max I), times `size`;
// `modulate` m in [0, 1] scales areas by importance keeping their sum;
// `min`/`max` instead give radii of the equal-area circle at I = 0 and I = 1.
std::vector<double> markAreas(const StyleInput& input, const StyleOptions& options);

// Importance scaled to [0, 1]: photos are darkness already, HDR maps are divided by their maximum.
double importanceScale(const Layer& layer);

}  // namespace stipple
