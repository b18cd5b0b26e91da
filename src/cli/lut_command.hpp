#pragma once
// `stipple lut`: learn (build), inspect (show) and measure (report) the table
// of corrective vectors (docs/penrose-sampling.md, section 6; docs/relaxation.md).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/correction_table.hpp"
#include "params/param.hpp"

namespace stipple {

void registerLutCommand(CLI::App& app);

// Each subcommand's options and arguments, declared once (--help, `stipple list`,
// docs/options.md and the checks read them); build and refine add their settings
// (methods/lut_learning.hpp, methods/lut_refinement.hpp) as --NAME options.
std::vector<Param> lutBuildParams();
std::vector<Param> lutRefineParams();
std::vector<Param> lutShowParams();
std::vector<Param> lutReportParams();

inline constexpr const char* kLutBuildSummary = "Learn the table by Lloyd relaxation of constant-importance patches";
inline constexpr const char* kLutRefineSummary =
    "Push a table's systematic close pairs apart on training patches (still one lookup per point)";
inline constexpr const char* kLutShowSummary = "Print a table's size, provenance and offsets per importance bin";
inline constexpr const char* kLutReportSummary =
    "ρ_min, ρ_avg and spectra of constant importance, with and without tables";

// A table from a file written by `stipple lut build`, or "builtin:N" for a
// shipped one; UserError naming the file when it cannot be read or parsed.
CorrectionTable loadCorrectionTable(const std::string& spec);

// `--lut FILE` and `--no-lut` for any command that samples.
struct CorrectionTableChoice {
  std::string spec;       // empty: the shipped default
  bool disabled = false;  // --no-lut
  CorrectionTable loaded;
};
void addCorrectionTableOptions(CLI::App& command, CorrectionTableChoice& choice);
// The table to pass to sampleCountCorrected: nullptr for --no-lut.
const CorrectionTable* resolveCorrectionTable(CorrectionTableChoice& choice);

}  // namespace stipple
