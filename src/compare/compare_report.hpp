#pragma once
// The comparison's tables: results.csv, results.json and the short stdout table.
#include <string>
#include <vector>

#include "compare/compare_runner.hpp"

namespace stipple {

struct ReportContext {
  std::string input;          // the user's image
  int width = 0, height = 0;
  RunSettings settings;
  std::vector<std::string> notes;  // e.g. methods left out and why
};

// Six significant digits; "inf" for an exact match (PSNR of MSE 0).
std::string reportNumber(double v);

std::string resultsCsv(const std::vector<MethodRow>& rows);
std::string resultsJson(const std::vector<MethodRow>& rows, const ReportContext& context);
// A fixed-width table of the main figures, one line per method.
std::string resultsTable(const std::vector<MethodRow>& rows);

}  // namespace stipple
