#pragma once
// Marks: the plain geometry a style emits for one ink layer. Every output
// (SVG text, Cairo PDF/PNG, CSV, pen-plotter paths) is drawn from these, so
// all formats show the same picture.
#include <memory>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace stipple {

enum class MarkShape { Circle, Square, Ellipse, Stroke, Glyph };

// One mark, in map pixels. `radius` is the half-extent along the mark's long
// axis: circle radius, half side of a square, semi-major axis of an ellipse,
// half length of a stroke, half size of a glyph (whose outline spans [-1, 1]).
struct Mark {
  Vec2 center;
  double radius = 0;
  double angle = 0;   // radians, long axis from +x towards +y (image rows go down)
  double aspect = 1;  // Ellipse: semi-major / semi-minor
};

using Polyline = std::vector<Vec2>;

// A filled outline in the unit square [-1, 1]², y down, nonzero winding.
struct Glyph {
  std::vector<Polyline> contours;  // each closed implicitly
  double inkArea = 0;              // filled area of the unit glyph, for tone
};

struct MarkLayer {
  std::string name = "ink";
  double ink[3] = {0, 0, 0};  // RGB in [0, 1]
  MarkShape shape = MarkShape::Circle;
  std::vector<Mark> marks;
  double strokeWidth = 1;              // Stroke: line width in map pixels
  std::shared_ptr<const Glyph> glyph;  // Glyph: the shared outline
};

}  // namespace stipple
