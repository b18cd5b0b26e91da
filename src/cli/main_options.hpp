#pragma once
// The main command's options, declared once (params/param.hpp): registered with
// CLI11 from here (app.cpp), shown by --help, docs/options.md and `stipple list --json`,
// and read by jobFrom into a StippleJob.
#include <vector>

#include "params/param.hpp"

namespace stipple {

std::vector<Param> mainOptionParams();

// --lut FILE and --no-lut, for every command that samples (lut_command.cpp reads them).
std::vector<Param> correctionTableParams();

// --max-megapixels, for every command that reads images.
Param pixelLimitParam();

// -q/--quiet: only errors on stderr (the main command, lights).
Param quietParam();

// The main command's images, by position.
Param mainInputsParam();

}  // namespace stipple
