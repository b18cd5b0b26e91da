#pragma once
#include <CLI/CLI.hpp>

namespace stipple {

// `stipple preview IMAGE [--port P]`: the live preview in the browser (docs/preview.md).
void registerPreviewCommand(CLI::App& app);

}  // namespace stipple
