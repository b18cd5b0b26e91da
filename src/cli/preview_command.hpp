#pragma once
#include <CLI/CLI.hpp>

#include <vector>

#include "params/param.hpp"

namespace stipple {

// `stipple preview IMAGE [--port P]`: the live preview in the browser (docs/preview.md).
void registerPreviewCommand(CLI::App& app);

// Its image (by position) and --port, declared once (--help, `stipple list`, docs/options.md).
std::vector<Param> previewParams();
inline constexpr const char* kPreviewSummary =
    "Tune a stipple in the browser: a local page with live controls (http://127.0.0.1:PORT/, loopback only)";

}  // namespace stipple
