#include "compare/compare_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "compare/dot_raster.hpp"
#include "model_cv/importance_mat.hpp"
#include "pipeline/drawing_output.hpp"
#include "pipeline/importance_source.hpp"
#include "util/error.hpp"

namespace stipple {

namespace {

constexpr int kPatchSize = 64;

double integralOf(const cv::Mat& darkness) { return cv::sum(darkness)[0]; }

Timing timingOf(std::vector<double> seconds) {
  std::sort(seconds.begin(), seconds.end());
  const size_t n = seconds.size();
  const double median = n % 2 ? seconds[n / 2] : (seconds[n / 2 - 1] + seconds[n / 2]) / 2;
  return {median, seconds.front(), seconds.back()};
}

// Runs `method` `runs` times (at least once), keeping the last output.
MethodOutput timedRuns(const CompareMethod& method, const MethodInput& input, int runs, Timing& timing) {
  std::vector<double> seconds;
  MethodOutput output;
  for (int r = 0; r < std::max(1, runs); ++r) {
    const auto start = std::chrono::steady_clock::now();
    output = method.run(input);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  timing = timingOf(std::move(seconds));
  return output;
}

MethodRow rowFor(const CompareMethod& method, const MethodInput& input, const RunSettings& settings) {
  MethodRow row{method.name, familyName(method.family), method.parameters, 0, 0, {}, {}, {}, {}, {}, {}};
  if (method.prepare) method.prepare();
  row.output = timedRuns(method, input, settings.runs, row.seconds);
  const MethodOutput& output = row.output;
  row.halftone = renderedDarkness(output, input);
  row.marks = output.isStipple() ? output.points.size() : static_cast<size_t>(cv::countNonZero(output.halftone));
  if (output.isStipple()) {
    row.dotRadius = coverageMatchedRadius(integralOf(input.darkness), output.points.size());
    row.closePairs = closePairsWhereDensityChanges(output.points, importanceViewOf(input.darkness));
  }
  row.error = compareImages(input.darkness, row.halftone, settings.sigma);
  if (settings.toneCurve) {
    const double radius = row.dotRadius > 0 ? row.dotRadius : kDefaultDotRadius;
    row.toneCurveDeviation = toneCurveDeviation(method, radius);
  }
  return row;
}

}  // namespace

MethodInput loadMethodInput(const std::string& path, const std::vector<std::string>& filters) {
  ImportanceOptions importance;
  importance.filters = filters;
  const std::vector<ImportanceMap> maps = loadImportance(path, importance);
  if (maps.front().width() < 11 || maps.front().height() < 11)
    throw UserError(path + ": image too small to compare (" + std::to_string(maps.front().width()) + "x" +
                    std::to_string(maps.front().height()) + "; at least 11x11)");
  MethodInput input;
  cv::min(cv::max(matOf(maps.front()), 0.0), 1.0, input.darkness);
  input.darkness = input.darkness.clone();  // continuous, whatever the filters did
  input.domain = maps.front().domain;
  return input;
}

size_t stipplePointCount(const cv::Mat& darkness, size_t requested) {
  if (requested > 0) return requested;
  const double dotArea = std::numbers::pi * kDefaultDotRadius * kDefaultDotRadius;
  return static_cast<size_t>(std::lround(integralOf(darkness) / dotArea));
}

Drawing methodDrawing(const MethodOutput& output, const ImportanceMap& map) {
  Drawing drawing;
  drawing.width = map.width();
  drawing.height = map.height();
  if (!output.isStipple()) {
    drawing.layers.push_back(rasterLayer(output.halftone > 0.5f, &map));
    return drawing;
  }
  Layer& layer = drawing.layers.emplace_back();
  layer.map = &map;
  layer.relaxed = output.relaxed;
  layer.points.reserve(output.points.size());
  const bool kept = output.importance.size() == output.points.size();
  const bool shared = output.tableShares.size() == output.points.size();
  for (size_t i = 0; i < output.points.size(); ++i) {
    const Vec2 p = output.points[i];
    layer.points.push_back({p, kept ? output.importance[i] : map.values.at(static_cast<int>(p.x), static_cast<int>(p.y)),
                            shared ? output.tableShares[i] : 1.0f});
  }
  return drawing;
}

// Stipples are drawn by the tool's own default style (dots whose size follows
// the tone rule of docs/styles.md), so that the comparison sees what a user gets.
cv::Mat renderedDarkness(const MethodOutput& output, const MethodInput& input) {
  if (!output.isStipple()) return output.halftone;
  ImportanceMap map;
  map.values = floatImageOf(input.darkness);
  map.domain = input.domain;
  static const PreparedStyle defaultStyle{OutputOptions{}};  // resolved once, not per rendering
  return drawingDarkness(methodDrawing(output, map), defaultStyle);
}

double toneCurveDeviation(const CompareMethod& method, double dotRadius) {
  double worst = 0;
  for (int step = 0; step <= 10; ++step) {
    const double g = step / 10.0;
    MethodInput patch{cv::Mat(kPatchSize, kPatchSize, CV_32FC1, cv::Scalar(g)),
                      SamplingDomain::forImage(kPatchSize, kPatchSize), 0};
    patch.points = static_cast<size_t>(std::lround(g * kPatchSize * kPatchSize / (std::numbers::pi * dotRadius * dotRadius)));
    const cv::Mat rendered = renderedDarkness(method.run(patch), patch);
    worst = std::max(worst, std::abs(cv::mean(rendered)[0] - g));
  }
  return worst;
}

std::vector<MethodRow> runComparison(const MethodInput& input, const std::vector<CompareMethod>& methods,
                                     const RunSettings& settings,
                                     const std::function<void(const std::string&)>& progress) {
  std::vector<MethodRow> rows;
  for (const CompareMethod& method : methods) {
    if (progress) progress(method.name);
    rows.push_back(rowFor(method, input, settings));
  }
  return rows;
}

}  // namespace stipple
