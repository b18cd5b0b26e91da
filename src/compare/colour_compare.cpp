#include "compare/colour_compare.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "compare/colour_difference.hpp"
#include "compare/compare_report.hpp"
#include "compare/image_error.hpp"
#include "pipeline/importance_source.hpp"
#include "methods/error_diffusion.hpp"
#include "model_cv/importance_mat.hpp"
#include "pipeline/stipple_job.hpp"
#include "pipeline/drawing_output.hpp"

namespace stipple {

namespace {

bool hasColour(const std::vector<ImportanceMap>& rgb) {
  return cv::norm(matOf(rgb[0]), matOf(rgb[1]), cv::NORM_INF) > 0 || cv::norm(matOf(rgb[0]), matOf(rgb[2]), cv::NORM_INF) > 0;
}

// The maps clamped to [0, 1]: a halftone cannot show more (as the grey comparison).
void clampInks(std::vector<ImportanceMap>& inks) {
  for (ImportanceMap& ink : inks) ink.values = floatImageOf(cv::min(cv::max(matOf(ink), 0.0), 1.0));
}

double inkIntegral(const std::vector<ImportanceMap>& inks) {
  double sum = 0;
  for (const ImportanceMap& ink : inks) sum += importanceSum(ink);
  return sum;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Runs `method` `runs` times (at least once), keeping the last result; the median time.
template <class Method>
auto timed(int runs, double& medianSeconds, const Method& method) {
  std::vector<double> seconds;
  decltype(method()) result;
  for (int r = 0; r < std::max(1, runs); ++r) {
    const auto start = std::chrono::steady_clock::now();
    result = method();
    seconds.push_back(secondsSince(start));
  }
  std::sort(seconds.begin(), seconds.end());
  const size_t n = seconds.size();
  medianSeconds = n % 2 ? seconds[n / 2] : (seconds[n / 2 - 1] + seconds[n / 2]) / 2;
  return result;
}

// One binary layer per ink. A black ink (the last of cmyk) goes first, and
// each colour ink is diffused on its channel's whole darkness,
// 1 − (1 − colour)(1 − black), where black has left the paper white: diffused
// alone, a colour layer's pattern multiplies black's, and the product of two
// binary patterns has error at low frequencies, which the eye filter keeps
// (3-10 dB below rgb, 11 on a dark photo: docs/colour.md).
std::vector<cv::Mat> halftoneLayers(const std::vector<ImportanceMap>& inks, const DiffusionKernel& kernel) {
  const bool black = inks.back().name == "black";
  const size_t colours = black ? inks.size() - 1 : inks.size();
  std::vector<cv::Mat> layers(inks.size());
  DiffusionOptions options;
  if (black) {
    layers.back() = diffuseError(matOf(inks.back()), kernel);
    options.alreadyDark = &layers.back();
  }
  for (size_t i = 0; i < colours; ++i) {
    const cv::Mat darkness = black ? 1.0 - (1.0 - matOf(inks[i])).mul(1.0 - matOf(inks.back())) : matOf(inks[i]);
    layers[i] = diffuseError(darkness, kernel, options);
  }
  return layers;
}

ColourRow floydSteinberg(const ColourInput& input, const std::vector<ImportanceMap>& inks, const std::string& name,
                         double sigma, int runs) {
  const bool black = inks.back().name == "black";
  ColourRow row{name, black ? "kernel=floyd-steinberg per ink, black first" : "kernel=floyd-steinberg per ink", 0, 0,
                {}, {}};
  const DiffusionKernel& kernel = findDiffusionKernel("floyd-steinberg");
  const std::vector<cv::Mat> halftones = timed(runs, row.medianSeconds, [&] { return halftoneLayers(inks, kernel); });
  for (const cv::Mat& h : halftones) row.marks += static_cast<size_t>(cv::countNonZero(h));
  row.light = composedHalftones(halftones, inks);
  row.error = compareColours(input.light, row.light, sigma);
  return row;
}

// As `stipple IMAGE --color MODE -n N` places and draws them: -n shared among
// the inks by their need, each ink's points by the main job's sample and relax
// stages (sampleLayer), drawn by the default dots style with its tone rule,
// composed in linear light.
ColourRow stipples(const ColourInput& input, const std::vector<ImportanceMap>& inks, const std::string& name,
                   double sigma, int runs) {
  ColourRow row{name, "default (table, relax=" + std::to_string(kDefaultRelaxIterations) + "), -n shared", 0, 0, {}, {}};
  const std::vector<size_t> counts = pointsPerInk(inks, input.points);
  Drawing drawing = timed(runs, row.medianSeconds, [&] {
    Drawing d;
    d.width = inks.front().width();
    d.height = inks.front().height();
    StippleJob job;  // the main command's defaults, on its default threads
    job.samplerThreads = defaultThreadCount();
    StippleReport report;
    for (size_t i = 0; i < inks.size(); ++i) d.layers.push_back(sampleLayer(inks[i], counts[i], job, report));
    return d;
  });
  for (const Layer& layer : drawing.layers) row.marks += layer.points.size();
  row.light = drawingLight(drawing, {});
  row.error = compareColours(input.light, row.light, sigma);
  return row;
}

}  // namespace

ColourInput loadColourInput(const std::string& path, const std::vector<std::string>& filters, size_t points) {
  ImportanceOptions options;
  options.filters = filters;
  options.colorMode = ColorMode::Rgb;
  ColourInput input;
  input.rgbInks = loadImportance(path, options);
  if (!hasColour(input.rgbInks)) return {};
  options.colorMode = ColorMode::Cmyk;
  input.cmykInks = loadImportance(path, options);
  clampInks(input.rgbInks);
  clampInks(input.cmykInks);
  std::vector<cv::Mat> channels;
  for (const ImportanceMap& ink : input.rgbInks) channels.push_back(1.0 - matOf(ink));
  cv::merge(channels, input.light);
  const double dotArea = std::numbers::pi * 1.5 * 1.5;  // compare_runner's kDefaultDotRadius
  input.points = points > 0 ? points : static_cast<size_t>(std::lround(inkIntegral(input.cmykInks) / dotArea));
  return input;
}

cv::Mat composedHalftones(const std::vector<cv::Mat>& halftones, const std::vector<ImportanceMap>& inks) {
  CV_Assert(halftones.size() == inks.size() && !halftones.empty());
  cv::Mat light(halftones.front().size(), CV_32FC3, cv::Scalar::all(1.0));
  for (size_t i = 0; i < inks.size(); ++i) {
    float absorbed[3];
    for (int c = 0; c < 3; ++c) absorbed[c] = 1 - srgbToLinear(static_cast<float>(inks[i].inkRgb[c]));
    const cv::Mat& ink = halftones[i];
    light.forEach<cv::Vec3f>([&](cv::Vec3f& pixel, const int* at) {
      const float h = ink.at<float>(at[0], at[1]);
      for (int c = 0; c < 3; ++c) pixel[c] *= 1 - h * absorbed[c];
    });
  }
  return light;
}

ColourError compareColours(const cv::Mat& reference, const cv::Mat& rendering, double sigma) {
  CV_Assert(reference.type() == CV_32FC3 && rendering.type() == CV_32FC3 && reference.size() == rendering.size());
  const cv::Mat a = eyeFilter(reference, sigma), b = eyeFilter(rendering, sigma);
  ColourError e;
  const double norm = cv::norm(a, b, cv::NORM_L2);
  e.psnr = peakSignalToNoise(norm * norm / static_cast<double>(a.total() * 3));
  double sum = 0;
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x) {
      const cv::Vec3f p = a.at<cv::Vec3f>(y, x), q = b.at<cv::Vec3f>(y, x);
      sum += deltaE2000({p[0], p[1], p[2]}, {q[0], q[1], q[2]});
    }
  e.meanDeltaE = sum / static_cast<double>(a.total());
  const cv::Scalar meanA = cv::mean(reference), meanB = cv::mean(rendering);
  e.toneDeltaE = deltaE2000({meanA[0], meanA[1], meanA[2]}, {meanB[0], meanB[1], meanB[2]});
  return e;
}

std::vector<ColourRow> runColourComparison(const ColourInput& input, double sigma, int runs) {
  return {floydSteinberg(input, input.rgbInks, "fs-rgb", sigma, runs),
          floydSteinberg(input, input.cmykInks, "fs-cmyk", sigma, runs),
          stipples(input, input.rgbInks, "stipple-rgb", sigma, runs),
          stipples(input, input.cmykInks, "stipple-cmyk", sigma, runs)};
}

std::string colourResultsCsv(const std::vector<ColourRow>& rows) {
  std::ostringstream out;
  out << "method,parameters,marks,median_seconds,psnr_linear_rgb_db,mean_delta_e2000,mean_colour_delta_e2000\n";
  for (const ColourRow& r : rows)
    out << r.name << ",\"" << r.parameters << "\"," << r.marks << ',' << reportNumber(r.medianSeconds) << ','
        << reportNumber(r.error.psnr) << ',' << reportNumber(r.error.meanDeltaE) << ','
        << reportNumber(r.error.toneDeltaE) << '\n';
  return out.str();
}

std::string colourResultsTable(const std::vector<ColourRow>& rows) {
  std::ostringstream out;
  char line[160];
  std::snprintf(line, sizeof line, "%-16s %8s %11s %8s %8s %8s\n", "colour method", "marks", "median ms", "PSNR",
                "mean dE", "mean-col");
  out << line;
  for (const ColourRow& r : rows) {
    std::snprintf(line, sizeof line, "%-16s %8zu %11.2f %8.2f %8.2f %8.2f\n", r.name.c_str(), r.marks,
                  1000 * r.medianSeconds, r.error.psnr, r.error.meanDeltaE, r.error.toneDeltaE);
    out << line;
  }
  return out.str();
}

}  // namespace stipple
