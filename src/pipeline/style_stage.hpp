#pragma once
// The style stage: the style of a run resolved once (its preset read, its options
// checked, a glyph's outline loaded), then applied to each drawing of the run.
#include <array>
#include <memory>
#include <optional>

#include "model/drawing.hpp"
#include "render/drawing.hpp"
#include "styles/style.hpp"

namespace stipple {

class PreparedStyle {
 public:
  // Throws UserError for an unknown style or preset, a bad style option or ink, or a
  // glyph file that cannot be read: made before long work, it is the style check.
  explicit PreparedStyle(const OutputOptions& options);
  // From a style resolved already (its preset read), for a caller that checked it first.
  explicit PreparedStyle(const ResolvedStyle& resolved);

  // Each layer's marks, calibrated (calibrate=N) and inked (the map's ink, or ink=).
  StyledDrawing apply(const Drawing& drawing) const;

 private:
  std::shared_ptr<const StyleOptions> options_;  // the style may keep a reference
  std::shared_ptr<const Style> style_;
  std::optional<std::array<double, 3>> ink_;  // ink=, parsed
  int calibrationRounds_ = 0;
  double penMm_ = 0;
  PenDots penDots_ = PenDots::Auto;
};

// The check PreparedStyle makes, for callers that draw later.
void checkStyle(const OutputOptions& options);

}  // namespace stipple
