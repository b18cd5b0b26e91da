#include "core/corrected_sampling.hpp"

#include "core/exact_count.hpp"

namespace stipple {

size_t correctPoints(std::vector<Sample>& points, size_t own, Corrector& correct, Rect image,
                     const PairRuleRun* pairs) {
  // A border point replaced by a spare from anywhere left the border short of
  // dots (the last rows drew 0.53 of the image's darkness where the first drew
  // 0.70): one the table would move out keeps its sampled position instead.
  size_t keptInPlace = 0;
  std::vector<TableMove> moves;
  if (pairs) moves.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    Sample& s = points[i];
    const Vec2 sampled = s.position, moved = correct(s);
    if (image.contains(moved))
      s.position = moved;
    else if (i < own)
      ++keptInPlace;
    if (pairs) moves.push_back(tableMove(sampled, s.position));
  }
  if (pairs) shortenClosePairs(points, moves, pairs->densityPerImportance, pairs->options, pairs->map);
  return keptInPlace;
}

namespace {

// The rule for the whole of a set of `points` in `image`.
PairRuleRun pairRuleFor(size_t points, Rect image, double magnitude, double rootScale, const ImportanceView& map) {
  return {pairShorteningFor(points, image.width() * image.height()), densityPerImportance(magnitude, rootScale), &map};
}

}  // namespace

CorrectedSet correctEvery(SampleSet set, const CorrectionTable& table, int width, int height,
                          const ImportanceView* map) {
  const Rect image{0, 0, static_cast<double>(width), static_cast<double>(height)};
  Corrector correct(table, set.magnitude, set.rootScale, map);
  CorrectedSet result;
  result.magnitude = set.magnitude;
  result.rootScale = set.rootScale;
  const size_t n = set.samples.size();
  if (map) {
    const PairRuleRun pairs = pairRuleFor(n, image, set.magnitude, set.rootScale, *map);
    result.dropped = correctPoints(set.samples, n, correct, image, &pairs);
  } else {
    result.dropped = correctPoints(set.samples, n, correct, image);
  }
  result.samples = std::move(set.samples);
  return result;
}

// ---------------------------------------------------------------------------
// Exactly N corrected points. The rule (documented in docs/relaxation.md):
// 1. candidates: sampleCount's, ordered as sampleCount admits them (AdmissionKey);
// 2. m := the ratio of the (N+1)-th candidate, the magnitude of the exact-N set
//    of sampleCount; every point is corrected with this m;
// 3. the first N candidates are corrected; one the table would move out of
//    the image keeps its sampled position (inside), so the border keeps its dots.
//
// Steps 2 and 3: the first N are compacted in place, in candidate order, and
// corrected. Without a table the same rule keeps the same points: sampleCount's set.
CorrectedSet sampleCountCorrected(const MaxPyramid& importance, size_t count, const SamplingDomain& domain,
                                  const CorrectionTable* table, unsigned threads) {
  SampleSet set = sampleCandidates(importance, count, domain, threads);
  ExactCountRule rule(set.samples, count, set.magnitude);
  CorrectedSet result;
  result.magnitude = rule.magnitude();
  result.rootScale = set.rootScale;
  keepAdmitted(set.samples, rule, [](Sample&) {});
  if (table != nullptr) {
    const ImportanceView& map = importance.base();
    const Rect image{0, 0, static_cast<double>(map.width), static_cast<double>(map.height)};
    Corrector correct(*table, result.magnitude, set.rootScale, &map);
    const size_t n = set.samples.size();
    const PairRuleRun pairs = pairRuleFor(n, image, result.magnitude, set.rootScale, map);
    result.dropped = correctPoints(set.samples, n, correct, image, &pairs);
  }
  result.samples = std::move(set.samples);
  return result;
}

}  // namespace stipple
