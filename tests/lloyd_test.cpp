// Lloyd relaxation: cells, moments, monotone energy, known fixed points
// (src/methods/lloyd.hpp).
#include "methods/lloyd.hpp"

#include <gtest/gtest.h>

#include <random>

#include "test_support.hpp"

namespace stipple {
namespace {
using testing::whiteNoise;


bool insideConvex(const Polygon& poly, Vec2 p) {
  double orientation = 0;
  for (size_t i = 0; i < poly.size(); ++i) orientation += cross(poly[i], poly[(i + 1) % poly.size()]);
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2 edge = poly[(i + 1) % poly.size()] - poly[i];
    // Absolute tolerance: cv::Subdiv2D works in float and leaves near-repeated vertices.
    if (cross(edge, p - poly[i]) * (orientation > 0 ? 1 : -1) < -1e-4) return false;
  }
  return true;
}

TEST(Lloyd, PolygonMomentsOfAUnitSquare) {
  const CellMoments m = polygonMoments({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_NEAR(m.mass, 1, 1e-15);
  EXPECT_NEAR(m.centroid().x, 0.5, 1e-15);
  EXPECT_NEAR(m.centroid().y, 0.5, 1e-15);
  EXPECT_NEAR(m.energyAbout({0.5, 0.5}), 1.0 / 6, 1e-15);  // ∫(x−½)²+(y−½)² over the square
  // Orientation does not matter.
  EXPECT_NEAR(polygonMoments({{0, 1}, {1, 1}, {1, 0}, {0, 0}}).mass, 1, 1e-15);
}

TEST(Lloyd, CellsPartitionTheDomainAndContainTheirPoints) {
  const Rect domain{10, 20, 110, 70};
  const std::vector<Vec2> points = whiteNoise(2000, domain, 1);
  const LloydRelaxation lloyd(domain);
  const std::vector<Polygon> cells = lloyd.cells(points);
  double area = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    area += polygonMoments(cells[i]).mass;
    EXPECT_TRUE(insideConvex(cells[i], points[i])) << i;
    for (const Vec2& v : cells[i]) {
      EXPECT_GE(v.x, domain.x0 - 1e-9);
      EXPECT_LE(v.y, domain.y1 + 1e-9);
    }
  }
  EXPECT_NEAR(area, domain.width() * domain.height(), 1e-3);
}

TEST(Lloyd, EveryCellIsNearerToItsPointThanToAnyOther) {
  const Rect domain{0, 0, 50, 50};
  const std::vector<Vec2> points = whiteNoise(300, domain, 2);
  const std::vector<Polygon> cells = LloydRelaxation(domain).cells(points);
  for (size_t i = 0; i < points.size(); ++i)
    for (const Vec2& v : cells[i]) {
      const double own = length(v - points[i]);
      for (const Vec2& q : points) EXPECT_GE(length(v - q), own - 1e-3);  // float precision of Subdiv2D
    }
}

TEST(Lloyd, EnergyDecreasesAndMovementShrinks) {
  const Rect domain{0, 0, 100, 100};
  std::vector<Vec2> points = whiteNoise(1500, domain, 3);
  const std::vector<LloydIteration> steps = LloydRelaxation(domain).relax(points, 20);
  for (size_t i = 1; i < steps.size(); ++i) EXPECT_LE(steps[i].energy, steps[i - 1].energy * (1 + 1e-9)) << i;
  EXPECT_LT(steps.back().meanMovement, 0.2 * steps.front().meanMovement);
}

TEST(Lloyd, ConvergesToTheSquareGrid) {
  // 9 points in the unit square, near a 3 x 3 grid: the CVT is the grid of cell centres.
  std::vector<Vec2> points;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> jitter(-0.08, 0.08);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) points.push_back({(x + 0.5) / 3 + jitter(rng), (y + 0.5) / 3 + jitter(rng)});
  LloydRelaxation(Rect{0, 0, 1, 1}).relax(points, 200);
  for (int i = 0; i < 9; ++i) {
    // The grid is a degenerate Delaunay configuration with a slow mode: 3e-3 after 200 steps
    // from a start 0.08 off.
    EXPECT_NEAR(points[static_cast<size_t>(i)].x, (i % 3 + 0.5) / 3, 3e-3) << i;
    EXPECT_NEAR(points[static_cast<size_t>(i)].y, (i / 3 + 0.5) / 3, 3e-3) << i;
  }
}

TEST(Lloyd, TwoPointsSplitARectangle) {
  std::vector<Vec2> points{{0.3, 0.2}, {1.1, 0.9}};
  LloydRelaxation(Rect{0, 0, 2, 1}).relax(points, 100);
  EXPECT_NEAR(points[0].x, 0.5, 1e-6);
  EXPECT_NEAR(points[0].y, 0.5, 1e-6);
  EXPECT_NEAR(points[1].x, 1.5, 1e-6);
  EXPECT_NEAR(points[1].y, 0.5, 1e-6);
}

TEST(Lloyd, FixedPointsStay) {
  const Rect domain{0, 0, 40, 40};
  std::vector<Vec2> points = whiteNoise(200, domain, 5);
  const std::vector<Vec2> before = points;
  std::vector<uint8_t> fixed(points.size(), 0);
  for (size_t i = 0; i < fixed.size(); i += 3) fixed[i] = 1;
  const LloydIteration it = LloydRelaxation(domain).step(points, fixed);
  size_t moved = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (fixed[i]) {
      EXPECT_EQ(points[i].x, before[i].x);
      EXPECT_EQ(points[i].y, before[i].y);
    }
    moved += length(points[i] - before[i]) > 0;
  }
  EXPECT_GT(moved, 100u);
  EXPECT_GT(it.meanMovement, 0);
}

