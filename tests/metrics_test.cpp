// Blue-noise measures on point sets whose values are known
// (docs/quality-metrics.md, "Point sets").
#include "core/metrics.hpp"

#include <gtest/gtest.h>

#include <random>

#include "test_support.hpp"

namespace stipple {
namespace {
using testing::whiteNoise;

// A hexagonal lattice of spacing a filling the rectangle.
std::vector<Vec2> hexagonalLattice(Rect r, double a) {
  std::vector<Vec2> points;
  const double rowStep = a * std::sqrt(3.0) / 2;
  int row = 0;
  for (double y = r.y0 + 0.1 * a; y < r.y1; y += rowStep, ++row)
    for (double x = r.x0 + 0.1 * a + (row % 2) * a / 2; x < r.x1; x += a) points.push_back({x, y});
  return points;
}


TEST(Metrics, EdgeBandDensityCountsEachBorderBandAgainstTheMean) {
  // One point at every pixel centre of 100 x 80: a band of width 1 holds
  // exactly one row or column, so each edge gets its share.
  std::vector<Vec2> grid;
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 100; ++x) grid.push_back({x + 0.5, y + 0.5});
  const Rect domain{0, 0, 100, 80};
  for (const double d : edgeBandDensity(grid, domain, 1)) EXPECT_NEAR(d, 1, 1e-12);
  for (const double d : edgeBandDensity(grid, domain, 0.4)) EXPECT_EQ(d, 0);  // no row that close
  // Without its top row the top band is empty, and the rest a little denser
  // than the (now lower) mean.
  std::vector<Vec2> noTopRow(grid.begin() + 100, grid.end());
  const auto d = edgeBandDensity(noTopRow, domain, 1);
  EXPECT_EQ(d[0], 0);
  EXPECT_NEAR(d[1], 80.0 / 79, 1e-12);
  EXPECT_NEAR(d[2], 1, 1e-12);  // 79 of its 80 points, as the mean
}

TEST(Metrics, HexagonalSpacingMatchesTheLatticeDensity) {
  // One point per hexagon of area (√3/2)·a².
  const double a = 2.5;
  EXPECT_NEAR(hexagonalSpacing(1 / (std::sqrt(3.0) / 2 * a * a)), a, 1e-12);
}

TEST(Metrics, HexagonalLatticeHasRhoOne) {
  const double a = 3;
  const Rect domain{0, 0, 300, 300};
  const std::vector<Vec2> lattice = hexagonalLattice(domain, a);
  // The density of the lattice itself, not of the domain (the lattice leaves partial rows).
  const std::vector<double> density(lattice.size(), 1 / (std::sqrt(3.0) / 2 * a * a));
  const NearestNeighbourStats s = nearestNeighbourRho(lattice, domain, density);
  EXPECT_NEAR(s.rhoMin, 1, 1e-9);
  EXPECT_NEAR(s.rhoAvg, 1, 1e-9);
  EXPECT_GT(s.measured, lattice.size() / 2);
  EXPECT_LT(s.measured, lattice.size());  // the border is excluded
}

TEST(Metrics, WhiteNoiseMatchesPoisson) {
  // Poisson process: mean nearest distance 1 / (2√λ), so ρ_avg = 1 / (2√λ d_hex) ≈ 0.465;
  // the minimum over many points is close to 0.
  const Rect domain{0, 0, 1000, 1000};
  const NearestNeighbourStats s = nearestNeighbourRho(whiteNoise(40000, domain, 7), domain);
  const double expected = 0.5 / (hexagonalSpacing(40000 / 1e6) * std::sqrt(40000 / 1e6));
  EXPECT_NEAR(expected, 0.4653, 1e-3);
  EXPECT_NEAR(s.rhoAvg, expected, 0.01);
  EXPECT_LT(s.rhoMin, 0.05);
}

TEST(Metrics, LocalDensityFollowsImportance) {
  // Left half twice as important as the right: the density is N·I/∫I.
  std::vector<float> pixels(100 * 100);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) pixels[static_cast<size_t>(y) * 100 + x] = x < 50 ? 2.0f : 1.0f;
  const ImportanceView view{pixels.data(), 100, 100, 100};
  const std::vector<double> d = densityFromImportance({{10, 10}, {80, 10}, {150, 10}}, view);
  EXPECT_NEAR(d[0], 3 * 2 / 15000.0, 1e-12);
  EXPECT_NEAR(d[1], 3 * 1 / 15000.0, 1e-12);
  EXPECT_EQ(d[2], 0);
}

TEST(Metrics, WhiteNoiseSpectrumIsFlatAndIsotropic) {
  std::vector<std::vector<Vec2>> sets;
  for (unsigned seed = 0; seed < 8; ++seed) sets.push_back(whiteNoise(1000, {0, 0, 1, 1}, seed + 100));
  const RadialSpectrum s = radialSpectrum(sets, 40);
  ASSERT_EQ(s.power.size(), 40u);
  double mean = 0;
  for (size_t r = 4; r < s.power.size(); ++r) mean += s.power[r] / static_cast<double>(s.power.size() - 4);
  EXPECT_NEAR(mean, 1, 0.05);
  // The periodogram of white noise is exponentially distributed (variance = mean²):
  // averaged over 8 sets its anisotropy is about 10·log10(1/8) = −9 dB.
  double anisotropy = 0;
  for (size_t r = 10; r < s.power.size(); ++r) anisotropy += s.anisotropyDb[r] / static_cast<double>(s.power.size() - 10);
  EXPECT_NEAR(anisotropy, -9.03, 1.0);
  EXPECT_NEAR(s.frequency[0], 1 / (std::sqrt(1000.0) / 2), 1e-12);
}

