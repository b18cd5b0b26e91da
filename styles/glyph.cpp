// A small picture per point: a character of a font or a user's SVG shape,
// scaled by importance.
#include <cmath>

#include "styles/glyph_outline.hpp"
#include "styles/orientation.hpp"
#include "styles/shared_params.hpp"
#include "styles/style_list.hpp"

namespace stipple {

namespace {

class GlyphStyle : public Style {
 public:
  explicit GlyphStyle(const StyleOptions& options)
      : options_(options),
        glyph_(std::make_shared<const Glyph>(options.text("svg").empty()
                                                 ? characterGlyph(options.text("char"), options.text("font"))
                                                 : svgGlyph(options.text("svg")))) {}

  MarkLayer marks(const StyleInput& input) const override {
    MarkLayer out;
    out.shape = MarkShape::Glyph;
    out.glyph = glyph_;
    const std::vector<double> areas = markAreas(input, options_);
    const std::vector<double> angles = markAngles(input, options_);
    out.marks.reserve(areas.size());
    for (size_t i = 0; i < areas.size(); ++i)  // the glyph's ink, not its box, carries the tone
      out.marks.push_back({input.layer.points[i].position, std::sqrt(areas[i] / glyph_->inkArea), angles[i]});
    return out;
  }

 private:
  StyleOptions options_;
  std::shared_ptr<const Glyph> glyph_;
};

}  // namespace

StyleInfo glyphStyle() {
  return {"glyph", "a character or a small SVG shape per point, scaled by importance",
          withSharedParams(joined(
                               {
                                   textParam("char", "the character to draw (UTF-8)", "\u2605"),
                                   textParam("font", "font family for char", "DejaVu Sans"),
                                   textParam("svg", "an SVG file whose filled shapes replace char"),
                               },
                               orientationParams("fixed", 0)),
                           0.7, kMarkCalibrationRounds),
          [](const StyleOptions& o) { return std::make_unique<GlyphStyle>(o); }, orientationNeeds};
}

}  // namespace stipple
