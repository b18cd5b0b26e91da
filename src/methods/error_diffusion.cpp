#include "methods/error_diffusion.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>

#include "util/error.hpp"

namespace stipple {

namespace {

// A kernel from its published integer weights: `rows` lists every row from the
// current one down, `origin` is the current pixel's column in row 0.
DiffusionKernel publishedKernel(std::string name, std::string summary, int origin,
                                std::vector<std::vector<double>> rows, double divisor) {
  DiffusionKernel k{std::move(name), std::move(summary), origin, static_cast<int>(rows.front().size()),
                    static_cast<int>(rows.size()), {}};
  for (const auto& row : rows)
    for (double w : row) k.weights.push_back(w / divisor);
  return k;
}

std::vector<DiffusionKernel> makeKernels() {
  // The weights are those printed in the cited papers (and collected in
  // Ulichney, "Digital Halftoning", MIT Press 1987, and Crocker's survey).
  return {
      publishedKernel("floyd-steinberg",
                      "Floyd & Steinberg 1976, An adaptive algorithm for spatial greyscale, Proc. SID 17(2)", 1,
                      {{0, 0, 7}, {3, 5, 1}}, 16),
      publishedKernel("jarvis-judice-ninke",
                      "Jarvis, Judice & Ninke 1976, display of continuous tone pictures on bilevel displays, CGIP 5",
                      2, {{0, 0, 0, 7, 5}, {3, 5, 7, 5, 3}, {1, 3, 5, 3, 1}}, 48),
      publishedKernel("stucki", "Stucki 1981, MECCA, IBM Research report RZ1060", 2,
                      {{0, 0, 0, 8, 4}, {2, 4, 8, 4, 2}, {1, 2, 4, 2, 1}}, 42),
      publishedKernel("burkes", "Burkes 1988, two-row simplification of Stucki (weights in powers of two)", 2,
                      {{0, 0, 0, 8, 4}, {2, 4, 8, 4, 2}}, 32),
      publishedKernel("sierra", "Sierra 1989, three-row filter", 2, {{0, 0, 0, 5, 3}, {2, 4, 5, 4, 2}, {0, 2, 3, 2, 0}},
                      32),
      publishedKernel("sierra-lite", "Sierra 1990, filter lite (2-1-1)", 1, {{0, 0, 2}, {1, 1, 0}}, 4),
      // Atkinson's MacPaint kernel spreads only 6/8 of the error on purpose:
      // highlights and shadows lose detail but the midtones gain contrast.
      publishedKernel("atkinson", "Bill Atkinson, Apple MacPaint 1984; diffuses 3/4 of the error", 1,
                      {{0, 0, 1, 1}, {1, 1, 1, 0}, {0, 1, 0, 0}}, 8),
  };
}

struct Tap {
  int dx, dy;
  double weight;
};

std::vector<Tap> tapsOf(const DiffusionKernel& k) {
  std::vector<Tap> taps;
  for (int r = 0; r < k.rows; ++r)
    for (int c = 0; c < k.columns; ++c)
      if (k.at(r, c) != 0) taps.push_back({c - k.originColumn, r, k.at(r, c)});
  return taps;
}

struct TapSet {
  std::vector<Tap> taps;
  int reach = 0, down = 0;  // farthest column offset either way, farthest row
  double total = 0;
};

TapSet tapSetOf(const DiffusionKernel& k) {
  TapSet set{tapsOf(k), 0, 0, k.total()};
  for (const Tap& t : set.taps) {
    set.reach = std::max(set.reach, std::abs(t.dx));
    set.down = std::max(set.down, t.dy);
  }
  return set;
}

// Adds `error` to the in-image targets of pixel (x, y), scanning in direction `dir`.
void spreadError(cv::Mat& work, const TapSet& set, int x, int y, int dir, double error) {
  if (x >= set.reach && x + set.reach < work.cols && y + set.down < work.rows) {
    for (const Tap& t : set.taps) work.at<double>(y + t.dy, x + dir * t.dx) += error * t.weight;
    return;  // the common case: every target inside, nothing to share out
  }
  double inImage = 0;
  for (const Tap& t : set.taps) {
    const int tx = x + dir * t.dx, ty = y + t.dy;
    if (tx >= 0 && tx < work.cols && ty < work.rows) inImage += t.weight;
  }
  if (inImage == 0) return;
  const double scale = error * set.total / inImage;
  for (const Tap& t : set.taps) {
    const int tx = x + dir * t.dx, ty = y + t.dy;
    if (tx >= 0 && tx < work.cols && ty < work.rows) work.at<double>(ty, tx) += scale * t.weight;
  }
}

void requireKernel(bool ok, const std::string& source, const std::string& what) {
  if (!ok) throw UserError(source + ": " + what);
}

// The name becomes a file name in the report: letters, digits, '-' and '_' only.
bool isPlainName(const std::string& name) {
  return !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '-' || c == '_';
  });
}

}  // namespace

