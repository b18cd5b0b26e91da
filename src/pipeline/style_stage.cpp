#include "pipeline/style_stage.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <string>

#include "pipeline/tone_calibration.hpp"
#include "util/error.hpp"

namespace stipple {

namespace {

using RGB = std::array<double, 3>;

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

RGB parseInk(const std::string& text) {
  static const std::map<std::string, RGB> named = {
      {"black", {0, 0, 0}},   {"white", {1, 1, 1}},   {"red", {1, 0, 0}},     {"green", {0, 0.5, 0}},
      {"blue", {0, 0, 1}},    {"cyan", {0, 1, 1}},    {"magenta", {1, 0, 1}}, {"yellow", {1, 1, 0}},
      {"sepia", {0.44, 0.26, 0.08}}, {"navy", {0, 0, 0.5}}};
  if (const auto it = named.find(text); it != named.end()) return it->second;
  const bool hex = text.size() == 7 && text[0] == '#' &&
                   std::all_of(text.begin() + 1, text.end(), [](char c) { return hexDigit(c) >= 0; });
  if (!hex) throw UserError("ink '" + text + "': want #rrggbb or a colour name (black, red, cyan, sepia, ...)");
  const auto channel = [&](int i) { return (hexDigit(text[1 + 2 * i]) * 16 + hexDigit(text[2 + 2 * i])) / 255.0; };
  return {channel(0), channel(1), channel(2)};
}

void applyInk(MarkLayer& out, const Layer& layer, const std::optional<RGB>& ink, size_t layerCount) {
  if (layer.map) {
    out.name = layer.map->name;
    std::copy(layer.map->inkRgb, layer.map->inkRgb + 3, out.ink);
  }
  if (!ink) return;
  if (layerCount > 1) throw UserError("ink= colours a one-layer drawing; colour modes draw each layer in its own ink");
  std::copy(ink->begin(), ink->end(), out.ink);
}

}  // namespace

PreparedStyle::PreparedStyle(const OutputOptions& o) : PreparedStyle(resolveStyle(o.style, o.styleOptions)) {}

PreparedStyle::PreparedStyle(const ResolvedStyle& resolved) {
  options_ = std::make_shared<const StyleOptions>(resolved.info->name, resolved.info->params, resolved.keyValues);
  style_ = resolved.info->make(*options_);  // a glyph style reads its SVG or font here
  if (!options_->text("ink").empty()) ink_ = parseInk(options_->text("ink"));
  calibrationRounds_ = static_cast<int>(options_->number("calibrate"));
  penMm_ = options_->number("pen");
  const std::string& penDots = options_->text("pendots");
  penDots_ = penDots == "loop" ? PenDots::Loop : penDots == "tick" ? PenDots::Tick : PenDots::Auto;
}

StyledDrawing PreparedStyle::apply(const Drawing& d) const {
  StyledDrawing styled;
  styled.width = d.width, styled.height = d.height;
  styled.invert = d.invert;
  for (const Layer& layer : d.layers) {
    MarkLayer& marks = styled.layers.emplace_back(style_->marks({layer, d.width, d.height}));
    calibrateTone(marks, layer, d.width, d.height, calibrationRounds_);
    applyInk(marks, layer, ink_, d.layers.size());
  }
  styled.penMm = penMm_;
  styled.penDots = penDots_;
  return styled;
}

void checkStyle(const OutputOptions& options) { PreparedStyle{options}; }

}  // namespace stipple
