#pragma once
// `stipple compare --style`: every method's output drawn in a drawing style,
// a raster halftone as one mark per ink pixel, a stipple as its points.
#include <string>
#include <vector>

#include "compare/compare_runner.hpp"

namespace stipple {

struct StyledRenderings {
  std::string style;                      // a style name or preset FILE.txt; empty: none
  std::vector<std::string> styleOptions;  // KEY=VALUE
  std::string format = "png";             // png, svg or pdf
  int zoom = 4;                           // output pixels per input pixel (the input at 96 dpi)
};

// Throws UserError for a bad style, option or format: before any method runs.
void checkStyledRenderings(const StyledRenderings& styled);

// <folder>/<style>/<method>.<format> for every row; <style> is the preset's
// file stem for a preset.
void writeStyledRenderings(const std::vector<MethodRow>& rows, const MethodInput& input,
                           const StyledRenderings& styled, const std::string& folder);

}  // namespace stipple
