#include "core/default_correction_table.hpp"

#include <string_view>

#include "core/correction_table_text.hpp"

namespace stipple {

namespace {

// Written by `stipple lut build --embed` and `stipple lut refine --embed` (see
// docs/relaxation.md for the exact commands); the same text is in data/correction_table_*.txt.
constexpr std::string_view kPaperSizeTable =
#include "core/default_correction_table_8x21.inc"
    ;

constexpr std::string_view kFineTable =
#include "core/default_correction_table_21x144.inc"
    ;

}  // namespace

const CorrectionTable* shippedCorrectionTable(int importanceBins) {
  // Parsed once, on first use; a shipped table that does not parse is a build defect.
  static const CorrectionTable paper = parseCorrectionTable(kPaperSizeTable);
  static const CorrectionTable fine = parseCorrectionTable(kFineTable);
  if (importanceBins == paper.importanceBins) return &paper;
  if (importanceBins == fine.importanceBins) return &fine;
  return nullptr;
}

const CorrectionTable& defaultCorrectionTable() { return *shippedCorrectionTable(21); }

}  // namespace stipple
