#include "core/point_grid.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace stipple {
namespace {

std::vector<Vec2> randomPoints(size_t count, double low, double high, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(low, high);
  std::vector<Vec2> points(count);
  for (Vec2& p : points) p = {coordinate(rng), coordinate(rng)};
  return points;
}

// forEachNear must visit every point within the radius (and may visit a few more,
// from the cells the disc touches): checked against all pairs, with points
// outside the grid's bounds (in its edge cells) and radii from below a cell to
// beyond the grid.
TEST(PointGrid, ANeighbourSearchVisitsEveryPointWithinTheRadius) {
  const std::vector<Vec2> points = randomPoints(600, -20, 120, 3);
  const PointGrid grid(points.size(), [&](size_t i) { return points[i]; }, Rect{0, 0, 100, 100}, 7);
  EXPECT_EQ(grid.columns(), 15);
  for (double radius : {0.5, 6.0, 23.0, 300.0})
    for (size_t i = 0; i < points.size(); i += 7) {
      std::set<size_t> visited;
      grid.forEachNear(points[i], radius, [&](uint32_t j) { EXPECT_TRUE(visited.insert(j).second) << "twice: " << j; });
      for (size_t j = 0; j < points.size(); ++j) {
        if (length(points[j] - points[i]) <= radius) {
          EXPECT_TRUE(visited.count(j)) << i << " " << j << " " << radius;
        }
      }
    }
}

// Each point lies in exactly one cell, the one of its (clamped) column and row.
TEST(PointGrid, EveryPointIsInTheCellOfItsColumnAndRow) {
  const std::vector<Vec2> points = randomPoints(400, -5, 55, 5);
  const PointGrid grid(points.size(), [&](size_t i) { return points[i]; }, Rect{0, 0, 50, 30}, 4);
  std::vector<int> seen(points.size(), 0);
  for (int y = -1; y <= grid.rows(); ++y)
    for (int x = -1; x <= grid.columns(); ++x)
      grid.forEachInCell(x, y, [&](uint32_t j) {
        ++seen[j];
        EXPECT_EQ(x, grid.column(points[j].x));
        EXPECT_EQ(y, grid.row(points[j].y));
      });
  for (int count : seen) EXPECT_EQ(count, 1);
}

}  // namespace
}  // namespace stipple
