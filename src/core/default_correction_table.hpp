#pragma once
// The correction tables shipped with the tool, learnt by `stipple lut build`
// and embedded, so that no file is needed at run time (docs/relaxation.md).
#include "core/correction_table.hpp"

namespace stipple {

// The shipped table with this many importance bins (8: the paper's size), or
// nullptr when none is shipped at that size.
const CorrectionTable* shippedCorrectionTable(int importanceBins);

}  // namespace stipple
