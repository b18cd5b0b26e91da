#pragma once
// Runs methods on one darkness map: wall time over several runs, the halftone
// each one draws, and its errors (docs/quality-metrics.md).
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "compare/compare_methods.hpp"
#include "compare/image_error.hpp"
#include "core/metrics.hpp"
#include "pipeline/drawing_output.hpp"

namespace stipple {

struct RunSettings {
  int runs = 5;            // timed runs per method; the median is reported
  double sigma = 1.5;      // eye filter, pixels
  size_t points = 0;       // dots of the stippling methods; 0: as many as make dots of kDefaultDotRadius
  bool toneCurve = true;   // also measure tone reproduction on constant patches
};

// With -n not given, dots of this radius cover the image's darkness (px).
inline constexpr double kDefaultDotRadius = 1.5;

struct Timing {
  double median = 0, min = 0, max = 0;  // seconds
};

struct MethodRow {
  std::string name, family, parameters;
  size_t marks = 0;         // points of a stipple, black pixels of a binary halftone
  double dotRadius = 0;     // stipples only
  Timing seconds;
  ImageError error;
  // max |mean darkness − g| over constant patches g = 0, 0.1, … 1; empty when not measured
  std::optional<double> toneCurveDeviation;
  // Close pairs where the density changes (stipples only; docs/quality-metrics.md)
  std::optional<ClosePairStats> closePairs;
  cv::Mat halftone;         // the rendering as darkness, at the input's resolution
  MethodOutput output;      // what the method produced (points or binary raster), for styled drawings
};

// The user's image as the methods see it: the main job's decode, importance and
// filter-chain stages (loadImportance), the first map clamped to [0, 1] (a halftone
// can only show that range), points 0. UserError below 11 x 11 (SSIM's window).
MethodInput loadMethodInput(const std::string& path, const std::vector<std::string>& filters);

// The stippling methods' dot count for a map, per RunSettings::points.
size_t stipplePointCount(const cv::Mat& darkness, size_t requested);

// A method's output as a drawing of `map` (whose values are the input's
// darkness): a stipple's points, or a raster halftone's ink pixels as points
// at their centres (rasterLayer), so that every style can draw either.
Drawing methodDrawing(const MethodOutput& output, const ImportanceMap& map);

// The output of one method as a darkness image at the input's resolution.
cv::Mat renderedDarkness(const MethodOutput& output, const MethodInput& input);

// The largest deviation of the rendered mean darkness from g over constant
// 64 x 64 patches g = 0, 0.1, … 1, stipples with dots of `dotRadius`.
double toneCurveDeviation(const CompareMethod& method, double dotRadius);

// Runs every method `settings.runs` times on `input`; `progress` (may be empty)
// hears each method's name before it runs.
std::vector<MethodRow> runComparison(const MethodInput& input, const std::vector<CompareMethod>& methods,
                                     const RunSettings& settings,
                                     const std::function<void(const std::string&)>& progress = {});

}  // namespace stipple
