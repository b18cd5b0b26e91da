#pragma once
// The style stage: the style of a run resolved once (its preset read, its options
// checked, a glyph's outline loaded), then applied to each drawing of the run.
#include <array>
#include <memory>
#include <optional>

#include "core/fresh_memory.hpp"
#include "model/drawing.hpp"
#include "render/drawing.hpp"
#include "styles/style.hpp"

namespace stipple {

// What a band of points needs to be styled as the whole layer styles it (StyleInfo::
// bandNeeds), with the options marked wholeDrawing (calibrate, modulate) at a value other
// than 0, given or the style's default, as the reason they need every mark.
BandNeeds bandNeedsOf(const StyleInfo& info, const StyleOptions& options);

class PreparedStyle {
 public:
  // Throws UserError for an unknown style or preset, a bad style option or ink, or a
  // glyph file that cannot be read: made before long work, it is the style check.
  explicit PreparedStyle(const OutputOptions& options);
  // From a style resolved already (its preset read), for a caller that checked it first.
  explicit PreparedStyle(const ResolvedStyle& resolved);

  // Each layer's marks, calibrated (calibrate=N) and inked (the map's ink, or ink=).
  StyledDrawing apply(const Drawing& drawing) const;
  // One layer's, as apply makes them (`layers`: how many the drawing has).
  MarkLayer styleLayer(const Layer& layer, int width, int height, size_t layers) const;

  // Whether MarkPieces gives apply's marks for `drawing`: a style that draws a band of
  // points from the points alone (bandNeedsOf: no map rows, nothing that needs every
  // mark at once), and layers of a map whose totals are known.
  bool drawsInPieces(const Drawing& drawing) const;
  const BandNeeds& bandNeeds() const { return needs_; }

 private:
  bool streamable_ = false;
  BandNeeds needs_;
  std::shared_ptr<const StyleOptions> options_;  // the style may keep a reference
  std::shared_ptr<const Style> style_;
  std::optional<std::array<double, 3>> ink_;  // ink=, parsed
  int calibrationRounds_ = 0;
  double penMm_ = 0;
  PenDots penDots_ = PenDots::Auto;
};

// A drawing's marks a piece of its points at a time, for writeStyledDrawing's NextMarks
// (when style.drawsInPieces(drawing)): each piece is styled as a band of its layer with
// the whole layer's totals, so the marks are apply's, and the points' memory is given
// back as they are styled. At most a piece of marks is held at once.
class MarkPieces {
 public:
  MarkPieces(const PreparedStyle& style, Drawing drawing);
  // Each layer's shape, ink and name, without marks.
  StyledDrawing layersWithoutMarks() const;
  // The pieces in order, layer after layer; refers to this object.
  NextMarks next();

 private:
  bool nextPiece(size_t layer, std::vector<Mark>& marks);

  const PreparedStyle& style_;
  Drawing drawing_;
  std::vector<Layer::Totals> totals_;
  Layer band_;       // the piece being styled
  bool started_ = false;
  size_t current_ = 0;  // the layer being styled
  size_t done_ = 0;     // its points styled
  ReadPages read_{nullptr};
};

// The check PreparedStyle makes, for callers that draw later.
void checkStyle(const OutputOptions& options);

}  // namespace stipple
