#pragma once
// Exactly N points out of a candidate set: the one selection rule of the plain
// (sampleCount) and the corrected (sampleCountCorrected) path (docs/sampler.md,
// "Exactly N points").
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/max_pyramid.hpp"
#include "core/sampler.hpp"

namespace stipple {

// The order in which points join the set as the magnitude grows: a point is
// in the set of magnitude m iff value < m·I, that is iff its ratio value / I
// is below m. Equal ratios are ordered by F-code value, so the order does not
// depend on the traversal; points equal in both (none seen) by candidate order.
struct AdmissionKey {
  double ratio = 0;
  uint64_t value = 0;

  static AdmissionKey of(const Sample& s) { return {static_cast<double>(s.value) / s.importance, s.value}; }
  bool operator<(const AdmissionKey& o) const { return ratio < o.ratio || (ratio == o.ratio && value < o.value); }
  bool operator==(const AdmissionKey& o) const = default;
};

// The candidates for `count` points: every point of a magnitude a little above
// the expected one, raised and sampled again until the set holds more than
// `count` points or the map gives no more (the depth limit, or 64 passes).
SampleSet sampleCandidates(const MaxPyramid& importance, size_t count, const SamplingDomain& domain,
                           unsigned threads = 1);

// For choosing the `count` smallest ratios value / I among `candidates` points
// of magnitude m: a ratio below which a candidate is all but surely among them
// (sets are nested in m and grow about linearly with it, so the count-th ratio
// lies near m · count / candidates). Callers check that at most `count` fall
// below it, and select among all otherwise; it only saves work.
double surelyAdmittedRatio(size_t candidates, size_t count, double magnitude);

// Which candidates are the first `count` in admission order. admits() is asked
// once per candidate, in candidate order (it counts the ties it lets in).
class ExactCountRule {
 public:
  ExactCountRule(const std::vector<Sample>& candidates, size_t count, double candidateMagnitude);

  // The magnitude of the selected set: the ratio of the first rejected
  // candidate (the candidates' magnitude when all are admitted).
  double magnitude() const { return magnitude_; }

  bool admits(const Sample& s) {
    if (admitsAll_) return true;
    const AdmissionKey key = AdmissionKey::of(s);  // the same division as the constructor's: the same double
    if (key.ratio < cut_ || key < firstRejected_) return true;
    return key == firstRejected_ && tiesToAdmit_ > 0 && tiesToAdmit_-- > 0;
  }

 private:
  bool admitsAll_ = false;
  double magnitude_ = 0;
  double cut_ = 0;  // below it every candidate is admitted without a comparison of keys
  AdmissionKey firstRejected_;
  size_t tiesToAdmit_ = 0;
};

// Keeps the admitted candidates, in their order, in place.
inline void keepAdmitted(std::vector<Sample>& candidates, ExactCountRule& rule) {
  size_t kept = 0;
  for (const Sample& candidate : candidates)
    if (rule.admits(candidate)) candidates[kept++] = candidate;
  candidates.resize(kept);
}

}  // namespace stipple
