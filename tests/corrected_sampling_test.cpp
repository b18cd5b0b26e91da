#include "core/corrected_sampling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/default_correction_table.hpp"
#include "pipeline/importance_source.hpp"

namespace stipple {
namespace {

// A set's outcome: the positions and how many points the table left in place.
struct Outcome {
  std::vector<Sample> samples;
  std::vector<uint8_t> shares;  // of the table's move each point kept, in 255ths
  size_t dropped = 0;
};

// Every point of `count` candidates' exact set corrected and its close pairs shortened,
// with the whole set at once (`bands` null) or band by band.
Outcome correctedSet(const ImportanceView& map, size_t count, const RuleBands* bands) {
  const MaxPyramid pyramid(map);
  SampleSet set = sampleByMagnitude(
      pyramid, magnitudeForCount(pyramid.sum(), static_cast<double>(count), SamplingDomain::forImage(map.width, map.height)),
      SamplingDomain::forImage(map.width, map.height));
  const Rect image{0, 0, static_cast<double>(map.width), static_cast<double>(map.height)};
  Corrector correct(defaultCorrectionTable(), set.magnitude, set.rootScale, &map);
  const PairRuleRun rule{pairShorteningFor(set.samples.size(), image.width() * image.height()),
                         densityPerImportance(set.magnitude, set.rootScale), &map};
  Outcome outcome;
  RuleBands oneBand;  // taller than any image: correctPoints over the whole set
  oneBand.halosPerBand = 1 << 20;
  outcome.dropped = correctInBands(set.samples, correct, image, rule, bands ? *bands : oneBand, &outcome.shares);
  outcome.samples = std::move(set.samples);
  return outcome;
}

size_t differing(const Outcome& a, const Outcome& b) {
  EXPECT_EQ(a.samples.size(), b.samples.size());
  size_t differ = 0;
  EXPECT_EQ(a.shares.size(), a.samples.size());
  EXPECT_EQ(b.shares.size(), b.samples.size());
  for (size_t i = 0; i < std::min(a.samples.size(), b.samples.size()); ++i)
    differ += a.samples[i].position.x != b.samples[i].position.x || a.samples[i].position.y != b.samples[i].position.y ||
              (i < a.shares.size() && i < b.shares.size() && a.shares[i] != b.shares[i]);
  return differ;
}

// Bands as tall as their halo (the rule's reach, about 19 mean spacings: 50 to
// 60 rows here), so that a band's points see those of three bands: with the halo the outcome is the whole set's to the bit;
// without it, pairs cut by a band's edge come out otherwise.
void expectBandsGiveTheWholeSetsOutcome(const ImportanceView& map, size_t count) {
  const Outcome whole = correctedSet(map, count, nullptr);
  ASSERT_GT(whole.samples.size(), count / 2);
  RuleBands small;
  small.halosPerBand = 1;
  const Outcome banded = correctedSet(map, count, &small);
  EXPECT_EQ(differing(whole, banded), 0u);
  EXPECT_EQ(banded.dropped, whole.dropped);
  small.halo = 0;
  EXPECT_GT(differing(whole, correctedSet(map, count, &small)), 0u) << "the bands should cut close pairs";
  RuleBands two;
  two.halosPerBand = 2;
  EXPECT_EQ(differing(whole, correctedSet(map, count, &two)), 0u);
}

TEST(CorrectedSampling, BandsGiveTheWholeSetsOutcomeOnAPhoto) {
  const ImportanceMap map = loadImportance(std::string(STIPPLE_SOURCE_DIR) + "/samples/camera.png", {}).front();
  expectBandsGiveTheWholeSetsOutcome(map.view(), 30000);
}

// Dark and light steps across and down the map: the table's moves and the rule's
// spacings change at every step, some of them at a band's edge.
TEST(CorrectedSampling, BandsGiveTheWholeSetsOutcomeOnSteps) {
  const int width = 300, height = 420;
  std::vector<float> pixels(static_cast<size_t>(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      pixels[static_cast<size_t>(y) * width + x] = ((x / 40 + y / 35) % 2) ? 0.9f : 0.08f;
  expectBandsGiveTheWholeSetsOutcome(ImportanceView{pixels.data(), width, height, width}, 20000);
}

}  // namespace
}  // namespace stipple
