#pragma once
#include <CLI/CLI.hpp>

#include <vector>

#include "params/param.hpp"

namespace stipple {

// `stipple lights MAP -n 300 -o lights.json`: an HDR environment map reduced
// to point lights (the paper's section 5).
void registerLightsCommand(CLI::App& app);

// Its map (by position) and options, declared once (--help, `stipple list`,
// docs/options.md and the checks read them).
std::vector<Param> lightsOptionParams();
inline constexpr const char* kLightsSummary = "Reduce an HDR environment map (lat-long) to point lights";

}  // namespace stipple
