#include "methods/lut_learning.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "core/metrics.hpp"
#include "core/parallel_for.hpp"
#include "core/tiling.hpp"
#include "methods/lloyd.hpp"

namespace stipple {

const std::vector<SettingParam<LutLearningSettings>>& lutLearningParams() {
  using S = LutLearningSettings;
  const S d;
  static const std::vector<SettingParam<S>> table{
      {integerParam("iv-bins", "Importance index bins n_iv", d.importanceBins, 1, 256), &S::importanceBins},
      {choiceParam("structural-digits", "F-code digits of the structural index (6: the paper's 21 values)",
                   {"2", "4", "6", "8", "10", "12", "14", "16"}, std::to_string(d.structuralDigits)),
       &S::structuralDigits},
      {integerParam("outer-rounds", "Low-pass passes over the table", d.outerRounds, 1, 100), &S::outerRounds},
      {integerParam("inner-rounds", "Sample-relax-update rounds per bin and pass", d.innerRounds, 1, 100),
       &S::innerRounds},
      {integerParam("lloyd-iterations", "Lloyd steps per relaxation", d.lloydIterations, 1, 10000), &S::lloydIterations},
      {integerParam("patches", "Patches per bin and round", d.patchesPerBin, 1, 64), &S::patchesPerBin},
      {numberParam("patch-points", "Points per patch (about)", d.patchPoints, 200, 1e6), &S::patchPoints},
      {numberParam("fixed-border", "Border band held fixed, in point spacings", d.fixedBorder, 0.5, 20), &S::fixedBorder},
      {numberParam("smoothing", "Low-pass weight of each neighbouring bin", d.smoothing, 0, 0.5), &S::smoothing},
      {integerParam("threads", "Threads (bins learn in parallel; the result does not depend on it)", d.threads, 1, 64),
       &S::threads, false},
  };
  return table;
}

std::string LutLearningSettings::describe() const { return describeSettings(*this, lutLearningParams()); }

// ---------------------------------------------------------------------------
// Patches

namespace {

constexpr int kPatchPixels = 256;
// The patch is a window of a tiling four times its size, so that different
// variants see different parts of it.
constexpr double kTilingToPatch = 4;

double thresholdAt(int level, double positionInLevel) {
  // Inverse of frac(log_{φ²}(1 + √5·T)) of section 6.
  return (std::pow(kPhi * kPhi, level + positionInLevel) - 1) / std::sqrt(5.0);
}

double levelCoordinate(double threshold) { return std::log1p(std::sqrt(5.0) * threshold) / (2 * std::log(kPhi)); }

// A deterministic, well-spread sequence in [0, 1)² (the R2 sequence).
Vec2 spreadPoint(int index) {
  const double a1 = 0.7548776662466927, a2 = 0.5698402909980532;
  return {std::fmod(0.5 + a1 * (index + 1), 1.0), std::fmod(0.5 + a2 * (index + 1), 1.0)};
}

}  // namespace

Patch constantPatch(double points, double positionInLevel, int variant) {
  Patch patch;
  patch.size = kPatchPixels;
  const double reference = kTilingToPatch * kPatchPixels;
  const Vec2 corner = (reference - kPatchPixels) * spreadPoint(variant);
  patch.domain = {reference, corner};
  const double area = static_cast<double>(kPatchPixels) * kPatchPixels;
  const double wanted = magnitudeForCount(area, points, patch.domain);
  // The level whose T at this position is nearest to the wanted one, in log scale.
  const int level = static_cast<int>(std::lround(levelCoordinate(wanted) - positionInLevel));
  patch.threshold = thresholdAt(level, positionInLevel);
  patch.pixels.assign(static_cast<size_t>(kPatchPixels) * kPatchPixels, 1.0f);
  return patch;
}

PatchSamples samplePatch(const Patch& patch, const CorrectionTable* table) {
  const MaxPyramid pyramid(ImportanceView{patch.pixels.data(), patch.size, patch.size, patch.size});
  SampleSet set = sampleByMagnitude(pyramid, patch.threshold, patch.domain);
  PatchSamples out;
  out.rootScale = set.rootScale;
  const Rect inside{0, 0, static_cast<double>(patch.size), static_cast<double>(patch.size)};
  const CorrectionTable none;
  Corrector correct(table ? *table : none, patch.threshold, set.rootScale);
  for (Sample& s : set.samples) {
    if (table) s.position = correct(s);
    if (inside.contains(s.position)) out.samples.push_back(s);
  }
  return out;
}

namespace {

double distanceToBorder(Vec2 p, double size) { return std::min({p.x, p.y, size - p.x, size - p.y}); }

}  // namespace

RelaxedPatch relaxPatch(const Patch& patch, const std::vector<Sample>& samples, const LutLearningSettings& settings) {
  const double size = patch.size;
  const double spacing = hexagonalSpacing(static_cast<double>(samples.size()) / (size * size));
  RelaxedPatch out;
  out.relaxed = positionsOf(samples);
  std::vector<uint8_t> fixed(samples.size());
  out.interior.resize(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    const double border = distanceToBorder(samples[i].position, size);
    // Section 6, step 2: the patch is finite, so its border points are held fixed;
    // the points next to them feel the fixed ones and are not measured either.
    fixed[i] = border < settings.fixedBorder * spacing;
    out.interior[i] = border >= (settings.fixedBorder + 1) * spacing;
  }
  LloydRelaxation(Rect{0, 0, size, size}).relax(out.relaxed, settings.lloydIterations, fixed);
  return out;
}

// ---------------------------------------------------------------------------
// Learning

namespace {

// Per structural index: the sum of displacements in the local frame / s_k.
// Per structural class of the table, and per paper class (6 digits), which
// longer classes fall back on when they have few points.
struct ClassMeans {
  explicit ClassMeans(int classes) : sum(static_cast<size_t>(classes)), count(static_cast<size_t>(classes)) {}
  std::vector<Vec2> sum;
  std::vector<size_t> count;
  std::array<Vec2, kStructuralIndices> paperSum{};
  std::array<size_t, kStructuralIndices> paperCount{};
  double residual = 0;
  size_t points = 0;

