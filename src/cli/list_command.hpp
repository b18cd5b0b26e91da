#pragma once
#include <CLI/CLI.hpp>

namespace stipple {

// `stipple list [filters|styles]`: what can be named on the command line,
// with every parameter, its default and range, from the same tables that check them.
void registerListCommand(CLI::App& app);

}  // namespace stipple
