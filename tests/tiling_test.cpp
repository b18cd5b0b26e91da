// Facts of the tiling (docs/penrose-sampling.md, sections 2-4).
#include "core/tiling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace stipple {
namespace {

struct Uniform {
  std::vector<Tile> points;
  double triangleArea = 0;
};

Uniform subdivideUniformly(const Tile& root, int levels) {
  Uniform result;
  std::vector<Tile> stack{root};
  std::array<Tile, 4> children;
  while (!stack.empty()) {
    const Tile t = stack.back();
    stack.pop_back();
    if (t.level == levels) {
      result.triangleArea += triangleArea(t);
      continue;
    }
    const int n = subdivide(t, children);
    for (int i = 0; i < n; ++i)
      (isPointTile(children[i].type) ? result.points : stack).push_back(children[i]);
  }
  return result;
}

TEST(Fibonacci, TableAndCodes) {
  EXPECT_EQ(fibonacci(1), 1u);
  EXPECT_EQ(fibonacci(2), 1u);
  EXPECT_EQ(fibonacci(12), 144u);
  EXPECT_EQ(fibonacci(93), 12200160415121876738ull);
  EXPECT_EQ(fcodeValue("10"), 2u);
  EXPECT_EQ(fcodeValue("01"), 1u);
  EXPECT_EQ(fcodeValue("101010"), 20u);  // the largest structural index
  EXPECT_GE(kDeepestLevel, 40);
}

TEST(Fibonacci, LocalLevelFromTable) {
  EXPECT_EQ(localLevel(0.5), 0);
  EXPECT_EQ(localLevel(1.0), 1);  // F_2 = 1
  for (int k = 1; k < kDeepestLevel; ++k) {
    const double f = static_cast<double>(fibonacci(2 * k));
    EXPECT_EQ(localLevel(f), k) << k;
    if (k > 1) {
      EXPECT_EQ(localLevel(std::nextafter(f, 0.0)), k - 1) << k;
    }
  }
}

TEST(Fibonacci, LocalLevelByOctaveMatchesTheSearch) {
  // The octave lookup against the plain search, on every level start and its
  // neighbours, octave edges, a log-uniform sweep, and the degenerate cases.
  std::vector<double> thresholds{0.0, -1.0, 0.999, std::nan(""), std::numeric_limits<double>::infinity(), 1e300};
  for (int k = 0; k <= 46; ++k) {
    const double f = static_cast<double>(fibonacci(std::min(2 * k, kLargestFibonacciIndex)));
    for (double t : {f, std::nextafter(f, 0.0), std::nextafter(f, 1e308), f - 1, f + 1}) thresholds.push_back(t);
  }
  for (int e = 0; e < 70; ++e)
    for (double t : {std::ldexp(1.0, e), std::nextafter(std::ldexp(1.0, e), 0.0)}) thresholds.push_back(t);
  for (double t = 0.5; t < 1e21; t *= 1.0137) thresholds.push_back(t);
  for (double t : thresholds) EXPECT_EQ(localLevel(t), detail::localLevelBySearch(t)) << t;
}

// u(k) is (0, 1) turned by kπ/10 plus the tiling's turn (π/20: no direction
// of the tiling lies along an image axis, so no row of points runs along a border).
TEST(Tiling, DirectionTable) {
  EXPECT_NEAR(tilingTurn(), kPi / 20, 1e-15);
  EXPECT_NEAR(direction(0).x, -std::sin(kPi / 20), 1e-15);
  EXPECT_NEAR(direction(0).y, std::cos(kPi / 20), 1e-15);
  EXPECT_NEAR(direction(15).x, std::cos(kPi / 20), 1e-15);  // east, turned by 9 degrees
  EXPECT_NEAR(direction(15).y, std::sin(kPi / 20), 1e-15);
  EXPECT_NEAR(direction(-5).x, direction(15).x, 1e-15);
  for (int k = 0; k < 20; ++k) {
    EXPECT_NEAR(dot(direction(k), direction(k + 5)), 0, 1e-15);
    EXPECT_NEAR(dot(direction(k), direction(k + 1)), std::cos(kPi / 10), 1e-15);
    // 9 degrees or more from both image axes
    EXPECT_GE(std::min(std::abs(direction(k).x), std::abs(direction(k).y)), std::sin(kPi / 20) - 1e-15);
  }
}

TEST(Tiling, RootCoversReferenceSquare) {
  const Tile root = rootTile(100);
  const TriangleVertices v = vertices(root);
  for (Vec2 corner : {Vec2{0, 0}, Vec2{100, 0}, Vec2{0, 100}, Vec2{100, 100}}) {
    EXPECT_GT(cross(v.p2 - v.p1, corner - v.p1), 0);
    EXPECT_GT(cross(v.p3 - v.p2, corner - v.p2), 0);
    EXPECT_GT(cross(v.p1 - v.p3, corner - v.p3), 0);
  }
  EXPECT_NEAR(triangleArea(root), 0.5 * kPhi * kPhi * kPhi * std::sin(kPi / 5) * 200 * 200, 1e-6);
}

TEST(Tiling, ChildrenTileTheirParentExactly) {
  for (TileType type : {TileType::C, TileType::D, TileType::E, TileType::F}) {
    Tile parent;
    parent.type = type;
    parent.scale = 3;
    parent.dir = 7;
    parent.p1 = {1, 2};
    std::array<Tile, 4> children;
    const int n = subdivide(parent, children);
    double area = 0;
    for (int i = 0; i < n; ++i)
      if (!isPointTile(children[i].type)) {
        area += triangleArea(children[i]);
        EXPECT_GT(cross(vertices(children[i]).p2 - vertices(children[i]).p1,
                        vertices(children[i]).p3 - vertices(children[i]).p1), 0)
            << "counter-clockwise";
      }
    EXPECT_NEAR(area, triangleArea(parent), 1e-9 * triangleArea(parent));
  }
}

TEST(Tiling, UniformSubdivisionGivesDistinctValuesAndPositions) {
  for (int levels = 1; levels <= 12; ++levels) {
    const Uniform u = subdivideUniformly(rootTile(100), levels);
    std::set<uint64_t> values;
    std::set<std::pair<long long, long long>> positions;
    for (const Tile& p : u.points) {
      values.insert(p.value);
      positions.insert({std::llround(p.p1.x * 1e7), std::llround(p.p1.y * 1e7)});
      // A point born at level L has a value in [F_{2L}, F_{2L+2} - 1] (section 2).
      EXPECT_GE(p.value, fibonacci(2 * p.level));
      EXPECT_LT(p.value, fibonacci(2 * p.level + 2));
      EXPECT_LE(p.value, fibonacci(2 * levels + 2) - 1);
    }
    EXPECT_EQ(values.size(), u.points.size()) << levels;
    EXPECT_EQ(positions.size(), u.points.size()) << levels;
    EXPECT_NEAR(u.triangleArea, triangleArea(rootTile(100)), 1e-6);
  }
  const Uniform ten = subdivideUniformly(rootTile(100), 10);
  EXPECT_EQ(ten.points.size(), 8854u);  // the checked number of section 2
  uint64_t largest = 0;
  for (const Tile& p : ten.points) largest = std::max(largest, p.value);
  EXPECT_EQ(largest, 17708u);
}

TEST(Tiling, StructuralIndexTakesAll21Values) {
  std::set<int> seen;
  for (unsigned digits = 0; digits < 64; ++digits)
    if ((digits & (digits >> 1)) == 0) seen.insert(structuralIndex(static_cast<uint8_t>(digits)));
  EXPECT_EQ(seen.size(), 21u);
  EXPECT_EQ(*seen.rbegin(), 20);
  // Digits kept at birth are themselves Zeckendorf codes of the point's recent value.
  const Uniform u = subdivideUniformly(rootTile(50), 8);
  for (const Tile& p : u.points) {
    EXPECT_EQ(p.recentDigits & (p.recentDigits >> 1), 0) << "no adjacent ones";
  }
}

}  // namespace
}  // namespace stipple