  void add(int structure, int paperStructure, Vec2 displacementInFrame) {
    sum[static_cast<size_t>(structure)] = sum[static_cast<size_t>(structure)] + displacementInFrame;
    ++count[static_cast<size_t>(structure)];
    paperSum[static_cast<size_t>(paperStructure)] = paperSum[static_cast<size_t>(paperStructure)] + displacementInFrame;
    ++paperCount[static_cast<size_t>(paperStructure)];
    residual += length(displacementInFrame);
    ++points;
  }

  Vec2 paperMean(int paperStructure) const {
    const size_t n = paperCount[static_cast<size_t>(paperStructure)];
    return n ? (1.0 / static_cast<double>(n)) * paperSum[static_cast<size_t>(paperStructure)] : Vec2{};
  }

  // The class mean, shrunk toward its paper class's mean by kPriorPoints
  // pseudo-points: a class seen a few times gets mostly the coarser, better
  // estimated mean instead of noise (rare classes made isolated close pairs).
  Vec2 shrunkMean(int structure, int digits) const {
    static constexpr double kPriorPoints = 16;
    const Vec2 prior = paperMean(coarserStructuralClass(structure, digits, kPaperStructuralDigits));
    const double n = static_cast<double>(count[static_cast<size_t>(structure)]);
    return (1 / (n + kPriorPoints)) * (sum[static_cast<size_t>(structure)] + kPriorPoints * prior);
  }
};

// Section 6, step 3: (relaxed − sampled) in the frame (u(d_k), u(d_k + 5)), divided by s_k.
void accumulatePatch(const Patch& patch, const CorrectionTable& table, const LutLearningSettings& settings,
                     ClassMeans& means) {
  const PatchSamples sampled = samplePatch(patch, &table);
  const RelaxedPatch relaxed = relaxPatch(patch, sampled.samples, settings);
  for (size_t i = 0; i < sampled.samples.size(); ++i) {
    if (!relaxed.interior[i]) continue;
    const LocalFrame frame = localFrame(sampled.samples[i], patch.threshold, sampled.rootScale);
    const Vec2 d = relaxed.relaxed[i] - sampled.samples[i].position;
    means.add(structuralClass(sampled.samples[i], frame, table.structuralDigits), frame.structure, (1 / frame.scale) * Vec2{dot(d, direction(frame.dir)), dot(d, direction(frame.dir + 5))});
  }
}

// Too few points make a noisy mean; such a paper class keeps its entry for this round.
constexpr size_t kFewestPointsPerClass = 8;

// Steps 1–4 for one bin and one round; updates the bin's row of `table`.
LearningRound learnBinRound(int bin, int round, const LutLearningSettings& settings, CorrectionTable& table) {
  ClassMeans means(table.structuralClasses());
  const int patches = settings.patchesPerBin;
  for (int j = 0; j < patches; ++j) {
    // T spread over the bin, and a fresh place in the tiling every round.
    const double position = (bin + (j + 0.5) / patches) / settings.importanceBins;
    accumulatePatch(constantPatch(settings.patchPoints, position, (bin * 7919 + round) * patches + j), table, settings,
                    means);
  }
  LearningRound report;
  report.bin = bin;
  report.points = means.points;
  report.meanResidual = means.points ? means.residual / static_cast<double>(means.points) : 0;
  const int digits = table.structuralDigits;
  for (int is = 0; is < table.structuralClasses(); ++is) {
    const int paper = coarserStructuralClass(is, digits, kPaperStructuralDigits);
    if (means.paperCount[static_cast<size_t>(paper)] < kFewestPointsPerClass) continue;
    const Vec2 update = digits == kPaperStructuralDigits ? means.paperMean(is) : means.shrunkMean(is, digits);
    Vec2& entry = table.offsets[table.indexOf(bin, is)];
    entry = entry + update;  // step 4
    report.meanUpdate += length(update) * static_cast<double>(means.count[static_cast<size_t>(is)]);
  }
  if (means.points) report.meanUpdate /= static_cast<double>(means.points);
  return report;
}

double meanChange(const CorrectionTable& a, const CorrectionTable& b) {
  double sum = 0;
  for (size_t i = 0; i < a.offsets.size(); ++i) sum += length(a.offsets[i] - b.offsets[i]);
  return a.offsets.empty() ? 0 : sum / static_cast<double>(a.offsets.size());
}

// Every bin's inner rounds; bins are independent (a patch of constant T only
// reads its own bin's row), so they run in parallel, each on its own copy.
std::vector<std::vector<LearningRound>> learnAllBins(int outer, const LutLearningSettings& settings,
                                                     CorrectionTable& table) {
  const int bins = settings.importanceBins;
  std::vector<std::vector<LearningRound>> reports(static_cast<size_t>(bins));
  std::vector<CorrectionTable> copies(static_cast<size_t>(bins), table);
  parallelFor(static_cast<size_t>(bins), static_cast<unsigned>(std::max(1, settings.threads)), [&](size_t task) {
    const int bin = static_cast<int>(task);
    for (int inner = 0; inner < settings.innerRounds; ++inner) {
      LearningRound r = learnBinRound(bin, outer * settings.innerRounds + inner, settings, copies[task]);
      r.outer = outer;
      r.inner = inner;
      reports[task].push_back(r);
    }
  });
  for (int bin = 0; bin < bins; ++bin)
    for (int is = 0; is < table.structuralClasses(); ++is) {
      const size_t k = table.indexOf(bin, is);
      table.offsets[k] = copies[static_cast<size_t>(bin)].offsets[k];
    }
  return reports;
}

}  // namespace

CorrectionTable smoothAlongImportance(const CorrectionTable& table, double smoothing) {
  CorrectionTable out = table;
  const int n = table.importanceBins;
  if (n < 3) return out;
  for (int iv = 0; iv < n; ++iv) {
    const int below = iv == 0 ? 1 : iv - 1, above = iv == n - 1 ? n - 2 : iv + 1;
    for (int is = 0; is < table.structuralClasses(); ++is)
      out.offsets[table.indexOf(iv, is)] =
          smoothing * table.at(below, is) + (1 - 2 * smoothing) * table.at(iv, is) + smoothing * table.at(above, is);
  }
  return out;
}

CorrectionTable learnCorrectionTable(const LutLearningSettings& settings, const LearningLog& log) {
  CorrectionTable table;
  table.importanceBins = settings.importanceBins;
  table.structuralDigits = settings.structuralDigits;
  table.offsets.assign(static_cast<size_t>(settings.importanceBins) * static_cast<size_t>(table.structuralClasses()), Vec2{});
  for (int outer = 0; outer < settings.outerRounds; ++outer) {
    const CorrectionTable before = table;
    const auto reports = learnAllBins(outer, settings, table);
    // Section 6: "Then low-pass filter the table along i_v, and repeat the whole process".
    table = smoothAlongImportance(table, settings.smoothing);
    if (log.round)
      for (const auto& bin : reports)
        for (const LearningRound& r : bin) log.round(r);
    if (log.outerRound) log.outerRound(outer, meanChange(before, table));
  }
  table.provenance = "learnt by Lloyd relaxation (docs/penrose-sampling.md, section 6): " + settings.describe();
  return table;
}

// ---------------------------------------------------------------------------
// Measures of a table's effect (tests and `stipple lut report`)

double meanDistanceToRelaxed(const Patch& patch, const CorrectionTable* table, const LutLearningSettings& settings) {
  const PatchSamples sampled = samplePatch(patch, table);
  const RelaxedPatch relaxed = relaxPatch(patch, sampled.samples, settings);
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < sampled.samples.size(); ++i) {
    if (!relaxed.interior[i]) continue;
    const LocalFrame frame = localFrame(sampled.samples[i], patch.threshold, sampled.rootScale);
    sum += length(relaxed.relaxed[i] - sampled.samples[i].position) / frame.scale;
    ++n;
  }
  return n ? sum / static_cast<double>(n) : 0;
}

