// Short pen strokes along the image structure: hatching made of stipples.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "styles/orientation.hpp"
#include "styles/shared_params.hpp"
#include "styles/style_list.hpp"

namespace stipple {

namespace {

double widthForMeanArea(double meanArea, const StyleOptions& options) {
  return std::max(std::sqrt(meanArea / options.number("aspect")), 1e-3);
}

double lineWidth(const std::vector<double>& areas, const StyleOptions& options) {
  if (options.number("width") > 0) return options.number("width");
  if (areas.empty()) return 1;
  return widthForMeanArea(std::accumulate(areas.begin(), areas.end(), 0.0) / static_cast<double>(areas.size()), options);
}

// One width for the layer (set once on the SVG group); the length carries the tone: area = length · width.
MarkLayer strokeMarks(const StyleInput& input, const StyleOptions& options) {
  MarkLayer out;
  out.shape = MarkShape::Stroke;
  const std::vector<double> areas = markAreas(input, options);
  const std::vector<double> angles = markAngles(input, options);
  out.strokeWidth = lineWidth(areas, options);
  for (size_t i = 0; i < areas.size(); ++i)
    out.marks.push_back({input.layer.points[i].position, areas[i] / (2 * out.strokeWidth), angles[i]});
  return out;
}

// The automatic width is the whole layer's mean mark area: a band's points alone do not
// give it, a first pass over the bands does.
BandNeeds strokeNeeds(const StyleOptions& options) {
  BandNeeds needs = orientationNeeds(options);
  if (options.number("width") == 0) needs.meanAreaOption = "width", needs.fromMeanArea = widthForMeanArea;
  return needs;
}

}  // namespace

StyleInfo strokesStyle() {
  return {"strokes", "short line strokes along the image structure, one line width per layer",
          withSharedParams(joined(
              {
                  numberParam("aspect", "length / width of the mean stroke (when width is automatic)", 5, 1, 100),
                  numberParam("width", "line width in map pixels; 0: from the tone rule and aspect", 0, 0, 1000),
              },
              orientationParams("edge", 45)),
              0, kMarkCalibrationRounds),
          styleFrom(strokeMarks), strokeNeeds};
}

}  // namespace stipple