TEST(Lloyd, WeightedCentroidIsExact) {
  // One point owns the whole 10 x 10 map; left half density 3, right half 1:
  // centroid x = (150 · 2.5 + 50 · 7.5) / 200 = 3.75.
  std::vector<float> pixels(100);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) pixels[static_cast<size_t>(y) * 10 + x] = x < 5 ? 3.0f : 1.0f;
  const LloydRelaxation lloyd(ImportanceView{pixels.data(), 10, 10, 10});
  std::vector<Vec2> points{{8.3, 1.2}};
  lloyd.step(points);
  EXPECT_NEAR(points[0].x, 3.75, 1e-12);
  EXPECT_NEAR(points[0].y, 5, 1e-12);
  // A slanted triangle under constant density 1 matches its exact polygon moments.
  const Polygon triangle{{1.3, 0.2}, {8.9, 3.7}, {2.2, 9.6}};
  std::vector<float> ones(100, 1.0f);
  const CellMoments w = LloydRelaxation(ImportanceView{ones.data(), 10, 10, 10}).moments(triangle);
  const CellMoments exact = polygonMoments(triangle);
  EXPECT_NEAR(w.mass, exact.mass, 1e-9);
  EXPECT_NEAR(w.first.x, exact.first.x, 1e-9);
  EXPECT_NEAR(w.second, exact.second, 1e-8);
}

TEST(Lloyd, WeightedRelaxationPutsMorePointsWhereDensityIsHigher) {
  // Density 4:1 between the halves. The energy-optimal quantiser in 2D has point
  // density ∝ ρ^{d/(d+2)} = ρ^{1/2} (Gersho), so 2:1 here: 2/3 of the points on the left.
  std::vector<float> pixels(64 * 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) pixels[static_cast<size_t>(y) * 64 + x] = x < 32 ? 4.0f : 1.0f;
  const LloydRelaxation lloyd(ImportanceView{pixels.data(), 64, 64, 64});
  auto leftFraction = [](const std::vector<Vec2>& points) {
    size_t left = 0;
    for (const Vec2& p : points) left += p.x < 32;
    return static_cast<double>(left) / static_cast<double>(points.size());
  };
  // From uniform points, Lloyd moves points toward the dense half (slowly: cells trade places one by one).
  std::vector<Vec2> uniform = whiteNoise(200, {0, 0, 64, 64}, 6);
  const std::vector<LloydIteration> steps = lloyd.relax(uniform, 100);
  for (size_t i = 1; i < steps.size(); ++i) EXPECT_LE(steps[i].energy, steps[i - 1].energy * (1 + 1e-9)) << i;
  EXPECT_GT(leftFraction(uniform), 0.56);
  // From the optimal split, it stays there.
  std::vector<Vec2> split = whiteNoise(134, {0, 0, 32, 64}, 7);
  for (const Vec2& p : whiteNoise(66, {32, 0, 64, 64}, 8)) split.push_back(p);
  lloyd.relax(split, 60);
  EXPECT_NEAR(leftFraction(split), 2.0 / 3, 0.03);
}

}  // namespace
}  // namespace stipple