double DiffusionKernel::total() const { return std::accumulate(weights.begin(), weights.end(), 0.0); }

const std::vector<DiffusionKernel>& diffusionKernels() {
  static const std::vector<DiffusionKernel> kernels = makeKernels();
  return kernels;
}

const DiffusionKernel& findDiffusionKernel(std::string_view name) {
  std::string known;
  for (const DiffusionKernel& k : diffusionKernels()) {
    if (k.name == name) return k;
    known += (known.empty() ? "" : ", ") + k.name;
  }
  throw UserError("unknown error-diffusion kernel '" + std::string(name) + "' (known: " + known + ")");
}

DiffusionKernel parseDiffusionKernel(const std::string& json, const std::string& source) {
  const nlohmann::json doc = nlohmann::json::parse(json, nullptr, false);
  requireKernel(doc.is_object(), source, "not a JSON object");
  requireKernel(doc.contains("weights") && doc["weights"].is_array() && !doc["weights"].empty(), source,
                "needs \"weights\": an array of rows");
  requireKernel(doc.contains("origin") && doc["origin"].is_number_integer(), source,
                "needs \"origin\": the current pixel's column in the first row");
  const double divisor = doc.value("divisor", 1.0);
  requireKernel(std::isfinite(divisor) && divisor > 0, source, "\"divisor\" must be a positive number");
  std::vector<std::vector<double>> rows;
  for (const auto& row : doc["weights"]) {
    requireKernel(row.is_array() && !row.empty() && (rows.empty() || row.size() == rows.front().size()), source,
                  "\"weights\" rows must be non-empty and of equal length");
    std::vector<double>& r = rows.emplace_back();
    for (const auto& w : row) {
      requireKernel(w.is_number() && std::isfinite(w.get<double>()), source, "weights must be finite numbers");
      r.push_back(w.get<double>());
    }
  }
  const int origin = doc["origin"].get<int>();
  requireKernel(origin >= 0 && origin < static_cast<int>(rows.front().size()), source, "\"origin\" is outside row 0");
  for (int c = 0; c <= origin; ++c)
    requireKernel(rows.front()[static_cast<size_t>(c)] == 0, source,
                  "row 0 may only weigh pixels right of the origin (not yet visited)");
  const std::string name = doc.contains("name") && doc["name"].is_string() ? doc["name"].get<std::string>() : "user-kernel";
  requireKernel(isPlainName(name), source, "\"name\" may only hold letters, digits, '-' and '_'");
  DiffusionKernel k = publishedKernel(name, "user kernel from " + source, origin, rows, divisor);
  requireKernel(k.total() > 0 && k.total() <= 1 + 1e-9, source, "weights must sum to a value in (0, 1]");
  return k;
}

cv::Mat diffuseError(const cv::Mat& darkness, const DiffusionKernel& kernel, const DiffusionOptions& options) {
  CV_Assert(darkness.type() == CV_32FC1);
  const cv::Mat* dark = options.alreadyDark;
  CV_Assert(dark == nullptr || (dark->type() == CV_32FC1 && dark->size() == darkness.size()));
  cv::Mat work;
  darkness.convertTo(work, CV_64F);  // double: the error sums stay exact enough to keep the mean
  cv::Mat dots(darkness.size(), CV_32FC1, cv::Scalar(0));
  const TapSet taps = tapSetOf(kernel);
  for (int y = 0; y < work.rows; ++y) {
    const bool reverse = options.serpentine && (y % 2 == 1);
    for (int i = 0; i < work.cols; ++i) {
      const int x = reverse ? work.cols - 1 - i : i;
      const double value = work.at<double>(y, x);
      const bool covered = dark != nullptr && dark->at<float>(y, x) >= 0.5f;
      const float dot = !covered && value >= 0.5 ? 1.0f : 0.0f;
      dots.at<float>(y, x) = dot;
      spreadError(work, taps, x, y, reverse ? -1 : 1, value - (covered ? 1.0f : dot));
    }
  }
  return dots;
}

}  // namespace stipple
