#pragma once
// Separation refinement of a learnt correction table: the Lloyd means leave
// systematic close pairs (a class mean cannot serve every neighbour a class
// has), so the entries of the classes in close pairs are adjusted to push those
// pairs apart, on training patches, while staying near their Lloyd means.
// The result is still a plain table: one lookup per point at run time.
#include <functional>
#include <string>

#include "core/correction_table.hpp"
#include "params/param_binding.hpp"

namespace stipple {

// The defaults are the shipped table's recipe (docs/relaxation.md, section 3.1).
struct SeparationSettings {
  int rounds = 600;            // gradient steps
  int patchesPerBin = 8;       // training patches per importance bin, T spread over the bin
  double patchPoints = 8000;   // points in one patch (about)
  // Pairs with ρ below it are pushed apart. Well above the ρ_min wanted (0.70):
  // a soft repulsion of every near pair raises ρ_avg too, where only the
  // closest pairs (0.78) left ρ_avg at the Lloyd means' level.
  double target = 0.95;
  // Pairs below `floor` pay floorWeight · (floor − ρ)² more (0: off; 10 made
  // the steps diverge).
  double floor = 0.8;
  double floorWeight = 2;
  double anchor = 0.002;       // weight of |L − L_start|²: keeps rarely pushed entries at their Lloyd means
  double step = 0.5;           // gradient step (entries move in tile scales)
  // Every other training patch a ramp of importance over this many levels
  // (0: constant patches only). Real images vary; a table tuned on constant
  // patches only made the picture worse (docs/relaxation.md, section 3.1).
  double rampLevels = 2;
  // Weight of Σ |p_i − c_i|² / d_hex² toward the Voronoi centroids c_i (the CVT
  // energy's gradient, which sees holes; ρ does not), c_i refreshed every
  // `centroidInterval` rounds (a Voronoi diagram per patch is the costly part).
  double cvtWeight = 1;
  int centroidInterval = 10;
  int threads = 2;             // patches are independent within a step

  std::string describe() const;  // one line, for the table's provenance
};

// The settings as parameters (`stipple lut refine`'s options; describe()), defaults from the struct.
const std::vector<SettingParam<SeparationSettings>>& separationParams();

// One gradient step, measured on the training patches before the step.
struct SeparationRound {
  int round = 0;
  double penalty = 0;      // mean over points of Σ_pairs max(0, target − ρ)² (+ the CVT term)
  size_t closePairs = 0;   // pairs with ρ < target
  double rhoMin = 0;       // over the patches' interior points (3 spacings from the border)
  double rhoAvg = 0;
  double meanChange = 0;   // mean |L − L_start| over all entries, tile scales
};

// Places in the tiling that neither learning, `stipple lut report` nor the tests use.
inline constexpr int kSeparationVariantBase = 5000011;

// `rounds` gradient steps on Σ_pairs [max(0, target − ρ_ij)² + floorWeight ·
// max(0, floor − ρ_ij)²] + cvtWeight · Σ_i |p_i − c_i|² / d_hex² + anchor ·
// |L − L_start|² (each class's gradient averaged over its points);
// deterministic, whatever `threads`.
CorrectionTable refineSeparation(const CorrectionTable& start, const SeparationSettings& settings,
                                 const std::function<void(const SeparationRound&)>& log = {});

}  // namespace stipple
