#pragma once
// `stipple compare --style`: every method's output drawn in a drawing style,
// a raster halftone as one mark per ink pixel, a stipple as its points.
#include <optional>
#include <string>
#include <vector>

#include "compare/compare_runner.hpp"
#include "pipeline/style_stage.hpp"

namespace stipple {

struct StyledRenderings {
  std::string style;                      // a style name or preset FILE.txt; empty: none
  std::vector<std::string> styleOptions;  // KEY=VALUE
  std::string format = "png";             // png, svg or pdf
  int zoom = 4;                           // output pixels per input pixel (the input at 96 dpi)
};

// Throws UserError for a bad style, option or format: before any method runs. The
// style resolved (its preset and glyph read) for the run, or nothing without --style.
std::optional<PreparedStyle> checkStyledRenderings(const StyledRenderings& styled);

// <folder>/<style>/<method>.<format> for every row, drawn in `style` (what
// checkStyledRenderings gave); <style> is the preset's file stem for a preset.
void writeStyledRenderings(const std::vector<MethodRow>& rows, const MethodInput& input,
                           const StyledRenderings& styled, const std::optional<PreparedStyle>& style,
                           const std::string& folder);

}  // namespace stipple
