// Short pen strokes along the image structure: hatching made of stipples.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "styles/orientation.hpp"
#include "styles/shared_params.hpp"
#include "styles/style_list.hpp"

namespace stipple {

namespace {

class Strokes : public Style {
 public:
  explicit Strokes(const StyleOptions& options) : options_(options) {}

  MarkLayer marks(const StyleInput& input) const override {
    MarkLayer out;
    out.shape = MarkShape::Stroke;
    const std::vector<double> areas = markAreas(input, options_);
    const std::vector<double> angles = markAngles(input, options_);
    out.strokeWidth = lineWidth(areas);
    out.marks.reserve(areas.size());
    // One width for the layer (set once on the SVG group); the length carries the tone: area = length · width.
    for (size_t i = 0; i < areas.size(); ++i)
      out.marks.push_back({input.layer.points[i].position, areas[i] / (2 * out.strokeWidth), angles[i]});
    return out;
  }

 private:
  double lineWidth(const std::vector<double>& areas) const {
    if (options_.number("width") > 0) return options_.number("width");
    if (areas.empty()) return 1;
    const double meanArea = std::accumulate(areas.begin(), areas.end(), 0.0) / static_cast<double>(areas.size());
    return std::max(std::sqrt(meanArea / options_.number("aspect")), 1e-3);
  }

  StyleOptions options_;
};

}  // namespace

StyleInfo strokesStyle() {
  return {"strokes", "short line strokes along the image structure, one line width per layer",
          withSharedParams(joined(
              {
                  {"aspect", "length / width of the mean stroke (when width is automatic)", "5", ParamKind::Number,
                   1, 100},
                  {"width", "line width in map pixels; 0: from the tone rule and aspect", "0", ParamKind::Number, 0,
                   1000},
              },
              orientationParams("edge", "45"))),
          [](const StyleOptions& o) { return std::make_unique<Strokes>(o); }};
}

}  // namespace stipple
