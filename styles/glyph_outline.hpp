#pragma once
// Outlines for the glyph style: one character of a font, or the shapes of a
// small user-supplied SVG file, normalised to the unit square [-1, 1]².
#include <string>

#include "model/marks.hpp"

namespace stipple {

// Through Cairo's text API; UserError if the font has no outline for it.
Glyph characterGlyph(const std::string& utf8, const std::string& fontFamily);

// <path>, <polygon>, <rect>, <circle> and <ellipse> elements of the file
// (path commands M L H V C S Q T Z; arcs and transforms are refused with a
// UserError: convert them to plain paths first, e.g. Inkscape's Object to Path).
Glyph svgGlyph(const std::string& path);

// Centres the contours' bounding box at the origin, scales its longer side
// to 2 and measures the filled area (nonzero winding).
// Outlines of more than kMaxGlyphPoints points are simplified to kGlyphTolerance (of the
// half side), and refused if still larger, so that a glyph's cost per mark stays bounded.
// Coordinates that are not finite are refused.
inline constexpr double kGlyphTolerance = 1e-3;
inline constexpr size_t kMaxGlyphPoints = 5000;
Glyph normalisedGlyph(std::vector<Polyline> contours);

}  // namespace stipple
