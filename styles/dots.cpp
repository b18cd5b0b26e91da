// Round dots: the classic stipple, and the default style.
#include <cmath>

#include "core/fresh_memory.hpp"
#include "styles/shared_params.hpp"
#include "styles/style_list.hpp"

namespace stipple {

namespace {

MarkLayer dotMarks(const StyleInput& input, const StyleOptions& options) {
  MarkLayer out;
  out.shape = MarkShape::Circle;
  const double fixed = options.number("radius");
  const std::vector<double> areas = markAreas(input, options);
  reserveFresh(out.marks, areas.size());
  for (size_t i = 0; i < areas.size(); ++i)
    out.marks.push_back({input.layer.points[i].position, fixed > 0 ? fixed : std::sqrt(areas[i] / kPi)});
  return out;
}

}  // namespace

StyleInfo dotsStyle() {
  return {"dots", "round dots; by default sized so that their ink reproduces the image's tone",
          withSharedParams({numberParam("radius", "fixed radius in map pixels for every dot; 0: from the tone rule or "
                                        "min/max", 0, 0, 1000)}),
          styleFrom(dotMarks), fromPointsAlone};
}

}  // namespace stipple
