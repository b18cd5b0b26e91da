#include "pipeline/style_stage.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <sstream>
#include <string>

#include "model_cv/importance_mat.hpp"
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

BandNeeds bandNeedsOf(const StyleInfo& info, const StyleOptions& options) {
  BandNeeds needs = info.bandNeeds(options);
  for (const Param& p : info.params) {
    if (!p.wholeDrawing || options.number(p.name) == 0 || !needs.wholeDrawing.empty()) continue;
    std::ostringstream value;
    value << options.number(p.name);
    needs.wholeDrawing = p.name + "=" + value.str() + (options.isSet(p.name) ? "" : " (the style's default)") +
                         " needs every mark of the drawing: give --style-opt " + p.name + "=0";
  }
  return needs;
}

PreparedStyle::PreparedStyle(const OutputOptions& o) : PreparedStyle(resolveStyle(o.style, o.styleOptions)) {}

PreparedStyle::PreparedStyle(const ResolvedStyle& resolved) {
  options_ = std::make_shared<const StyleOptions>(resolved.info->name, resolved.info->params, resolved.keyValues);
  style_ = resolved.info->make(*options_);  // a glyph style reads its SVG or font here
  if (!options_->text("ink").empty()) ink_ = parseInk(options_->text("ink"));
  calibrationRounds_ = static_cast<int>(options_->number("calibrate"));
  penMm_ = options_->number("pen");
  const std::string& penDots = options_->text("pendots");
  penDots_ = penDots == "loop" ? PenDots::Loop : penDots == "tick" ? PenDots::Tick : PenDots::Auto;
  needs_ = bandNeedsOf(*resolved.info, *options_);
  streamable_ = needs_.mapRows == 0 && needs_.wholeDrawing.empty();
}

MarkLayer PreparedStyle::styleLayer(const Layer& layer, int width, int height, size_t layers) const {
  MarkLayer marks = style_->marks({layer, width, height});
  calibrateTone(marks, layer, width, height, calibrationRounds_);
  applyInk(marks, layer, ink_, layers);
  return marks;
}

bool PreparedStyle::drawsInPieces(const Drawing& d) const {
  return streamable_ && std::all_of(d.layers.begin(), d.layers.end(),
                                    [](const Layer& layer) { return layer.map && !layer.totals; });
}

StyledDrawing PreparedStyle::apply(const Drawing& d) const {
  StyledDrawing styled;
  styled.width = d.width, styled.height = d.height;
  styled.invert = d.invert;
  for (const Layer& layer : d.layers) styled.layers.push_back(styleLayer(layer, d.width, d.height, d.layers.size()));
  styled.penMm = penMm_;
  styled.penDots = penDots_;
  return styled;
}

MarkPieces::MarkPieces(const PreparedStyle& style, Drawing drawing) : style_(style), drawing_(std::move(drawing)) {
  // The totals the style takes from the whole layer (toneArea), by the same sum.
  for (const Layer& layer : drawing_.layers)
    totals_.push_back({importanceSum(*layer.map), layer.points.size()});
}

// An empty band of each layer, styled: what apply gives without marks.
StyledDrawing MarkPieces::layersWithoutMarks() const {
  Drawing empty;
  empty.width = drawing_.width, empty.height = drawing_.height;
  empty.invert = drawing_.invert;
  for (size_t i = 0; i < drawing_.layers.size(); ++i) {
    Layer& band = empty.layers.emplace_back();
    band.map = drawing_.layers[i].map;
    band.relaxed = drawing_.layers[i].relaxed;
    band.totals = totals_[i];
  }
  StyledDrawing styled = style_.apply(empty);
  for (MarkLayer& layer : styled.layers) layer.marks.clear();
  return styled;
}

NextMarks MarkPieces::next() {
  return [this](size_t layer, std::vector<Mark>& marks) { return nextPiece(layer, marks); };
}

bool MarkPieces::nextPiece(size_t index, std::vector<Mark>& marks) {
  std::vector<Stipple>& points = drawing_.layers[index].points;
  if (!started_ || index != current_) {
    started_ = true, current_ = index, done_ = 0;
    read_ = ReadPages(points.data());
  }
  if (done_ >= points.size()) {
    std::vector<Stipple>().swap(points);  // styled: its memory goes back
    return false;
  }
  // Large enough that a piece costs little more than its marks, small next to 10^8 of them.
  constexpr size_t kPiece = size_t{1} << 16;
  const size_t end = std::min(points.size(), done_ + kPiece);
  band_.map = drawing_.layers[index].map;
  band_.relaxed = drawing_.layers[index].relaxed;
  band_.totals = totals_[index];
  band_.points.assign(points.begin() + static_cast<std::ptrdiff_t>(done_), points.begin() + static_cast<std::ptrdiff_t>(end));
  read_.releaseBefore(points.data() + end);
  done_ = end;
  marks = style_.styleLayer(band_, drawing_.width, drawing_.height, drawing_.layers.size()).marks;
  return true;
}

void checkStyle(const OutputOptions& options) { PreparedStyle{options}; }

}  // namespace stipple
