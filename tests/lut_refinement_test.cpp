// The separation refinement of a learnt table (src/methods/lut_refinement.hpp):
// it pushes close pairs apart on its training patches, the result carries over
// to places in the tiling it never saw, it is deterministic, and it stays a
// table of the input's size.
#include "methods/lut_refinement.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/default_correction_table.hpp"
#include "core/metrics.hpp"
#include "methods/lut_learning.hpp"

namespace stipple {
namespace {

SeparationSettings smallSettings() {
  SeparationSettings s;
  s.rounds = 40;
  s.patchesPerBin = 1;
  s.patchPoints = 3000;
  s.target = 0.92;
  s.anchor = 0.002;
  s.rampLevels = 0;
  s.cvtWeight = 0;
  s.floorWeight = 0;
  return s;
}

// Starts from the shipped paper-size table: its Lloyd means leave close pairs.
const CorrectionTable& startTable() { return *shippedCorrectionTable(8); }

// The start table refined by smallSettings(), with its log: made once per process, for
// the training-patch and the fresh-patch tests (the same 40 rounds each would run).
struct LoggedRefinement {
  CorrectionTable table;
  std::vector<SeparationRound> rounds;
};

const LoggedRefinement& smallRefinement() {
  static const LoggedRefinement refinement = [] {
    LoggedRefinement r;
    r.table = refineSeparation(startTable(), smallSettings(), [&](const SeparationRound& round) { r.rounds.push_back(round); });
    return r;
  }();
  return refinement;
}

TEST(LutRefinement, RaisesRhoMinOnItsTrainingPatchesAndLogsEveryRound) {
  const std::vector<SeparationRound>& rounds = smallRefinement().rounds;
  const CorrectionTable& refined = smallRefinement().table;
  ASSERT_EQ(rounds.size(), 41u);  // before each step, and after the last
  EXPECT_EQ(rounds.front().meanChange, 0);
  EXPECT_GT(rounds.back().meanChange, 0);
  EXPECT_LT(rounds.back().penalty, 0.5 * rounds.front().penalty);
  EXPECT_GT(rounds.back().rhoMin, rounds.front().rhoMin + 0.05);
  EXPECT_GT(rounds.back().rhoAvg, rounds.front().rhoAvg);
  EXPECT_EQ(refined.importanceBins, startTable().importanceBins);
  EXPECT_EQ(refined.structuralDigits, startTable().structuralDigits);
  EXPECT_NE(refined.provenance.find("separation-rounds=40"), std::string::npos);
}

NearestNeighbourStats freshPatchRho(const CorrectionTable& table, double positionInLevel, int variant) {
  const Patch patch = constantPatch(6000, positionInLevel, variant);
  const std::vector<Vec2> points = positionsOf(samplePatch(patch, &table).samples);
  return nearestNeighbourRho(points, Rect{0, 0, static_cast<double>(patch.size), static_cast<double>(patch.size)});
}

// Not fitting the training patches: on places in the tiling it never used,
// the smallest ρ rises too (summed over three patches, T spread over the level).
TEST(LutRefinement, RaisesRhoMinOnFreshPatches) {
  const CorrectionTable& refined = smallRefinement().table;
  double before = 0, after = 0;
  for (int j = 0; j < 3; ++j) {
    before += freshPatchRho(startTable(), (j + 0.5) / 3, 6000007 + 13 * j).rhoMin;
    after += freshPatchRho(refined, (j + 0.5) / 3, 6000007 + 13 * j).rhoMin;
  }
  EXPECT_GT(after, before + 0.1) << after / 3 << " vs " << before / 3;
}

TEST(LutRefinement, IsDeterministicWhateverTheThreads) {
  SeparationSettings s = smallSettings();
  s.rounds = 5;
  s.threads = 1;
  const CorrectionTable a = refineSeparation(startTable(), s);
  s.threads = 2;
  const CorrectionTable b = refineSeparation(startTable(), s);
  EXPECT_EQ(formatCorrectionTable(a), formatCorrectionTable(b));
  EXPECT_NE(formatCorrectionTable(a), formatCorrectionTable(startTable()));
}

double freshPatchCvt(const CorrectionTable& table) {
  double sum = 0;
  for (int j = 0; j < 3; ++j) {
    const Patch patch = constantPatch(6000, (j + 0.5) / 3, 6000007 + 13 * j);
    sum += normalisedCvtEnergy(positionsOf(samplePatch(patch, &table).samples), patch.size);
  }
  return sum / 3;
}

// Pushing pairs apart alone opens holes; the CVT term pulls points toward their
// centroids and so lowers the CVT energy on fresh patches, and keeps ρ_min up.
TEST(LutRefinement, CvtTermLowersTheCvtEnergy) {
  SeparationSettings s = smallSettings();
  s.target = 0.95;
  s.rounds = 80;
  s.patchesPerBin = 2;
  const CorrectionTable repelled = refineSeparation(startTable(), s);
  s.cvtWeight = 1;
  const CorrectionTable balanced = refineSeparation(startTable(), s);
  EXPECT_LT(freshPatchCvt(balanced), freshPatchCvt(repelled) - 0.003)
      << freshPatchCvt(balanced) << " vs " << freshPatchCvt(repelled) << ", start " << freshPatchCvt(startTable());
  EXPECT_GT(freshPatchRho(balanced, 0.5, 6000007).rhoMin, freshPatchRho(startTable(), 0.5, 6000007).rhoMin);
}

// Ramps and the floor term are part of the objective (deterministic too).
TEST(LutRefinement, RampsAndFloorChangeTheResult) {
  SeparationSettings s = smallSettings();
  s.rounds = 5;
  const std::string plain = formatCorrectionTable(refineSeparation(startTable(), s));
  s.rampLevels = 2;
  const std::string ramps = formatCorrectionTable(refineSeparation(startTable(), s));
  EXPECT_NE(ramps, plain);
  EXPECT_EQ(ramps, formatCorrectionTable(refineSeparation(startTable(), s)));
  s.floorWeight = 10;
  EXPECT_NE(formatCorrectionTable(refineSeparation(startTable(), s)), ramps);
}

void expectSameEntries(const CorrectionTable& a, const CorrectionTable& b) {
  ASSERT_EQ(a.offsets.size(), b.offsets.size());
  for (size_t i = 0; i < a.offsets.size(); ++i) {
    EXPECT_EQ(a.offsets[i].x, b.offsets[i].x);
    EXPECT_EQ(a.offsets[i].y, b.offsets[i].y);
  }
}

TEST(LutRefinement, NoRoundsOrNoStepLeavesTheEntries) {
  SeparationSettings s = smallSettings();
  s.rounds = 0;
  expectSameEntries(refineSeparation(startTable(), s), startTable());
  s.rounds = 3;
  s.step = 0;
  expectSameEntries(refineSeparation(startTable(), s), startTable());
}

}  // namespace
}  // namespace stipple
