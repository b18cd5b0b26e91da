#include "render/mark_outlines.hpp"

#include <algorithm>
#include <cmath>

namespace stipple {

namespace {

// Maps a point of the mark's own frame (long axis = +x) to map pixels.
Vec2 placed(const Mark& mark, Vec2 local) {
  const double c = std::cos(mark.angle), s = std::sin(mark.angle);
  return mark.center + Vec2{c * local.x - s * local.y, s * local.x + c * local.y};
}

Polyline ellipseOutline(const Mark& mark, double semiMinor, double maxSegment) {
  const double perimeter = 2 * kPi * mark.radius;
  const int n = std::clamp(static_cast<int>(std::ceil(perimeter / maxSegment)), 8, 256);
  Polyline outline;
  outline.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * i / n;
    outline.push_back(placed(mark, {mark.radius * std::cos(t), semiMinor * std::sin(t)}));
  }
  return outline;
}

}  // namespace

double markArea(const MarkLayer& layer, const Mark& mark) {
  const double r = mark.radius;
  switch (layer.shape) {
    case MarkShape::Circle: return kPi * r * r;
    case MarkShape::Square: return 4 * r * r;
    case MarkShape::Ellipse: return kPi * r * r / mark.aspect;
    case MarkShape::Stroke: return 2 * r * layer.strokeWidth;
    case MarkShape::Glyph: return layer.glyph ? layer.glyph->inkArea * r * r : 0;
  }
  return 0;
}

std::vector<Polyline> markOutlines(const MarkLayer& layer, const Mark& mark, double maxSegment) {
  const double r = mark.radius;
  switch (layer.shape) {
    case MarkShape::Circle: return {ellipseOutline(mark, r, maxSegment)};
    case MarkShape::Ellipse: return {ellipseOutline(mark, r / mark.aspect, maxSegment)};
    case MarkShape::Square:
      return {{placed(mark, {-r, -r}), placed(mark, {r, -r}), placed(mark, {r, r}), placed(mark, {-r, r})}};
    case MarkShape::Stroke: return {{placed(mark, {-r, 0}), placed(mark, {r, 0})}};
    case MarkShape::Glyph: {
      std::vector<Polyline> outlines;
      if (!layer.glyph) return outlines;
      for (const Polyline& contour : layer.glyph->contours) {
        Polyline& out = outlines.emplace_back();
        for (Vec2 p : contour) out.push_back(placed(mark, r * p));
      }
      return outlines;
    }
  }
  return {};
}

}  // namespace stipple
