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

// The options of `lut report`, declared once (--help, docs/options.md and the checks read them).
std::vector<Param> lutReportParams();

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
