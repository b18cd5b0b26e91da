#pragma once
// The lookup table of corrective vectors and the paper's formulas that index
// it (docs/penrose-sampling.md, section 6). The table's other topics: the bulk
// corrector (corrector.hpp), the text format (correction_table_text.hpp) and
// exactly N corrected points (corrected_sampling.hpp).
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "core/fibonacci.hpp"
#include "core/geometry.hpp"
#include "core/sampler.hpp"
#include "core/tiling.hpp"

namespace stipple {

// log(φ²): the importance bins are equal steps of log_{φ²}(1 + √5·T).
inline const double kLogPhiSquared = 2 * std::log(kPhi);


// The paper's structural index: six digits, 21 values.
inline constexpr int kStructuralIndices = 21;
inline constexpr int kPaperStructuralDigits = 6;

// A structural index of D digits (D even, 2..16) reads the D most significant
// digits of the point's 2k-digit F-code as a D-digit code: F_{D+2} values
// (6 digits: 21, 8: 55, 10: 144, 12: 377). More digits describe more of the
// point's neighbourhood in the tiling (docs/relaxation.md measures how much
// that helps); D = 6 is section 6's i_s.
constexpr int structuralClassCount(int digits) { return static_cast<int>(fibonacci(digits + 2)); }
inline constexpr int kMinStructuralDigits = 2, kMaxStructuralDigits = 16;

// The D-digit structural index of a sample whose frame is `frame`: the top D
// digits of its 2k-digit code (00 pairs above the birth level, then the digits
// the sampler kept at birth) read as a D-digit code.
int structuralClass(const Sample& sample, const LocalFrame& frame, int digits);
// A code of digits (bit b weighs F_{b+2}) as a number: Σ d_b · F_{b+2}.
int zeckendorfIndex(unsigned code);

// The index of the same point with only the `coarserDigits` most significant of
// its `digits` digits (e.g. 10 -> 6: the paper's i_s).
int coarserStructuralClass(int index, int digits, int coarserDigits);

struct CorrectionTable {
  int importanceBins = 0;      // n_iv
  int structuralDigits = kPaperStructuralDigits;
  std::vector<Vec2> offsets;   // importanceBins x structuralClasses(), (L_u, L_v) in tile scales
  std::string provenance;      // how and with which settings it was made

  int structuralClasses() const { return structuralClassCount(structuralDigits); }
  size_t indexOf(int importanceIndex, int structuralIndex) const {
    return static_cast<size_t>(importanceIndex) * static_cast<size_t>(structuralClasses()) +
           static_cast<size_t>(structuralIndex);
  }
  Vec2 at(int importanceIndex, int structuralIndex) const { return offsets[indexOf(importanceIndex, structuralIndex)]; }
};

// i_v = floor(n · frac(log_{φ²}(1 + √5 · T))).
int importanceIndex(double threshold, int bins);
// The same, for a point whose frame sits at `level` (clamped into the level's bins).
int importanceIndexAtLevel(double threshold, int level, int bins);

// The corrected position: p + s_k · (L_u · u(d_k) + L_v · u(d_k + 5)).
Vec2 correctedPosition(const Sample& sample, double magnitude, double rootScale, const CorrectionTable& table);

}  // namespace stipple
