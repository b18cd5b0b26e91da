// Squares, axis-aligned (a mosaic) or turned along the image structure.
#include <cmath>

#include "styles/orientation.hpp"
#include "styles/shared_params.hpp"
#include "styles/style_list.hpp"

namespace stipple {

namespace {

MarkLayer squareMarks(const StyleInput& input, const StyleOptions& options) {
  MarkLayer out;
  out.shape = MarkShape::Square;
  const std::vector<double> areas = markAreas(input, options);
  const std::vector<double> angles = markAngles(input, options);
  for (size_t i = 0; i < areas.size(); ++i)
    out.marks.push_back({input.layer.points[i].position, std::sqrt(areas[i]) / 2, angles[i]});
  return out;
}

}  // namespace

StyleInfo squaresStyle() {
  return {"squares", "squares of the tone-reproducing area, axis-aligned or turned along the image structure",
          withSharedParams(orientationParams("fixed", 0)), styleFrom(squareMarks), orientationNeeds};
}

}  // namespace stipple
