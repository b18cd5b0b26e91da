// The one exact-N selection of the plain and the corrected path (core/exact_count.hpp,
// docs/sampler.md "Exactly N points"): the first N candidates by ratio value / I, ties by
// F-code value, then by candidate order; kept in candidate order.
#include "core/exact_count.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "core/corrected_sampling.hpp"
#include "core/default_correction_table.hpp"

namespace stipple {
namespace {

Sample candidate(uint64_t value, float importance) {
  Sample s;
  s.value = value;
  s.importance = importance;
  return s;
}

std::vector<uint64_t> valuesOf(const std::vector<Sample>& samples) {
  std::vector<uint64_t> v;
  for (const Sample& s : samples) v.push_back(s.value);
  return v;
}

// What the documented rule says, by sorting: the indices of the first `count`
// candidates in (ratio, value, candidate order), returned in candidate order.
std::vector<size_t> firstByRule(const std::vector<Sample>& candidates, size_t count) {
  std::vector<size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return AdmissionKey::of(candidates[a]) < AdmissionKey::of(candidates[b]);
  });
  order.resize(std::min(count, order.size()));
  std::sort(order.begin(), order.end());
  return order;
}

std::vector<Sample> select(std::vector<Sample> candidates, size_t count, double candidateMagnitude, double* magnitude = nullptr) {
  ExactCountRule rule(candidates, count, candidateMagnitude);
  keepAdmitted(candidates, rule);
  if (magnitude) *magnitude = rule.magnitude();
  return candidates;
}

TEST(ExactCount, EqualRatiosAreOrderedByValueWhereverTheyStand) {
  // Ratio 10 for all four; the candidate order is not the value order.
  const std::vector<Sample> c{candidate(40, 4), candidate(10, 1), candidate(30, 3), candidate(20, 2), candidate(5, 1)};
  double m = 0;
  EXPECT_EQ(valuesOf(select(c, 3, 50, &m)), (std::vector<uint64_t>{10, 20, 5}));  // candidate order kept
  EXPECT_EQ(m, 10.0);  // the first rejected (30 / 3)
  EXPECT_EQ(valuesOf(select(c, 1, 50, &m)), (std::vector<uint64_t>{5}));
  EXPECT_EQ(m, 10.0);
}

TEST(ExactCount, PointsEqualInRatioAndValueAreTakenInCandidateOrder) {
  // Never seen in a tiling, but the count stays exact.
  const std::vector<Sample> c{candidate(7, 1), candidate(3, 1), candidate(7, 1), candidate(7, 1), candidate(9, 1)};
  std::vector<Sample> kept = select(c, 3, 10);
  ASSERT_EQ(valuesOf(kept), (std::vector<uint64_t>{7, 3, 7}));
}

TEST(ExactCount, ExactlyNAsTheRuleSaysOnManyTies) {
  std::mt19937 random(12);
  std::uniform_int_distribution<uint64_t> value(1, 400);
  std::uniform_int_distribution<int> level(0, 3);
  std::vector<Sample> c;
  for (int i = 0; i < 5000; ++i) c.push_back(candidate(value(random), std::ldexp(1.0f, -level(random))));  // powers of two: many equal ratios
  for (size_t n : {size_t{0}, size_t{1}, size_t{17}, size_t{1000}, size_t{2500}, size_t{4999}, size_t{5000}, size_t{6000}}) {
    // The magnitude the candidates came from only places the cut: a wrong one
    // (far too high or too low) costs time, never the result.
    for (double candidateMagnitude : {1e4, 1e9, 1.0}) {
      double m = 0;
      const std::vector<Sample> kept = select(c, n, candidateMagnitude, &m);
      std::vector<Sample> expected;
      for (size_t i : firstByRule(c, n)) expected.push_back(c[i]);
      ASSERT_EQ(kept.size(), std::min(n, c.size())) << n;
      for (size_t i = 0; i < kept.size(); ++i) {
        ASSERT_EQ(kept[i].value, expected[i].value) << n << " at " << i;
        ASSERT_EQ(kept[i].importance, expected[i].importance) << n << " at " << i;
      }
      if (n < c.size()) {
        // The magnitude is the ratio of the first rejected: no kept ratio exceeds it.
        for (const Sample& s : kept) EXPECT_LE(AdmissionKey::of(s).ratio, m);
      } else {
        EXPECT_EQ(m, candidateMagnitude);
      }
    }
  }
}

std::vector<float> ripple(int w, int h) {
  std::vector<float> v(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      // Quantised to 8 bits, as most sources are: many equal importances.
      v[static_cast<size_t>(y) * w + x] = std::round(255 * (0.1f + 0.9f * std::pow(std::sin(0.04f * x) * std::cos(0.07f * y), 2.0f))) / 255;
  return v;
}

TEST(ExactCount, SampleCountIsTheRuleAppliedToAnyLargerSet) {
  const std::vector<float> pixels = ripple(240, 160);
  const MaxPyramid pyramid(ImportanceView{pixels.data(), 240, 160, 240});
  const SamplingDomain domain = SamplingDomain::forImage(240, 160);
  // The sets are nested in m, so the first N of a larger set are the first N of any.
  const SampleSet large = sampleByMagnitude(pyramid, magnitudeForCount(pyramid.sum(), 30000, domain), domain);
  for (size_t n : {size_t{1}, size_t{333}, size_t{10000}, size_t{25000}}) {
    const SampleSet set = sampleCount(pyramid, n, domain);
    ASSERT_EQ(set.samples.size(), n);
    std::vector<uint64_t> expected;
    for (size_t i : firstByRule(large.samples, n)) expected.push_back(large.samples[i].value);
    std::vector<uint64_t> got = valuesOf(set.samples);
    std::sort(expected.begin(), expected.end());
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, expected) << n;
  }
}

TEST(ExactCount, PlainAndCorrectedPathsKeepTheSamePoints) {
  const std::vector<float> pixels = ripple(240, 160);
  const MaxPyramid pyramid(ImportanceView{pixels.data(), 240, 160, 240});
  const SamplingDomain domain = SamplingDomain::forImage(240, 160);
  for (unsigned threads : {1u, 2u})
    for (size_t n : {size_t{1}, size_t{4321}, size_t{20000}}) {
      const SampleSet plain = sampleCount(pyramid, n, domain, threads);
      const CorrectedSet none = sampleCountCorrected(pyramid, n, domain, nullptr, threads);
      const CorrectedSet corrected = sampleCountCorrected(pyramid, n, domain, &defaultCorrectionTable(), threads);
      ASSERT_EQ(corrected.samples.size(), n);
      EXPECT_EQ(corrected.magnitude, plain.magnitude);
      EXPECT_EQ(none.magnitude, plain.magnitude);
      // Same points in the same order; without a table, at the same positions too.
      EXPECT_EQ(valuesOf(corrected.samples), valuesOf(plain.samples)) << n;
      ASSERT_EQ(none.samples.size(), n);
      for (size_t i = 0; i < n; ++i) {
        ASSERT_EQ(none.samples[i].value, plain.samples[i].value);
        ASSERT_EQ(none.samples[i].position.x, plain.samples[i].position.x);
        ASSERT_EQ(none.samples[i].position.y, plain.samples[i].position.y);
      }
    }
}

}  // namespace
}  // namespace stipple
