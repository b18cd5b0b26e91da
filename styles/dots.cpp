// Round dots: the classic stipple, and the default style.
#include <cmath>

#include "styles/shared_params.hpp"
#include "styles/style_list.hpp"

namespace stipple {

namespace {

class Dots : public Style {
 public:
  explicit Dots(const StyleOptions& options) : options_(options) {}

  MarkLayer marks(const StyleInput& input) const override {
    MarkLayer out;
    out.shape = MarkShape::Circle;
    const double fixed = options_.number("radius");
    const std::vector<double> areas = markAreas(input, options_);
    out.marks.reserve(areas.size());
    for (size_t i = 0; i < areas.size(); ++i)
      out.marks.push_back({input.layer.points[i].position, fixed > 0 ? fixed : std::sqrt(areas[i] / kPi)});
    return out;
  }

 private:
  StyleOptions options_;
};

}  // namespace

StyleInfo dotsStyle() {
  return {"dots", "round dots; by default sized so that their ink reproduces the image's tone",
          withSharedParams({
              {"radius", "fixed radius in map pixels for every dot; 0: from the tone rule or min/max", "0",
               ParamKind::Number, 0, 1000},
          }),
          [](const StyleOptions& o) { return std::make_unique<Dots>(o); }};
}

}  // namespace stipple
