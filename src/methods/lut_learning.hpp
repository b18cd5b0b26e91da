#pragma once
// Learning the table of corrective vectors by Lloyd relaxation
// (docs/penrose-sampling.md, section 6, "Building the table").
#include <functional>
#include <string>
#include <vector>

#include "core/correction_table.hpp"
#include "core/max_pyramid.hpp"
#include "core/metrics.hpp"
#include "params/param_binding.hpp"

namespace stipple {

struct LutLearningSettings {
  int importanceBins = 8;       // n_iv
  int structuralDigits = kPaperStructuralDigits;  // 6: the paper's 21 structural indices
  int outerRounds = 4;          // low-pass passes over the whole table
  int innerRounds = 4;          // sample -> relax -> update rounds per i_v and outer round
  int lloydIterations = 30;     // Lloyd steps per relaxation
  int patchesPerBin = 2;        // patches per round, at T spread over the bin
  double patchPoints = 8000;    // points in one patch (about)
  double fixedBorder = 2.5;     // border band held fixed, in hexagonal spacings
  double smoothing = 0.25;      // low-pass along i_v: weights (s, 1 − 2s, s)
  int threads = 2;              // bins are independent within an outer round

  std::string describe() const;  // one line, for the table's provenance
};

// The settings as parameters (`stipple lut build`'s options; describe()), defaults from the struct.
const std::vector<SettingParam<LutLearningSettings>>& lutLearningParams();

// One sample -> relax -> update round of one importance bin.
struct LearningRound {
  int outer = 0, bin = 0, inner = 0;
  double meanUpdate = 0;     // mean |ΔLUT| over the structural indices (tile scales), point-weighted
  double meanResidual = 0;   // mean |relaxed − corrected| / s_k over interior points, before the update
  size_t points = 0;         // interior points measured
};

// A constant-importance patch of the tiling whose threshold T sits at a
// chosen place inside its level: the unit of learning and of the tests.
struct Patch {
  int size = 0;                  // the patch is [0, size)²
  SamplingDomain domain;         // where it sits in the fixed tiling
  double threshold = 0;          // T = m · I, with I = 1
  std::vector<float> pixels;     // size² ones
};

// A patch of about `points` points with T at `positionInLevel` ∈ [0, 1) of its level
// (i_v = ⌊n · positionInLevel⌋); `variant` picks a different place in the tiling.
Patch constantPatch(double points, double positionInLevel, int variant);

// The patch's points, corrected by `table` (none when nullptr), inside the patch.
struct PatchSamples {
  std::vector<Sample> samples;    // as sampled; positions corrected
  double rootScale = 0;
};
PatchSamples samplePatch(const Patch& patch, const CorrectionTable* table);

// Lloyd-relaxed positions of a patch's points with its border band held fixed,
// and which points lie deep enough inside to be measured.
struct RelaxedPatch {
  std::vector<Vec2> relaxed;
  std::vector<uint8_t> interior;
};
RelaxedPatch relaxPatch(const Patch& patch, const std::vector<Sample>& samples, const LutLearningSettings& settings);

// Convergence reports, in a deterministic order (bin by bin after each outer round).
struct LearningLog {
  std::function<void(const LearningRound&)> round;
  // Mean |ΔLUT| over all entries during one outer round, smoothing included.
  std::function<void(int outer, double meanChange)> outerRound;
};

// The whole procedure, from a zero table.
CorrectionTable learnCorrectionTable(const LutLearningSettings& settings, const LearningLog& log = {});

// The low-pass filter along i_v, ends mirrored.
CorrectionTable smoothAlongImportance(const CorrectionTable& table, double smoothing);

// ---------------------------------------------------------------------------
// Measures of a table's effect (tests and `stipple lut report`)

// How far the points of a fresh patch are from their Lloyd-relaxed positions:
// mean |relaxed − sampled| / s_k over interior points. The table's purpose is
// to make this small (the test of the frames).
double meanDistanceToRelaxed(const Patch& patch, const CorrectionTable* table, const LutLearningSettings& settings);

// ρ of exactly `count` points on a constant size x size image, corrected by
// `table` (none when nullptr), border points excluded.
struct ConstantImportanceQuality {
  NearestNeighbourStats rho;
  size_t dropped = 0;
  std::vector<Vec2> points;
};
ConstantImportanceQuality measureConstantImportance(int size, size_t count, const CorrectionTable* table);

// The CVT energy Σ ∫_cell |x − p_i|² dA of points in the square [0, size)²,
// made dimensionless (× N / area²) and divided by the hexagonal lattice's
// 5 / (18√3): 1 for the lattice, larger for holes and clusters alike. ρ only
// sees close pairs; this sees the holes too.
double normalisedCvtEnergy(const std::vector<Vec2>& points, int size);

// Radial spectrum of a constant-importance set, averaged over a 3 x 3 grid of
// square crops away from the border, up to ν = 3.
RadialSpectrum constantImportanceSpectrum(const std::vector<Vec2>& points, int size);

}  // namespace stipple