TEST(Metrics, LatticeSpectrumHasPeaksAndNoLowPower) {
  // A square lattice of 20 x 20 points: power N at multiples of 20 on the axes, zero between.
  std::vector<Vec2> grid;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) grid.push_back({(x + 0.5) / 20, (y + 0.5) / 20});
  const RadialSpectrum s = radialSpectrum({grid}, 30);
  for (int r = 1; r < 19; ++r) EXPECT_LT(s.power[static_cast<size_t>(r - 1)], 1e-9) << r;
  EXPECT_GT(s.power[19], 10);  // ring 20 holds the four lattice peaks of power 400
  EXPECT_GT(s.anisotropyDb[19], 10);
}

// A map of width x height whose value is f(x) at pixel column x.
struct ColumnMap {
  std::vector<float> pixels;
  int width, height;
  template <class F>
  ColumnMap(int w, int h, F f) : pixels(static_cast<size_t>(w) * h), width(w), height(h) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) pixels[static_cast<size_t>(y) * w + x] = static_cast<float>(f(x));
  }
  ImportanceView view() const { return {pixels.data(), width, height, width}; }
};

// Moves the lattice point nearest to `near` to index `slot` and plants a second
// point `offset` away from it at index slot + 1 (the front indices win the ties
// of equal steepness, so the pair is sure to be in its group).
void plantPair(std::vector<Vec2>& points, Vec2 near, Vec2 offset, size_t slot) {
  size_t nearest = 0;
  for (size_t i = 1; i < points.size(); ++i)
    if (length(points[i] - near) < length(points[nearest] - near)) nearest = i;
  std::swap(points[slot], points[nearest]);
  points.push_back(points[slot] + offset);
  std::swap(points[slot + 1], points.back());
}

TEST(Metrics, ClosePairsFindAPairPlantedAtAStepAndNoneInALattice) {
  // A hexagonal lattice on a step from 1 to 1.3: every local ρ is sqrt(I / mean I) ≈ 0.93 or 1.06.
  const double a = 4;
  const ColumnMap map(160, 160, [](int x) { return x < 80 ? 1.0 : 1.3; });
  const std::vector<Vec2> points = hexagonalLattice({0, 0, 160, 160}, a);
  const ClosePairStats clean = closePairsWhereDensityChanges(points, map.view());
  EXPECT_NEAR(clean.blurSigma, hexagonalSpacing(static_cast<double>(points.size()) / (160.0 * 160.0)), 1e-12);
  EXPECT_NEAR(clean.blurSigma, a, 0.1);
  EXPECT_EQ(clean.steepClose, 0u);
  EXPECT_EQ(clean.flatClose, 0u);
  EXPECT_GT(clean.steepCount, 100u);
  EXPECT_NEAR(static_cast<double>(clean.steepCount), clean.flatCount / 5.0, 1.0);  // 10 % against 50 %

  auto withPairNear = [&](Vec2 near) {
    std::vector<Vec2> planted = points;
    plantPair(planted, near, {a / 4, 0}, 0);
    return closePairsWhereDensityChanges(planted, map.view());
  };
  // One pair a quarter spacing apart on the step: both of its points count, in the steep group only.
  const ClosePairStats s = withPairNear({80, 80});
  EXPECT_EQ(s.steepClose, 2u);
  EXPECT_EQ(s.flatClose, 0u);
  EXPECT_DOUBLE_EQ(s.steepFraction, 2.0 / static_cast<double>(s.steepCount));
  // The same pair where the map is flat counts in the flat half only.
  const ClosePairStats f = withPairNear({30, 80});
  EXPECT_EQ(f.steepClose, 0u);
  EXPECT_EQ(f.flatClose, 2u);
  EXPECT_DOUBLE_EQ(f.flatFraction, 2.0 / static_cast<double>(f.flatCount));
}

TEST(Metrics, ClosePairsOfWhiteNoiseMatchPoisson) {
  // Poisson points that follow I(x) = (0.2 + x / 200)²: P(ρ < 1/2) = 1 − exp(−λπ(d_hex/2)²)
  // = 1 − exp(−π / (2√3)) ≈ 0.596 wherever the density is locally constant.
  const ColumnMap map(200, 200, [](int x) { return (0.2 + x / 200.0) * (0.2 + x / 200.0); });
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec2> points;
  while (points.size() < 20000) {
    const Vec2 p{200 * u(rng), 200 * u(rng)};
    if (u(rng) * 1.44 < map.pixels[static_cast<size_t>(p.x)]) points.push_back(p);
  }
  const ClosePairStats s = closePairsWhereDensityChanges(points, map.view());
  const double expected = 1 - std::exp(-kPi / (2 * std::sqrt(3.0)));
  EXPECT_NEAR(expected, 0.596, 1e-3);
  EXPECT_GT(s.steepCount, 1500u);
  EXPECT_NEAR(s.steepFraction, expected, 0.04);
  EXPECT_NEAR(s.flatFraction, expected, 0.04);
}

TEST(Metrics, CropMapsToUnitSquare) {
  const std::vector<Vec2> c = cropToUnitSquare({{5, 5}, {15, 7.5}, {25, 5}}, {10, 5, 20, 15});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_DOUBLE_EQ(c[0].x, 0.5);
  EXPECT_DOUBLE_EQ(c[0].y, 0.25);
}

}  // namespace
}  // namespace stipple
