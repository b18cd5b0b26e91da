#include "core/corrected_sampling.hpp"

#include "core/exact_count.hpp"
#include "core/pair_shortening.hpp"

namespace stipple {

// ---------------------------------------------------------------------------
// Exactly N corrected points. The rule (documented in docs/relaxation.md):
// 1. candidates: sampleCount's, ordered as sampleCount admits them (AdmissionKey);
// 2. m := the ratio of the (N+1)-th candidate, the magnitude of the exact-N set
//    of sampleCount; every point is corrected with this m;
// 3. the first N candidates are corrected; one the table would move out of
//    the image keeps its sampled position (inside), so the border keeps its dots.

namespace {

// The corrected position, or the sampled one (inside the image) when the
// correction would move the point out: a border point replaced by a spare
// from anywhere left the border short of dots (the last rows drew 0.53 of the
// image's darkness where the first drew 0.70). Counts the points kept in place
// and notes the share of its move the point kept.
Vec2 correctedInside(Corrector& correct, const Sample& s, Rect image, size_t& keptInPlace, float& share) {
  const Vec2 moved = correct(s);
  share = static_cast<float>(correct.lastWeight());
  if (image.contains(moved)) return moved;
  ++keptInPlace;
  share = 0;
  return s.position;
}

}  // namespace

CorrectedSet correctEvery(SampleSet set, const CorrectionTable& table, int width, int height,
                          const ImportanceView* map, PairRule pairs) {
  const Rect image{0, 0, static_cast<double>(width), static_cast<double>(height)};
  Corrector correct(table, set.magnitude, set.rootScale, map);
  CorrectedSet result;
  result.magnitude = set.magnitude;
  result.rootScale = set.rootScale;
  const bool shorten = map != nullptr && pairs == PairRule::Shorten;
  std::vector<TableMove> moves;
  if (shorten) moves.reserve(set.samples.size());
  if (map) result.tableShares.resize(set.samples.size());
  float share = 1;
  for (size_t i = 0; i < set.samples.size(); ++i) {
    Sample& s = set.samples[i];
    const Vec2 sampled = s.position;
    s.position = correctedInside(correct, s, image, result.dropped, share);
    if (map) result.tableShares[i] = share;
    if (shorten) moves.push_back(tableMove(sampled, s.position));
  }
  if (shorten)
    shortenClosePairs(set.samples, moves, densityPerImportance(set.magnitude, set.rootScale),
                      pairShorteningFor(set.samples.size(), image.width() * image.height()), map,
                      &result.tableShares);
  result.samples = std::move(set.samples);
  return result;
}

// Steps 2 and 3 in the selection's own two passes over the candidates: the
// first N are corrected and compacted in place, in candidate order. Without a
// table the same rule keeps the same points: sampleCount's set.
CorrectedSet sampleCountCorrected(const MaxPyramid& importance, size_t count, const SamplingDomain& domain,
                                  const CorrectionTable* table, unsigned threads) {
  SampleSet set = sampleCandidates(importance, count, domain, threads);
  ExactCountRule rule(set.samples, count, set.magnitude);
  CorrectedSet result;
  result.magnitude = rule.magnitude();
  result.rootScale = set.rootScale;
  if (table == nullptr) {
    keepAdmitted(set.samples, rule, [](Sample&) {});
  } else {
    const ImportanceView& map = importance.base();
    const Rect image{0, 0, static_cast<double>(map.width), static_cast<double>(map.height)};
    Corrector correct(*table, result.magnitude, set.rootScale, &map);
    std::vector<TableMove> moves;
    moves.reserve(count);
    result.tableShares.reserve(count);
    keepAdmitted(set.samples, rule, [&](Sample& s) {
      const Vec2 sampled = s.position;
      s.position = correctedInside(correct, s, image, result.dropped, result.tableShares.emplace_back());
      moves.push_back(tableMove(sampled, s.position));
    });
    shortenClosePairs(set.samples, moves, densityPerImportance(result.magnitude, set.rootScale),
                      pairShorteningFor(set.samples.size(), image.width() * image.height()), &map,
                      &result.tableShares);
  }
  result.samples = std::move(set.samples);
  return result;
}

}  // namespace stipple
