#pragma once
// Sampled points moved by the correction table: all of a set (-m), or exactly
// N (-n) by the sampler's own selection rule (core/exact_count.hpp).
#include <cstddef>
#include <vector>

#include "core/corrector.hpp"
#include "core/importance_view.hpp"
#include "core/max_pyramid.hpp"
#include "core/sampler.hpp"

namespace stipple {

struct CorrectedSet {
  std::vector<Sample> samples;  // positions corrected, all inside [0,width) x [0,height)
  double magnitude = 0;
  double rootScale = 0;         // s0 of the root tile
  size_t dropped = 0;           // points the table would move out of the image, kept where sampled
  // With a table and a map, the share of its move each point kept (1: all of it,
  // as on constant importance; 0: none, where it was sampled), in the samples'
  // order: the tone rule's overlap follows it (styles/shared_params.cpp).
  // Empty: every point as the table moves it.
  std::vector<float> tableShares;
};

// With the importance map, the table's moves are damped where it changes
// (Corrector::neighbourhoodWeight) and shortened where they would make close
// pairs (core/pair_shortening.hpp); a streamed band leaves the pairs to the
// caller, which shortens them with the points of its halo.
enum class PairRule { Shorten, LeaveToCaller };

// Every point of `set` moved by the table at the set's magnitude; one that
// the table would move out of [0,width) x [0,height) keeps its sampled
// position and is counted in `dropped` (for `-m`). With `map`, as sampleCountCorrected does.
CorrectedSet correctEvery(SampleSet set, const CorrectionTable& table, int width, int height,
                          const ImportanceView* map = nullptr, PairRule pairs = PairRule::Shorten);

// Exactly `count` corrected points inside the map (fewer only when it cannot
// give that many): sampleCount's set, each point moved by the table unless
// that would take it out of the map, damped and shortened as above;
// table == nullptr samples without correction.
CorrectedSet sampleCountCorrected(const MaxPyramid& importance, size_t count, const SamplingDomain& domain,
                                  const CorrectionTable* table, unsigned threads = 1);

}  // namespace stipple
