#pragma once
// Blue-noise measures of point sets (docs/quality-metrics.md, "Point sets"):
// normalised nearest-neighbour distances and the radial power spectrum.
#include <cstddef>
#include <vector>

#include "core/geometry.hpp"
#include "core/importance_view.hpp"

namespace stipple {

// Nearest-neighbour distance of a hexagonal lattice of this density.
double hexagonalSpacing(double density);

struct NearestNeighbourStats {
  double rhoMin = 0;      // smallest nearest-neighbour distance / d_hex
  double rhoAvg = 0;      // mean nearest-neighbour distance / d_hex
  size_t measured = 0;    // points far enough from the border to count
};

// ρ against the constant density points / area(domain); points within
// `borderSpacings` · d_hex of the domain border are not measured (they still
// serve as neighbours).
NearestNeighbourStats nearestNeighbourRho(const std::vector<Vec2>& points, Rect domain, double borderSpacings = 3);

// ρ against a local density per point (points per unit area at that point).
NearestNeighbourStats nearestNeighbourRho(const std::vector<Vec2>& points, Rect domain,
                                          const std::vector<double>& localDensity, double borderSpacings = 3);

// Local density of a set that follows an importance map: N · I(p) / ∫I.
std::vector<double> densityFromImportance(const std::vector<Vec2>& points, const ImportanceView& importance);

struct RadialSpectrum {
  std::vector<double> frequency;    // ν = |k| / (√N / 2), ring centres
  std::vector<double> power;        // mean periodogram over the ring
  std::vector<double> anisotropyDb; // 10·log10(variance / mean²) over the ring
  double meanCount = 0;             // N, averaged over the sets
};

// The periodogram P(k) = |Σ exp(−2πi k·x_j)|² / N over integer k with
// 1 ≤ |k| ≤ maxFrequency, averaged over the sets (each in the unit square),
// then averaged over rings of width 1 in |k|.
RadialSpectrum radialSpectrum(const std::vector<std::vector<Vec2>>& unitSquareSets, int maxFrequency);

// The points inside `window` (a square), mapped to the unit square.
std::vector<Vec2> cropToUnitSquare(const std::vector<Vec2>& points, Rect window);

}  // namespace stipple
