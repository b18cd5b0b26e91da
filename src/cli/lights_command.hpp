#pragma once
#include <CLI/CLI.hpp>

#include <vector>

#include "params/param.hpp"

namespace stipple {

// `stipple lights MAP -n 300 -o lights.json`: an HDR environment map reduced
// to point lights (the paper's section 5).
void registerLightsCommand(CLI::App& app);

// Its options, declared once (--help, docs/options.md and the checks read them).
std::vector<Param> lightsOptionParams();

}  // namespace stipple
