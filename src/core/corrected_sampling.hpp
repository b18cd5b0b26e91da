#pragma once
// Sampled points moved by the correction table: all of a set (-m), or exactly
// N (-n) by the sampler's own selection rule (core/exact_count.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/corrector.hpp"
#include "core/importance_view.hpp"
#include "core/max_pyramid.hpp"
#include "core/pair_shortening.hpp"
#include "core/sampler.hpp"

namespace stipple {

struct CorrectedSet {
  std::vector<Sample> samples;  // positions corrected, all inside [0,width) x [0,height)
  double magnitude = 0;
  double rootScale = 0;         // s0 of the root tile
  size_t dropped = 0;           // points the table would move out of the image, kept where sampled
  // With a table and a map, the share of its move each point kept (1: all of it,
  // as on constant importance; 0: none, where it was sampled), in the samples'
  // order, in 255ths (a byte a point: the 10^8-point run's memory): the tone
  // rule's overlap follows it (styles/shared_params.cpp). Empty: all of it.
  std::vector<uint8_t> tableShares;
  float shareOf(size_t i) const { return tableShares.empty() ? 1.0f : tableShares[i] / 255.0f; }
};
inline uint8_t shareByte(float share) { return static_cast<uint8_t>(std::lround(255 * std::clamp(share, 0.0f, 1.0f))); }

// Every point of `set` moved by the table at the set's magnitude; one that
// the table would move out of [0,width) x [0,height) keeps its sampled
// position and is counted in `dropped` (for `-m`). With `map`, the moves are
// damped where the importance changes (Corrector::neighbourhoodWeight) and
// shortened where they would make close pairs (core/pair_shortening.hpp).
CorrectedSet correctEvery(SampleSet set, const CorrectionTable& table, int width, int height,
                          const ImportanceView* map = nullptr);

// The pair rule as a run applies it: its options, the points a pixel at unit
// importance (densityPerImportance), and the map its probes look at.
struct PairRuleRun {
  PairShortening options;
  double densityPerImportance = 0;
  const ImportanceView* map = nullptr;
};

// `points`, at their sampled positions, each moved by `correct` or left where
// sampled when that would take it out of `image`; then, with `pairs`, their
// close pairs shortened. Returns how many of the first `own` were left in place:
// a streamed band's points come first, those of the rows around it after.
// With `shares`, it is set to the share of its table move each point kept
// (CorrectedSet::tableShares, in 255ths).
size_t correctPoints(std::vector<Sample>& points, size_t own, Corrector& correct, Rect image,
                     const PairRuleRun* pairs = nullptr, std::vector<uint8_t>* shares = nullptr);

// How the in-memory run applies the rule: in bands of rows, each with the
// points of `halo` rows around it (those within the rule's reach), so that the
// rule's 30 or so bytes a point are held for one band at a time, not for the set.
struct RuleBands {
  int halosPerBand = 16;  // a band's rows: its halo's points add 2 / halosPerBand to the work
  int halo = -1;          // rows: ceil(pairShorteningReach) + 1 unless set (fewer only to test it)
};

// correctPoints for every point of `samples`, band by band: the same positions
// to the bit as for the whole set at once, when the halo is the rule's reach.
// `shares`, when given, gets one share a point as correctPoints sets it, in 255ths.
size_t correctInBands(std::vector<Sample>& samples, Corrector& correct, Rect image, const PairRuleRun& pairs,
                      const RuleBands& bands = {}, std::vector<uint8_t>* shares = nullptr);

// Exactly `count` corrected points inside the map (fewer only when it cannot
// give that many): sampleCount's set, each point moved by the table unless
// that would take it out of the map, damped and shortened as above;
// table == nullptr samples without correction.
CorrectedSet sampleCountCorrected(const MaxPyramid& importance, size_t count, const SamplingDomain& domain,
                                  const CorrectionTable* table, unsigned threads = 1);

}  // namespace stipple
