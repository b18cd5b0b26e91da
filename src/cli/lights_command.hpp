#pragma once
#include <CLI/CLI.hpp>

namespace stipple {

// `stipple lights MAP -n 300 -o lights.json`: an HDR environment map reduced
// to point lights (the paper's section 5).
void registerLightsCommand(CLI::App& app);

}  // namespace stipple
