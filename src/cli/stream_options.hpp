#pragma once
#include <CLI/CLI.hpp>

#include <string>

namespace stipple {

// --band-rows, --tile and --stream-plan (pipeline/streamed_job.hpp, docs/cluster.md).
void addStreamOptions(CLI::App& app, int& bandRows, std::string& tile, std::string& planPath);

}  // namespace stipple
