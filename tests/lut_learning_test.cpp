// Learning the correction table (docs/penrose-sampling.md, section 6): the
// patches, the low-pass filter, determinism, and that the learnt tables move
// points toward their Lloyd-relaxed positions, which fails if the frames are wrong.
#include "methods/lut_learning.hpp"

#include <gtest/gtest.h>

#include "core/default_correction_table.hpp"
#include "test_support.hpp"

namespace stipple {
namespace {
using testing::whiteNoise;

TEST(LutLearning, PatchSitsInItsBinWithAboutTheAskedPoints) {
  for (int bins : {8, 21})
    for (int b = 0; b < bins; ++b) {
      const Patch patch = constantPatch(5000, (b + 0.5) / bins, b);
      EXPECT_EQ(importanceIndex(patch.threshold, bins), b);
      const PatchSamples s = samplePatch(patch, nullptr);
      // T is chosen inside a level nearest to the asked count: within a factor φ.
      EXPECT_GT(s.samples.size(), 5000 / kPhi * 0.95);
      EXPECT_LT(s.samples.size(), 5000 * kPhi * 1.05);
    }
}

TEST(LutLearning, SmoothingKeepsLinearTablesAndSpreadsImpulses) {
  CorrectionTable linear;
  linear.importanceBins = 5;
  for (int iv = 0; iv < 5; ++iv)
    for (int is = 0; is < linear.structuralClasses(); ++is) linear.offsets.push_back({0.1 * iv, -0.05 * is});
  const CorrectionTable smoothed = smoothAlongImportance(linear, 0.25);
  for (int iv = 1; iv < 4; ++iv)
    for (int is = 0; is < linear.structuralClasses(); ++is) {
      EXPECT_NEAR(smoothed.at(iv, is).x, linear.at(iv, is).x, 1e-12);
      EXPECT_NEAR(smoothed.at(iv, is).y, linear.at(iv, is).y, 1e-12);
    }
  CorrectionTable impulse = linear;
  for (Vec2& o : impulse.offsets) o = {0, 0};
  impulse.offsets[impulse.indexOf(2, 3)] = {1, 0};
  const CorrectionTable spread = smoothAlongImportance(impulse, 0.25);
  EXPECT_NEAR(spread.at(2, 3).x, 0.5, 1e-12);
  EXPECT_NEAR(spread.at(1, 3).x, 0.25, 1e-12);
  EXPECT_NEAR(spread.at(3, 3).x, 0.25, 1e-12);
  EXPECT_EQ(spread.at(2, 4).x, 0);
}

LutLearningSettings tinySettings() {
  LutLearningSettings s;
  s.importanceBins = 3;
  s.outerRounds = 2;
  s.innerRounds = 2;
  s.lloydIterations = 12;
  s.patchesPerBin = 1;
  s.patchPoints = 2500;
  return s;
}

// The table tinySettings() learns on one thread: made once per process, for the
// determinism test (against two threads) and the tiny run's benefit.
const CorrectionTable& tinyLearntOnOneThread() {
  static const CorrectionTable table = [] {
    LutLearningSettings s = tinySettings();
    s.threads = 1;
    return learnCorrectionTable(s);
  }();
  return table;
}

TEST(LutLearning, LearningIsDeterministicAndLogsEveryRound) {
  LutLearningSettings s = tinySettings();
  int rounds = 0, outers = 0;
  LearningLog log;
  log.round = [&](const LearningRound& r) {
    ++rounds;
    EXPECT_GT(r.points, 500u);
    EXPECT_GT(r.meanResidual, 0);
  };
  log.outerRound = [&](int, double change) {
    ++outers;
    EXPECT_GT(change, 0);
  };
  s.threads = 2;
  const CorrectionTable a = learnCorrectionTable(s, log);
  EXPECT_EQ(rounds, 3 * 2 * 2);
  EXPECT_EQ(outers, 2);
  EXPECT_EQ(formatCorrectionTable(a), formatCorrectionTable(tinyLearntOnOneThread()));
  EXPECT_NE(a.provenance.find("iv-bins=3"), std::string::npos);
}

// Mean distance to the Lloyd-relaxed positions over fresh patches (places in
// the tiling that learning never visits), T spread over the level.
double freshPatchDistance(const CorrectionTable* table, int patches = 3) {
  const LutLearningSettings settings;
  double sum = 0;
  for (int j = 0; j < patches; ++j)
    sum += meanDistanceToRelaxed(constantPatch(6000, (j + 0.5) / patches, 2000003 + 17 * j), table, settings);
  return sum / patches;
}

// The table's purpose, and the test of the frames: on fresh patches, the shipped
// table cuts the mean distance between sampled and Lloyd-relaxed positions by at least 40 %.
TEST(LutLearning, ShippedTableBringsPointsTowardLloyd) {
  const double without = freshPatchDistance(nullptr);
  for (int bins : {8, 21}) {
    const double with = freshPatchDistance(shippedCorrectionTable(bins));
    EXPECT_LT(with, 0.6 * without) << bins << ": " << with << " vs " << without;
  }
}

// Read in a frame turned by 90° (u(d+5), −u(d)) or mirrored, the same offsets must do worse.
TEST(LutLearning, WrongFramesDoWorse) {
  const CorrectionTable& table = *shippedCorrectionTable(8);
  CorrectionTable turned = table, mirrored = table;
  for (Vec2& o : turned.offsets) o = {-o.y, o.x};
  for (Vec2& o : mirrored.offsets) o = {o.x, -o.y};
  const double right = freshPatchDistance(&table, 2);
  EXPECT_LT(right, 0.8 * freshPatchDistance(&turned, 2));
  EXPECT_LT(right, 0.8 * freshPatchDistance(&mirrored, 2));
}

TEST(LutLearning, EvenATinyLearningRunHelps) {
  const CorrectionTable& learnt = tinyLearntOnOneThread();
  const LutLearningSettings settings;
  const Patch fresh = constantPatch(2500, 0.5, 3000017);
  EXPECT_LT(meanDistanceToRelaxed(fresh, &learnt, settings), 0.9 * meanDistanceToRelaxed(fresh, nullptr, settings));
}

// 1 for a hexagonal lattice (the border's clipped cells aside), about 2 for
// white noise (a Poisson cell's mean second moment is 1/(πλ²), 1.98 times the hexagon's).
TEST(LutLearning, CvtEnergyIsOneForTheHexagonalLatticeAndTwoForWhiteNoise) {
  const int size = 400;
  const double spacing = 4;
  std::vector<Vec2> lattice;
  for (int row = 0; (row + 0.5) * spacing * std::sqrt(3.0) / 2 < size; ++row)
    for (int col = 0; (col + 0.25 + 0.5 * (row % 2)) * spacing < size; ++col)
      lattice.push_back({(col + 0.25 + 0.5 * (row % 2)) * spacing, (row + 0.5) * spacing * std::sqrt(3.0) / 2});
  EXPECT_NEAR(normalisedCvtEnergy(lattice, size), 1.0, 0.03);
  EXPECT_NEAR(normalisedCvtEnergy(whiteNoise(lattice.size(), Rect{0, 0, static_cast<double>(size), static_cast<double>(size)}, 7), size), 1.98, 0.1);
}

}  // namespace
}  // namespace stipple
