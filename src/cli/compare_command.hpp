#pragma once
#include <CLI/CLI.hpp>
#include <vector>

#include "params/param.hpp"

namespace stipple {

// `stipple compare IMAGE -o FOLDER [--methods a,b] [--runs 5] [--sigma 1.5] [-n N] ...`:
// every chosen halftone and stippling method on the user's image, timed and
// measured, with tables, a plot and the renderings written into FOLDER.
void registerCompareCommand(CLI::App& app);

// Its options, declared once (docs/options.md).
std::vector<Param> compareOptionParams();

}  // namespace stipple
