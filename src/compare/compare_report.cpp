#include "compare/compare_report.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace stipple {

namespace {

// JSON has no infinity: an exact match is written as null.
nlohmann::json jsonNumber(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// Share of points with local ρ < 0.5 among the steepest 10 % and the flattest half.
nlohmann::json closePairsJson(const MethodRow& r) {
  if (!r.closePairs) return nullptr;
  const ClosePairStats& c = *r.closePairs;
  return {{"steep_fraction", c.steepFraction}, {"steep_points", c.steepCount}, {"flat_fraction", c.flatFraction},
          {"flat_points", c.flatCount}, {"blur_sigma_px", c.blurSigma}};
}

std::string optionalNumber(const std::optional<ClosePairStats>& c, double ClosePairStats::*field) {
  return c ? reportNumber((*c).*field) : "";
}

nlohmann::json rowJson(const MethodRow& r) {
  return {{"method", r.name},
          {"family", r.family},
          {"parameters", r.parameters},
          {"marks", r.marks},
          {"dot_radius_px", r.dotRadius},
          {"seconds", {{"median", r.seconds.median}, {"min", r.seconds.min}, {"max", r.seconds.max}}},
          {"mse", r.error.mse},
          {"psnr_db", jsonNumber(r.error.psnr)},
          {"best_shift", {{"dx", r.error.shifted.dx}, {"dy", r.error.shifted.dy}, {"mse", r.error.shifted.mse}}},
          {"psnr_best_shift_db", jsonNumber(r.error.shiftedPsnr)},
          {"ssim", r.error.ssim},
          {"tone_error", r.error.tone},
          {"tone_curve_max_deviation", r.toneCurveDeviation ? jsonNumber(*r.toneCurveDeviation) : nlohmann::json()},
          {"close_pairs", closePairsJson(r)}};
}

}  // namespace

std::string reportNumber(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string resultsCsv(const std::vector<MethodRow>& rows) {
  std::ostringstream out;
  out << "method,family,parameters,marks,dot_radius_px,median_s,min_s,max_s,mse,psnr_db,shift_dx,shift_dy,"
         "psnr_best_shift_db,ssim,tone_error,tone_curve_max_deviation,close_pairs_steep,close_pairs_flat\n";
  for (const MethodRow& r : rows)
    out << csvField(r.name) << ',' << csvField(r.family) << ',' << csvField(r.parameters) << ',' << r.marks << ','
        << reportNumber(r.dotRadius) << ',' << reportNumber(r.seconds.median) << ',' << reportNumber(r.seconds.min) << ','
        << reportNumber(r.seconds.max) << ',' << reportNumber(r.error.mse) << ',' << reportNumber(r.error.psnr) << ','
        << reportNumber(r.error.shifted.dx) << ',' << reportNumber(r.error.shifted.dy) << ',' << reportNumber(r.error.shiftedPsnr)
        << ',' << reportNumber(r.error.ssim) << ',' << reportNumber(r.error.tone) << ','
        << (r.toneCurveDeviation ? reportNumber(*r.toneCurveDeviation) : "") << ','
        << optionalNumber(r.closePairs, &ClosePairStats::steepFraction) << ','
        << optionalNumber(r.closePairs, &ClosePairStats::flatFraction) << '\n';
  return out.str();
}

std::string resultsJson(const std::vector<MethodRow>& rows, const ReportContext& context) {
  nlohmann::json doc = {{"input", context.input},
                        {"width", context.width},
                        {"height", context.height},
                        {"runs", context.settings.runs},
                        {"eye_sigma_px", context.settings.sigma},
                        {"timing", "wall time of the method only (darkness map in, points or binary image out)"},
                        {"notes", context.notes},
                        {"methods", nlohmann::json::array()}};
  for (const MethodRow& r : rows) doc["methods"].push_back(rowJson(r));
  return doc.dump(2) + "\n";
}

std::string resultsTable(const std::vector<MethodRow>& rows) {
  std::ostringstream out;
  char line[160];
  std::snprintf(line, sizeof line, "%-22s %9s %11s %8s %8s %7s %8s %7s %7s\n", "method", "marks", "median ms", "PSNR",
                "PSNR@sh", "SSIM", "tone", "curve", "close%");
  out << line;
  for (const MethodRow& r : rows) {
    char curve[16] = "-";
    char close[16] = "-";
    if (r.toneCurveDeviation) std::snprintf(curve, sizeof curve, "%.4f", *r.toneCurveDeviation);
    if (r.closePairs) std::snprintf(close, sizeof close, "%.2f", 100 * r.closePairs->steepFraction);
    std::snprintf(line, sizeof line, "%-22s %9zu %11.2f %8.2f %8.2f %7.4f %+8.4f %7s %7s\n", r.name.c_str(), r.marks,
                  r.seconds.median * 1e3, r.error.psnr, r.error.shiftedPsnr, r.error.ssim, r.error.tone, curve, close);
    out << line;
  }
  return out.str();
}

}  // namespace stipple