ConstantImportanceQuality measureConstantImportance(int size, size_t count, const CorrectionTable* table) {
  const std::vector<float> grey(static_cast<size_t>(size) * size, 0.5f);
  const MaxPyramid pyramid(ImportanceView{grey.data(), size, size, size});
  const CorrectedSet set = sampleCountCorrected(pyramid, count, SamplingDomain::forImage(size, size), table);
  ConstantImportanceQuality q;
  q.dropped = set.dropped;
  q.points = positionsOf(set.samples);
  q.rho = nearestNeighbourRho(q.points, Rect{0, 0, static_cast<double>(size), static_cast<double>(size)});
  return q;
}

double normalisedCvtEnergy(const std::vector<Vec2>& points, int size) {
  const double area = static_cast<double>(size) * size;
  // The regular hexagon's second moment about its centre is 5 / (18√3) · area².
  const double hexagonal = 5 / (18 * std::sqrt(3.0));
  const double energy = LloydRelaxation(Rect{0, 0, static_cast<double>(size), static_cast<double>(size)}).energy(points);
  return energy * static_cast<double>(points.size()) / (area * area) / hexagonal;
}

RadialSpectrum constantImportanceSpectrum(const std::vector<Vec2>& points, int size) {
  const double margin = 0.025 * size, crop = (size - 2 * margin) / 3;
  std::vector<std::vector<Vec2>> crops;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const double x0 = margin + i * crop, y0 = margin + j * crop;
      crops.push_back(cropToUnitSquare(points, Rect{x0, y0, x0 + crop, y0 + crop}));
    }
  const double perCrop = static_cast<double>(points.size()) * crop * crop / (static_cast<double>(size) * size);
  return radialSpectrum(crops, static_cast<int>(std::ceil(3 * std::sqrt(perCrop) / 2)));
}

}  // namespace stipple
