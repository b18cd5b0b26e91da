#include "core/exact_count.hpp"

#include <algorithm>
#include <cmath>

#include "core/fresh_memory.hpp"
#include "core/tiling.hpp"

namespace stipple {

SampleSet sampleCandidates(const MaxPyramid& importance, size_t count, const SamplingDomain& domain,
                           unsigned threads) {
  const double integral = importance.sum();
  if (count == 0 || !(integral > 0)) {
    SampleSet empty;
    empty.rootScale = rootTile(domain.referenceSize).scale;
    return empty;
  }
  // A little more than the expected magnitude, so one pass nearly always suffices.
  const double margin = 1.03 + 4 / std::sqrt(static_cast<double>(count));
  double magnitude = magnitudeForCount(integral, static_cast<double>(count), domain) * margin;
  SampleSet set;
  int passes = 0;
  for (;;) {
    set = SampleSet{};  // a pass that gave too few is freed before the next samples
    set = sampleByMagnitude(importance, magnitude, domain, threads);
    ++passes;
    if (set.samples.size() > count || set.stats.depthLimitReached || passes >= 64) break;
    const double have = static_cast<double>(std::max<size_t>(set.samples.size(), 1));
    magnitude *= std::clamp(1.2 * static_cast<double>(count + 1) / have, 1.5, 1e6);
  }
  set.stats.passes = passes;
  return set;
}

double surelyAdmittedRatio(size_t candidates, size_t count, double magnitude) {
  if (candidates == 0 || count == 0) return 0;
  const double n = static_cast<double>(count);
  // 4 standard deviations of a Poisson count below the expected place, and 1 %.
  return std::max(0.0, magnitude * n / static_cast<double>(candidates) * (1 - 0.01 - 4 / std::sqrt(n)));
}

// Two passes over the candidates and no array of all keys: the candidates do
// not fit in cache, so a pass over them costs more than the arithmetic. Only
// the few keys above a cut compete for the last places.
ExactCountRule::ExactCountRule(const std::vector<Sample>& candidates, size_t count, double candidateMagnitude) {
  if (candidates.size() <= count) {
    admitsAll_ = true;
    magnitude_ = candidateMagnitude;
    return;
  }
  std::vector<AdmissionKey> contenders;
  size_t surelyAdmitted = 0;
  auto collectAbove = [&](double cut) {
    cut_ = cut;
    surelyAdmitted = 0;
    contenders.clear();
    reserveFresh(contenders, candidates.size() - count + count / 16 + 16);
    for (const Sample& s : candidates) {
      const AdmissionKey key = AdmissionKey::of(s);
      if (key.ratio < cut)
        ++surelyAdmitted;
      else
        contenders.push_back(key);
    }
  };
  collectAbove(surelyAdmittedRatio(candidates.size(), count, candidateMagnitude));
  if (surelyAdmitted > count) collectAbove(0);  // the cut was too high: every candidate contends
  // The (count+1)-th key of all is the (count - surelyAdmitted + 1)-th of the contenders.
  const auto place = contenders.begin() + static_cast<std::ptrdiff_t>(count - surelyAdmitted);
  std::nth_element(contenders.begin(), place, contenders.end());
  firstRejected_ = *place;
  magnitude_ = firstRejected_.ratio;
  const size_t below = surelyAdmitted + static_cast<size_t>(std::count_if(
                                            contenders.begin(), place, [&](const AdmissionKey& k) { return k < firstRejected_; }));
  tiesToAdmit_ = count - below;
}

}  // namespace stipple
