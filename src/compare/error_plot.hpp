#pragma once
// The trade-off plot: PSNR at the best sub-pixel shift against median wall
// time on a log axis, one labelled marker per method, coloured by family.
#include <string>
#include <vector>

#include "compare/compare_runner.hpp"

namespace stipple {

struct PlotOptions {
  int width = 960, height = 640;
  std::string title;
};

void writeErrorPlot(const std::vector<MethodRow>& rows, const PlotOptions& options, const std::string& path);

}  // namespace stipple
