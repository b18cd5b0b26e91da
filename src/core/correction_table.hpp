#pragma once
// The lookup table of corrective vectors (docs/penrose-sampling.md, section 6).
#include <bit>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/fibonacci.hpp"
#include "core/geometry.hpp"
#include "core/importance_view.hpp"
#include "core/sampler.hpp"
#include "core/tiling.hpp"

namespace stipple {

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

// correctedPosition for many points of one magnitude, at a fraction of the
// cost: the thresholds where each level's importance bins start are found
// once, and the level and bin of a point's T = m·I are remembered for recent
// importance values (maps have runs of equal values: 8-bit sources, flat
// regions), so most points cost a table lookup. One per thread: it caches.
//
// With `map` (the importance the points were sampled from), a point's move is
// scaled down where the importance changes within two tile scales of it
// (neighbourhoodWeight); without, every point moves as on constant importance.
class Corrector {
 public:
  Corrector(const CorrectionTable& table, double magnitude, double rootScale, const ImportanceView* map = nullptr);

  Vec2 operator()(const Sample& sample) {
    const Frame& frame = frameOf(sample.importance);
    if (frame.level < sample.birthLevel) [[unlikely]]  // only replacement points lie above T
      return moveInFrame(sample, clampedFrame(sample));
    return moveInFrame(sample, frame);
  }

 private:
  // What the frame of a point of T = m·I takes from T alone: k(T), T's row of
  // the table at that level, and s_k.
  struct Frame {
    float importance;
    int level;
    const Vec2* row;
    double scale;
  };
  static constexpr int kRecentBits = 10;

  const Frame& frameOf(float importance) {
    Frame& slot = recent_[(std::bit_cast<uint32_t>(importance) * 2654435761u) >> (32 - kRecentBits)];
    if (slot.importance != importance) slot = computeFrame(importance);
    return slot;
  }
  Vec2 moveInFrame(const Sample& s, const Frame& frame) const {
    const int steps = frame.level - s.birthLevel;
    const auto dir = static_cast<size_t>(frameDirection(s.birthDir, steps));
    const Vec2 offset = frame.row[classOfCode_[topDigitsAtFrame(s.birthDigits, steps, digits_)]];
    // dir is in 0..19 and the direction table runs twice round: no modulo.
    const double scale = map_ ? frame.scale * neighbourhoodWeight(s, frame.scale, dir) : frame.scale;
    return s.position + scale * (offset.x * kDirections[dir] + offset.y * kDirections[dir + 5]);
  }
  double neighbourhoodWeight(const Sample& s, double scale, size_t dir) const;
  Frame computeFrame(float importance) const;
  Frame clampedFrame(const Sample& sample) const;
  Frame frameAtLevel(float importance, int level) const;
  int binAt(double threshold, int level) const;

  const CorrectionTable& table_;
  const ImportanceView* map_;
  int digits_;
  double magnitude_;
  int startsPerLevel_ = 1;             // a power of two >= n_iv
  std::vector<double> binStarts_;      // per level: T where bins 1 .. n_iv − 1 begin, then +inf
  std::vector<uint16_t> classOfCode_;  // structural index of every D-digit code
  std::vector<double> scales_;         // s_k for every level
  std::vector<Frame> recent_;          // direct-mapped by the importance's bits
};

// Plain-text format that states its size and provenance; parse throws UserError on malformed text.
std::string formatCorrectionTable(const CorrectionTable& table);
CorrectionTable parseCorrectionTable(std::string_view text);

// The table shipped with the tool, embedded in the binary.
const CorrectionTable& defaultCorrectionTable();

struct CorrectedSet {
  std::vector<Sample> samples;  // positions corrected, all inside [0,width) x [0,height)
  double magnitude = 0;
  size_t dropped = 0;           // points the table would move out of the image, kept where sampled
};

// Every point of `set` moved by the table at the set's magnitude; one that
// the table would move out of [0,width) x [0,height) keeps its sampled
// position and is counted in `dropped` (for `-m`). With `map`, damped where
// the importance changes, as sampleCountCorrected does (Corrector::neighbourhoodWeight).
CorrectedSet correctEvery(SampleSet set, const CorrectionTable& table, int width, int height,
                          const ImportanceView* map = nullptr);

// Exactly `count` corrected points inside the map (fewer only when it cannot
// give that many): sampleCount's set, each point moved by the table unless
// that would take it out of the map; table == nullptr samples without correction.
CorrectedSet sampleCountCorrected(const MaxPyramid& importance, size_t count, const SamplingDomain& domain,
                                  const CorrectionTable* table, unsigned threads = 1);

}  // namespace stipple
