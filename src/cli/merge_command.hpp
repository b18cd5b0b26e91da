#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "params/param.hpp"

namespace stipple {

// `stipple merge TILE... -o OUT`: the outputs of `stipple IMAGE --tile K/N` (all N of
// them, SVG or CSV) joined into the bytes one streamed run of IMAGE writes.
void registerMergeCommand(CLI::App& app);

// Its tiles (by position) and -o, declared once (--help, `stipple list`, docs/options.md).
std::vector<Param> mergeParams();
inline constexpr const char* kMergeSummary = "Join the outputs of --tile K/N runs (SVG or CSV) into one drawing";

// The merged text of `tiles` (their paths, in order for CSV; SVG tiles are put in
// order by the tile line each carries). Throws UserError naming the file at fault.
std::string mergedTiles(const std::vector<std::string>& tiles, bool svg);

}  // namespace stipple
