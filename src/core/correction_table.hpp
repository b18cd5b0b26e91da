#pragma once
// The lookup table of corrective vectors (docs/penrose-sampling.md, section 6).
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry.hpp"
#include "core/sampler.hpp"

namespace stipple {

inline constexpr int kStructuralIndices = 21;

struct CorrectionTable {
  int importanceBins = 0;      // n_iv
  std::vector<Vec2> offsets;   // importanceBins x 21, (L_u, L_v) in tile scales
  std::string provenance;      // how and with which settings it was made

  Vec2 at(int importanceIndex, int structuralIndex) const {
    return offsets[static_cast<size_t>(importanceIndex) * kStructuralIndices + structuralIndex];
  }
};

// i_v = floor(n · frac(log_{φ²}(1 + √5 · T))).
int importanceIndex(double threshold, int bins);

// The corrected position: p + s_k · (L_u · u(d_k) + L_v · u(d_k + 5)).
Vec2 correctedPosition(const Sample& sample, double magnitude, double rootScale, const CorrectionTable& table);

// Plain-text format that states its size and provenance; parse throws UserError on malformed text.
std::string formatCorrectionTable(const CorrectionTable& table);
CorrectionTable parseCorrectionTable(std::string_view text);

// The table shipped with the tool, embedded in the binary.
const CorrectionTable& defaultCorrectionTable();

struct CorrectedSet {
  std::vector<Sample> samples;  // positions corrected, all inside [0,width) x [0,height)
  double magnitude = 0;
  size_t dropped = 0;           // corrected points that left the image, replaced to keep the count
};

// Exactly `count` corrected points inside the map (fewer only when it cannot
// give that many); table == nullptr samples without correction.
CorrectedSet sampleCountCorrected(const MaxPyramid& importance, size_t count, const SamplingDomain& domain,
                                  const CorrectionTable* table);

}  // namespace stipple
