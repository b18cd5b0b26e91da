#pragma once
// The lookup table of corrective vectors (docs/penrose-sampling.md, section 6),
// all of its topics: the table and its formulas, the bulk corrector, the text
// format, corrected sampling, and the tables shipped with the tool.
#include "core/corrected_sampling.hpp"
#include "core/correction_formulas.hpp"
#include "core/correction_table_text.hpp"
#include "core/corrector.hpp"
#include "core/default_correction_table.hpp"
