#include "methods/lut_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/metrics.hpp"
#include "core/parallel_for.hpp"
#include "core/tiling.hpp"
#include "methods/lloyd.hpp"
#include "methods/lut_learning.hpp"

namespace stipple {

const std::vector<SettingParam<SeparationSettings>>& separationParams() {
  using S = SeparationSettings;
  const S d;
  static const std::vector<SettingParam<S>> table{
      {integerParam("rounds", "Gradient steps", d.rounds, 0, 100000), &S::rounds},
      {integerParam("patches", "Training patches per bin", d.patchesPerBin, 1, 64), &S::patchesPerBin},
      {numberParam("patch-points", "Points per patch (about)", d.patchPoints, 200, 1e6), &S::patchPoints},
      {numberParam("target", "Pairs with rho below this are pushed apart", d.target, 0.1, 1.2), &S::target},
      {numberParam("floor", "Pairs with rho below this pay --floor-weight times more", d.floor, 0.1, 1.2), &S::floor},
      {numberParam("floor-weight", "Extra weight of the pairs below --floor", d.floorWeight, 0, 1e6), &S::floorWeight},
      {numberParam("anchor", "Weight keeping entries near the input's", d.anchor, 0, 1e6), &S::anchor},
      {numberParam("step", "Gradient step", d.step, 0, 100), &S::step},
      {numberParam("ramp-levels", "Every other training patch a ramp over this many levels (0: none)", d.rampLevels, 0,
                   4),
       &S::rampLevels},
      {numberParam("cvt", "Weight pulling points toward their Voronoi centroids (closes holes)", d.cvtWeight, 0, 1e6),
       &S::cvtWeight},
      {integerParam("centroid-interval", "Rounds between Voronoi centroid refreshes", d.centroidInterval, 1, 100000),
       &S::centroidInterval},
      {integerParam("threads", "Threads (the result does not depend on it)", d.threads, 1, 64), &S::threads, false},
  };
  return table;
}

std::string SeparationSettings::describe() const { return describeSettings(*this, separationParams(), "separation-"); }

namespace {

// A point of a training patch as the table sees it: its corrected position is
// raw + L.x · du + L.y · dv with L = offsets[entry] (du, dv: the frame's axes
// times s_k, so the position is linear in the entry).
struct TrainingPoint {
  Vec2 raw, du, dv;
  size_t entry = 0;
  double spacing = 0;  // d_hex of the local density at the raw position
};

struct TrainingPatch {
  std::vector<TrainingPoint> points;
  std::vector<double> density;   // local density per point, for ρ
  std::vector<uint8_t> interior; // far enough from the border for its Voronoi cell to be right
  std::vector<float> pixels;     // the importance, the density of the Voronoi cells' moments
  bool constant = true;
  double size = 0;
  double largestSpacing = 0;
  std::vector<Vec2> centroids;   // of the Voronoi cells, refreshed every few rounds
};

// Points nearer the patch border than this many spacings have no neighbours
// on one side: their cells, and so their centroids, are not those of the tiling.
constexpr double kCentroidBorder = 2.5;

// Importance falling by φ^(−2·levels) across the patch along `angle`: there
// neighbours sit in different bins and levels, as on real images, where a
// table tuned on constant patches alone made worse pictures (docs/relaxation.md).
Patch rampPatch(double points, double positionInLevel, int variant, double levels, double angle) {
  Patch patch = constantPatch(points, positionInLevel, variant);
  const Vec2 along{std::cos(angle), std::sin(angle)};
  const double half = 0.5 * patch.size, reach = half * (std::abs(along.x) + std::abs(along.y));
  for (int y = 0; y < patch.size; ++y)
    for (int x = 0; x < patch.size; ++x) {
      const double t = (dot(Vec2{x + 0.5 - half, y + 0.5 - half}, along) + reach) / (2 * reach);
      patch.pixels[static_cast<size_t>(y) * static_cast<size_t>(patch.size) + static_cast<size_t>(x)] =
          static_cast<float>(std::pow(kPhi, -2 * levels * t));
    }
  return patch;
}

TrainingPatch trainingPatch(const Patch& patch, const CorrectionTable& table) {
  const PatchSamples sampled = samplePatch(patch, nullptr);
  TrainingPatch out;
  out.size = patch.size;
  const std::vector<Vec2> raw = positionsOf(sampled.samples);
  out.density = densityFromImportance(raw, ImportanceView{patch.pixels.data(), patch.size, patch.size, patch.size});
  out.pixels = patch.pixels;
  out.constant = std::all_of(patch.pixels.begin(), patch.pixels.end(), [&](float v) { return v == patch.pixels[0]; });
  for (size_t i = 0; i < raw.size(); ++i) {
    const Sample& s = sampled.samples[i];
    const LocalFrame frame = localFrame(s, patch.threshold, sampled.rootScale);
    // The same lookup as correctedPosition (and Corrector, which a test ties to it).
    const int iv = importanceIndexAtLevel(frame.threshold, frame.level, table.importanceBins);
    const double spacing = hexagonalSpacing(out.density[i]);
    out.largestSpacing = std::max(out.largestSpacing, spacing);
    const double border = std::min({s.position.x, s.position.y, out.size - s.position.x, out.size - s.position.y});
    out.interior.push_back(border >= kCentroidBorder * spacing);
    out.points.push_back({s.position, frame.scale * direction(frame.dir), frame.scale * direction(frame.dir + 5),
                          table.indexOf(iv, structuralClass(s, frame, table.structuralDigits)), spacing});
  }
  return out;
}

// Per bin, T spread over the bin; every other patch a ramp (when rampLevels > 0)
// in a direction turned by the golden angle each time.
std::vector<TrainingPatch> trainingPatches(const CorrectionTable& table, const SeparationSettings& settings) {
  std::vector<TrainingPatch> patches;
  const int perBin = settings.patchesPerBin, bins = table.importanceBins;
  for (int bin = 0; bin < bins; ++bin)
    for (int j = 0; j < perBin; ++j) {
      const double position = (bin + (j + 0.5) / perBin) / bins;
      const int variant = kSeparationVariantBase + bin * perBin + j;
      const bool ramp = settings.rampLevels > 0 && j % 2 == 1;
      const double angle = 2.399963229728653 * (bin * perBin + j);
      patches.push_back(trainingPatch(ramp ? rampPatch(settings.patchPoints, position, variant, settings.rampLevels, angle)
                                           : constantPatch(settings.patchPoints, position, variant),
                                      table));
    }
  return patches;
}

std::vector<Vec2> correctedPositions(const TrainingPatch& patch, const CorrectionTable& table) {
  std::vector<Vec2> out;
  out.reserve(patch.points.size());
  for (const TrainingPoint& p : patch.points) {
    const Vec2 o = table.offsets[p.entry];
    out.push_back(p.raw + o.x * p.du + o.y * p.dv);
  }
  return out;
}

// Pairs closer than `radius`, each once (i < j), from a bucket grid of that cell size.
template <class Visit>
void forEachClosePair(const std::vector<Vec2>& points, double extent, double radius, Visit visit) {
  const int cells = std::max(1, static_cast<int>(std::ceil(extent / radius)));
  auto cellOf = [&](double x) { return std::clamp(static_cast<int>(std::floor(x / radius)), 0, cells - 1); };
  std::vector<std::vector<size_t>> grid(static_cast<size_t>(cells) * static_cast<size_t>(cells));
  for (size_t i = 0; i < points.size(); ++i)
    grid[static_cast<size_t>(cellOf(points[i].y) * cells + cellOf(points[i].x))].push_back(i);
  for (size_t i = 0; i < points.size(); ++i) {
    const int cx = cellOf(points[i].x), cy = cellOf(points[i].y);
    for (int y = std::max(0, cy - 1); y <= std::min(cells - 1, cy + 1); ++y)
      for (int x = std::max(0, cx - 1); x <= std::min(cells - 1, cx + 1); ++x)
        for (size_t j : grid[static_cast<size_t>(y * cells + x)]) {
          if (j <= i) continue;
          const Vec2 d = points[i] - points[j];
          if (dot(d, d) < radius * radius) visit(i, j, d);
        }
  }
}

// The centroids of the Voronoi cells of the corrected points (one Lloyd step):
// the CVT energy's gradient is 2 m_i (p_i − c_i), so pulling a point toward its
// centroid closes holes that pushing pairs apart would open.
void refreshCentroids(TrainingPatch& patch, const CorrectionTable& table) {
  patch.centroids = correctedPositions(patch, table);
  // A corrected border point may leave the patch; its centroid is not used (not
  // interior), but the diagram needs every point inside.
  const double inside = std::nextafter(patch.size, 0.0);
  for (Vec2& p : patch.centroids) p = {std::clamp(p.x, 0.0, inside), std::clamp(p.y, 0.0, inside)};
  const ImportanceView density{patch.pixels.data(), static_cast<int>(patch.size), static_cast<int>(patch.size),
                               static_cast<std::ptrdiff_t>(patch.size)};
  const LloydRelaxation lloyd = patch.constant ? LloydRelaxation(Rect{0, 0, patch.size, patch.size}) : LloydRelaxation(density);
  lloyd.step(patch.centroids);
}

// One patch's share of the objective and of its gradient with respect to the entries.
struct PatchGradient {
  std::vector<Vec2> gradient;  // per table entry
  double penalty = 0;
  size_t closePairs = 0;
  NearestNeighbourStats rho;
};

PatchGradient patchGradient(const TrainingPatch& patch, const CorrectionTable& table, const SeparationSettings& settings) {
  const double target = settings.target;
  PatchGradient out;
  out.gradient.assign(table.offsets.size(), Vec2{});
  const std::vector<Vec2> positions = correctedPositions(patch, table);
  // Adds weight · (−∂/∂p_i) along `along`, taken back to point i's entry through du, dv.
  auto addGradient = [&](size_t i, Vec2 along, double weight) {
    const TrainingPoint& p = patch.points[i];
    Vec2& g = out.gradient[p.entry];
    g = g + Vec2{-weight * dot(along, p.du), -weight * dot(along, p.dv)};
  };
  forEachClosePair(positions, patch.size, target * patch.largestSpacing, [&](size_t i, size_t j, Vec2 d) {
    const double spacing = 0.5 * (patch.points[i].spacing + patch.points[j].spacing);
    const double distance = std::max(length(d), 1e-9 * spacing);
    const double rho = distance / spacing;
    const double shortfall = target - rho;
    if (shortfall <= 0) return;
    // The steep floor term: the closest pairs, which ρ_min counts, weigh more.
    const double belowFloor = std::max(0.0, settings.floor - rho);
    out.penalty += shortfall * shortfall + settings.floorWeight * belowFloor * belowFloor;
    ++out.closePairs;
    // d/dp_i of (target − ρ)² with ρ = |p_i − p_j| / d_hex: −2 (target − ρ) / d_hex along p_i − p_j.
    const Vec2 unit = (1 / distance) * d;
    const double weight = 2 * (shortfall + settings.floorWeight * belowFloor) / spacing;
    addGradient(i, unit, weight);
    addGradient(j, -1 * unit, weight);
  });
  // μ |p_i − c_i|² / d_hex² toward the (fixed, refreshed) centroids.
  for (size_t i = 0; settings.cvtWeight > 0 && i < positions.size(); ++i) {
    if (!patch.interior[i]) continue;
    const double spacing = patch.points[i].spacing;
    const Vec2 away = positions[i] - patch.centroids[i];
    out.penalty += settings.cvtWeight * dot(away, away) / (spacing * spacing);
    addGradient(i, away, -2 * settings.cvtWeight / (spacing * spacing));
  }
  out.rho = nearestNeighbourRho(positions, Rect{0, 0, patch.size, patch.size}, patch.density);
  return out;
}

// Every patch's gradient, in parallel; the slots keep the patch order, so the
// sum (and the result) does not depend on the thread count.
std::vector<PatchGradient> allGradients(std::vector<TrainingPatch>& patches, const CorrectionTable& table,
                                        const SeparationSettings& settings, bool refresh) {
  std::vector<PatchGradient> out(patches.size());
  parallelFor(patches.size(), static_cast<unsigned>(std::max(1, settings.threads)), [&](size_t k) {
    if (refresh) refreshCentroids(patches[k], table);
    out[k] = patchGradient(patches[k], table, settings);
  });
  return out;
}

std::vector<double> pointsPerEntry(const std::vector<TrainingPatch>& patches, size_t entries) {
  std::vector<double> count(entries, 0);
  for (const TrainingPatch& patch : patches)
    for (const TrainingPoint& p : patch.points) ++count[p.entry];
  return count;
}

double meanChange(const CorrectionTable& a, const CorrectionTable& b) {
  double sum = 0;
  for (size_t i = 0; i < a.offsets.size(); ++i) sum += length(a.offsets[i] - b.offsets[i]);
  return a.offsets.empty() ? 0 : sum / static_cast<double>(a.offsets.size());
}

SeparationRound summarise(int round, const std::vector<PatchGradient>& gradients, size_t points) {
  SeparationRound r;
  r.round = round;
  r.rhoMin = 1e9;
  size_t measured = 0;
  for (const PatchGradient& g : gradients) {
    r.penalty += g.penalty;
    r.closePairs += g.closePairs;
    r.rhoMin = std::min(r.rhoMin, g.rho.rhoMin);
    r.rhoAvg += g.rho.rhoAvg * static_cast<double>(g.rho.measured);
    measured += g.rho.measured;
  }
  r.penalty /= static_cast<double>(std::max<size_t>(points, 1));
  r.rhoAvg /= static_cast<double>(std::max<size_t>(measured, 1));
  return r;
}

// One gradient step on every entry that training points use.
void applyStep(const std::vector<PatchGradient>& gradients, const std::vector<double>& count,
               const CorrectionTable& start, const SeparationSettings& settings, CorrectionTable& table) {
  for (size_t e = 0; e < table.offsets.size(); ++e) {
    if (count[e] == 0) continue;  // a class no training point has: nothing to learn from
    Vec2 g{};
    for (const PatchGradient& pg : gradients) g = g + pg.gradient[e];
    // Averaged over the class's points, so a rare class moves as a common one would.
    const Vec2 step = (1 / count[e]) * g + 2 * settings.anchor * (table.offsets[e] - start.offsets[e]);
    table.offsets[e] = table.offsets[e] - settings.step * step;
  }
}

}  // namespace

CorrectionTable refineSeparation(const CorrectionTable& start, const SeparationSettings& settings,
                                 const std::function<void(const SeparationRound&)>& log) {
  std::vector<TrainingPatch> patches = trainingPatches(start, settings);
  const std::vector<double> count = pointsPerEntry(patches, start.offsets.size());
  size_t points = 0;
  for (double c : count) points += static_cast<size_t>(c);
  CorrectionTable table = start;
  for (int round = 0; round <= settings.rounds; ++round) {
    const bool refresh = settings.cvtWeight > 0 && round % settings.centroidInterval == 0;
    const std::vector<PatchGradient> gradients = allGradients(patches, table, settings, refresh);
    SeparationRound report = summarise(round, gradients, points);
    report.meanChange = meanChange(table, start);
    if (log) log(report);
    if (round == settings.rounds) break;  // the last pass only measures
    applyStep(gradients, count, start, settings, table);
  }
  table.provenance = start.provenance + "; refined for separation: " + settings.describe();
  return table;
}

}  // namespace stipple
