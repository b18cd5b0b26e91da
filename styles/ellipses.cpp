// Elongated dots along (or across) the image structure: a soft hatching look.
#include <cmath>

#include "styles/orientation.hpp"
#include "styles/shared_params.hpp"
#include "styles/style_list.hpp"

namespace stipple {

namespace {

MarkLayer ellipseMarks(const StyleInput& input, const StyleOptions& options) {
  MarkLayer out;
  out.shape = MarkShape::Ellipse;
  const double aspect = options.number("aspect");
  const std::vector<double> areas = markAreas(input, options);
  const std::vector<double> angles = markAngles(input, options);
  for (size_t i = 0; i < areas.size(); ++i) {
    // Area π a b with b = a / aspect keeps the tone of the equal-area dot.
    const double semiMajor = std::sqrt(areas[i] * aspect / kPi);
    out.marks.push_back({input.layer.points[i].position, semiMajor, angles[i], aspect});
  }
  return out;
}

}  // namespace

StyleInfo ellipsesStyle() {
  return {"ellipses", "ellipses of the tone-reproducing area, long axis along the image structure",
          withSharedParams(joined({numberParam("aspect", "long axis / short axis", 2.5, 1, 50)},
                                  orientationParams("edge", 45)),
                           0, kMarkCalibrationRounds),
          styleFrom(ellipseMarks), orientationNeeds};
}

}  // namespace stipple
