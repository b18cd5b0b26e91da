#pragma once
// Blue-noise measures of point sets (docs/quality-metrics.md, "Point sets"):
// normalised nearest-neighbour distances and the radial power spectrum.
#include <array>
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

// Whether the border keeps its share of points: the points within `bandWidth`
// of each edge of `domain` (top, bottom, left, right: least y, greatest y,
// least x, greatest x) over the count the set's mean density puts in that band.
// 1 where a border band is as dense as the whole; corners count in two bands.
std::array<double, 4> edgeBandDensity(const std::vector<Vec2>& points, Rect domain, double bandWidth);

// Local density of a set that follows an importance map: N · I(p) / ∫I.
std::vector<double> densityFromImportance(const std::vector<Vec2>& points, const ImportanceView& importance);

// "Close pairs where the density changes" (docs/quality-metrics.md): a point's
// local ρ is its nearest-neighbour distance over d_hex at the density the
// blurred importance asks for there, N · I_σ(p) / ∫I_σ. Reported over the
// `steepShare` of points where |∇I_σ| is largest and over the `flatShare`
// where it is smallest. I_σ is the importance blurred with a Gaussian of
// σ = blurSpacings · d_hex(N / area) pixels (at least 0.5 px): about one mean
// spacing, so a point beside a step is measured against the density of its
// neighbourhood and not of its pixel alone. ∇I_σ: central differences of I_σ
// at the point's pixel. Points within borderSpacings local spacings of the
// map's border are not measured (they still serve as neighbours).
struct ClosePairOptions {
  double closeRho = 0.5;
  double steepShare = 0.10;
  double flatShare = 0.50;
  double blurSpacings = 1.0;
  double borderSpacings = 3;
};

struct ClosePairStats {
  double steepFraction = 0;  // of the steep group, the share with local ρ < closeRho
  size_t steepCount = 0;     // points in the steep group
  size_t steepClose = 0;     // of them, with local ρ < closeRho
  double flatFraction = 0;
  size_t flatCount = 0;
  size_t flatClose = 0;
  double blurSigma = 0;      // σ used, in pixels
};

ClosePairStats closePairsWhereDensityChanges(const std::vector<Vec2>& points, const ImportanceView& importance,
                                             const ClosePairOptions& options = {});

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
