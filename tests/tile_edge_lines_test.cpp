// Lines along the edges of large tiles (issue 9): the density of the points across the
// tiling's own triangle edges, at about two points a pixel on constant importance.
// A line of its own along the edges of large tiles would make the density within one
// spacing of a level-4 edge differ from that within one spacing of a level-8 edge.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/corrected_sampling.hpp"
#include "core/default_correction_table.hpp"
#include "core/tiling.hpp"

namespace stipple {
namespace {

constexpr int kSide = 512;
constexpr size_t kPoints = 500000;
constexpr double kMargin = 20;  // away from the image border, whose profile is another matter

double area(const TriangleVertices& v) {
  const Vec2 a = v.p2 - v.p1, b = v.p3 - v.p1;
  return 0.5 * std::abs(a.x * b.y - a.y * b.x);
}

bool inside(const TriangleVertices& v, Vec2 p) {
  const auto side = [](Vec2 a, Vec2 b, Vec2 q) { return (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x); };
  const double d1 = side(v.p1, v.p2, p), d2 = side(v.p2, v.p3, p), d3 = side(v.p3, v.p1, p);
  return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
}

bool inBox(Vec2 p) { return p.x > kMargin && p.y > kMargin && p.x < kSide - kMargin && p.y < kSide - kMargin; }
bool inBox(const TriangleVertices& v) { return inBox(v.p1) && inBox(v.p2) && inBox(v.p3); }

double distanceToSegment(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 ab = b - a, ap = p - a;
  const double t = std::clamp((ap.x * ab.x + ap.y * ab.y) / (ab.x * ab.x + ab.y * ab.y), 0.0, 1.0);
  return std::hypot(ap.x - t * ab.x, ap.y - t * ab.y);
}

// The nearest edge of the tiling to a point inside a triangle is one of that triangle's.
double distanceToEdges(const TriangleVertices& v, Vec2 p) {
  return std::min({distanceToSegment(v.p1, v.p2, p), distanceToSegment(v.p2, v.p3, p), distanceToSegment(v.p3, v.p1, p)});
}

// The area of triangle v within `band` of its edges: all but the triangle of the same
// incentre whose inradius is r - band.
double bandArea(const TriangleVertices& v, double band) {
  const double perimeter = std::hypot(v.p2.x - v.p1.x, v.p2.y - v.p1.y) + std::hypot(v.p3.x - v.p2.x, v.p3.y - v.p2.y) +
                           std::hypot(v.p1.x - v.p3.x, v.p1.y - v.p3.y);
  const double r = 2 * area(v) / perimeter, inner = std::max(0.0, (r - band) / r);
  return area(v) * (1 - inner * inner);
}

// The level-`level` triangles that lie wholly inside the box.
std::vector<TriangleVertices> trianglesInBox(int level) {
  std::vector<Tile> tiles{rootTile(kSide)};
  for (int l = 0; l < level; ++l) {
    std::vector<Tile> children;
    for (const Tile& t : tiles) {
      std::array<Tile, 4> out;
      const int count = subdivide(t, out);
      for (int i = 0; i < count; ++i)
        if (!isPointTile(out[static_cast<size_t>(i)].type)) children.push_back(out[static_cast<size_t>(i)]);
    }
    tiles.swap(children);
  }
  std::vector<TriangleVertices> kept;
  for (const Tile& t : tiles)
    if (inBox(vertices(t))) kept.push_back(vertices(t));
  return kept;
}

// Over the level-`level` triangles inside the box: the share of their points that lie
// within `band` of an edge, over the share of their area that does (exact): 1 where
// the edges leave no trace in the density.
double edgeExcess(const std::vector<Vec2>& points, int level, double band) {
  const std::vector<TriangleVertices> triangles = trianglesInBox(level);
  double total = 0, near = 0;
  for (const TriangleVertices& v : triangles) total += area(v), near += bandArea(v, band);
  size_t counted = 0, nearPoints = 0;
  for (Vec2 p : points)
    for (const TriangleVertices& v : triangles)
      if (inside(v, p)) {
        ++counted, nearPoints += distanceToEdges(v, p) < band;
        break;
      }
  return (static_cast<double>(nearPoints) / static_cast<double>(counted)) / (near / total);
}

std::vector<Vec2> flatPoints(const CorrectionTable* table) {
  const std::vector<float> pixels(static_cast<size_t>(kSide) * kSide, 0.5f);
  const MaxPyramid pyramid(ImportanceView{pixels.data(), kSide, kSide, kSide});
  const CorrectedSet set = sampleCountCorrected(pyramid, kPoints, SamplingDomain::forImage(kSide, kSide), table, 2);
  return positionsOf(set.samples);
}

TEST(TileEdgeLines, LargeTilesEdgesCarryNoLineOfTheirOwnWithTheTable) {
  const std::vector<Vec2> raw = flatPoints(nullptr), table = flatPoints(&defaultCorrectionTable());
  ASSERT_EQ(raw.size(), kPoints);
  ASSERT_EQ(table.size(), kPoints);
  const double spacing = std::sqrt(double(kSide) * kSide / kPoints);
  const double rawLarge = edgeExcess(raw, 4, spacing), rawFine = edgeExcess(raw, 8, spacing);
  const double tableLarge = edgeExcess(table, 4, spacing), tableFine = edgeExcess(table, 8, spacing);
  std::printf("within one spacing of an edge, density / mean: raw %.3f (level 4) %.3f (level 8); "
              "table %.3f (level 4) %.3f (level 8)\n",
              rawLarge, rawFine, tableLarge, tableFine);
  // The raw tiling puts points on its edges (its point tiles sit on them): the probe sees that.
  EXPECT_GT(rawLarge, 1.15);
  // The table spreads them off the edges, and the large tiles' edges look like the small ones'.
  EXPECT_LT(tableLarge, rawLarge);
  EXPECT_NEAR(tableLarge, tableFine, 0.02);
  EXPECT_NEAR(tableLarge, 1.0, 0.1);
}

}  // namespace
}  // namespace stipple
