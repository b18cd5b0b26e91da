#pragma once
// The correction tables shipped with the tool, learnt by `stipple lut build`
// and embedded, so that no file is needed at run time (docs/relaxation.md).
#include "core/correction_formulas.hpp"

namespace stipple {

// The table shipped with the tool, embedded in the binary.
const CorrectionTable& defaultCorrectionTable();

// The shipped table with this many importance bins (8: the paper's size), or
// nullptr when none is shipped at that size.
const CorrectionTable* shippedCorrectionTable(int importanceBins);

}  // namespace stipple
