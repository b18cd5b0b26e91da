#pragma once
// The correction table as text: a plain format that states its size and provenance.
#include <string>
#include <string_view>

#include "core/correction_formulas.hpp"

namespace stipple {

// Plain-text format that states its size and provenance; parse throws UserError on malformed text.
std::string formatCorrectionTable(const CorrectionTable& table);
CorrectionTable parseCorrectionTable(std::string_view text);

}  // namespace stipple
