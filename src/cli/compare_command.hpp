#pragma once
#include <CLI/CLI.hpp>
#include <vector>

#include "params/param.hpp"

namespace stipple {

// `stipple compare IMAGE -o FOLDER [--methods a,b] [--runs 5] [--sigma 1.5] [-n N] ...`:
// every chosen halftone and stippling method on the user's image, timed and
// measured, with tables, a plot and the renderings written into FOLDER.
void registerCompareCommand(CLI::App& app);

// Its image (by position) and options, declared once (--help, `stipple list`,
// docs/options.md and the checks read them).
std::vector<Param> compareOptionParams();
inline constexpr const char* kCompareSummary =
    "Halftone and stippling methods side by side on your image: error against run time, tables, plot and renderings";

}  // namespace stipple
