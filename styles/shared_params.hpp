#pragma once
// Parameters every style shares (mark size, ink, plotter pen), declared once,
// and the mark sizes they imply.
#include <string>
#include <vector>

#include "styles/style.hpp"

namespace stipple {

// The style's own parameters followed by the shared ones. `modulateDefault`
// lets a style scale its marks by importance out of the box (glyphs do);
// `calibrateDefault` calibrates its tone out of the box (marks that overlap
// unlike the tone rule's dots: ellipses, strokes, glyphs).
std::vector<ParamSpec> withSharedParams(std::vector<ParamSpec> own, double modulateDefault = 0,
                                        double calibrateDefault = 0);

// Default rounds of tone calibration for marks the tone rule's overlap table
// (measured for dots) does not fit (docs/styles.md has the measurements).
inline constexpr double kMarkCalibrationRounds = 2;

// a followed by b, for styles assembling their table from shared groups.
std::vector<ParamSpec> joined(std::vector<ParamSpec> a, const std::vector<ParamSpec>& b);

// Area of each point's mark, in square map pixels. Default (tone rule): the
// marks reproduce the map's darkness, N · area = ∫ I dA where I <= 1, times
// `size`. Importance above 1 (a filter's overshoot: unsharp, dog) is full
// darkness for the ink, while the points stay denser there: such a mark's
// area is divided by I, so the ink is black there and the tone elsewhere is
// unchanged. `modulate` m in [0, 1] scales areas by importance keeping their
// sum; `min`/`max` instead give radii of the equal-area circle at I = 0 and I = 1.
// A tone-rule mark whose equal-area disc the frame's border cuts grows (area
// up to 4x) so that the border rows keep their tone (`border`, default 1;
// see borderFactor).
std::vector<double> markAreas(const StyleInput& input, const StyleOptions& options);

// The darkness the ink reproduces for an importance: I clipped to [0, 1].
double inkDarkness(double importance);

}  // namespace stipple
