#include "core/pixel_lloyd.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "core/correction_table.hpp"
#include "core/max_pyramid.hpp"
#include "core/metrics.hpp"
#include "methods/lloyd.hpp"
#include "pipeline/stipple_job.hpp"

namespace stipple {
namespace {

struct Map {
  int width = 0, height = 0;
  std::vector<float> values;
  ImportanceView view() const { return {values.data(), width, height, width}; }
  float& at(int x, int y) { return values[static_cast<size_t>(y) * width + x]; }
};

Map constantMap(int width, int height, float value) {
  return {width, height, std::vector<float>(static_cast<size_t>(width) * height, value)};
}

// Steps of four levels across x (level transitions), a ripple along y, and a
// white square: what a photograph asks of the relaxation.
Map photoLikeMap(int width, int height) {
  Map map = constantMap(width, height, 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float step = 0.1f + 0.3f * static_cast<float>(4 * x / width);
      map.at(x, y) = step * (0.8f + 0.2f * static_cast<float>(std::sin(0.15 * y)));
      if (x > width / 8 && x < width / 4 && y > height / 3 && y < height / 2) map.at(x, y) = 0;
    }
  return map;
}

std::vector<Vec2> penrosePoints(const Map& map, size_t count, const CorrectionTable* table) {
  const MaxPyramid pyramid(map.view());
  const SamplingDomain domain = SamplingDomain::forImage(map.width, map.height);
  return positionsOf(sampleCountCorrected(pyramid, count, domain, table).samples);
}

TEST(PixelLloyd, SinglePointMovesToTheCentroidOfTheMap) {
  Map map = constantMap(10, 6, 1);
  for (int y = 0; y < 6; ++y) map.at(9, y) = 3;  // the last column weighs 3
  std::vector<Vec2> points{{2, 3}};
  PixelLloyd lloyd(map.view(), 1);
  lloyd.step(points);
  // Σw x / Σw with columns at 0.5 .. 8.5 of weight 1 and 9.5 of weight 3.
  const double expectedX = (50.0 - 9.5 + 3 * 9.5) / 12.0;
  EXPECT_NEAR(points[0].x, expectedX, 1e-12);
  EXPECT_NEAR(points[0].y, 3.0, 1e-12);
}

TEST(PixelLloyd, EnergyDecreasesOnEveryIteration) {
  const Map map = photoLikeMap(240, 180);
  std::vector<Vec2> points = penrosePoints(map, 3000, &defaultCorrectionTable());
  PixelLloyd lloyd(map.view(), points.size());
  std::vector<double> energies;
  for (int i = 0; i < 15; ++i) energies.push_back(lloyd.step(points).energy);
  energies.push_back(lloyd.energy(points));
  for (size_t i = 1; i < energies.size(); ++i) EXPECT_LT(energies[i], energies[i - 1]) << "iteration " << i;
  EXPECT_LT(energies.back(), 0.9 * energies.front());
}

// Rows of spacing a·√3/2, every second one shifted by a/2.
std::vector<Vec2> hexagonalLattice(double a, int columns, int rows) {
  std::vector<Vec2> points;
  const double rowSpacing = a * std::sqrt(3.0) / 2;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) points.push_back({(i + 0.25 + 0.5 * (j % 2)) * a, (j + 0.5) * rowSpacing});
  return points;
}

// Root-mean-square distance of the points inside `interior` to their places
// in `reference`, after the mean shift of those points is taken out.
double interiorRmsDeviation(const std::vector<Vec2>& points, const std::vector<Vec2>& reference, Rect interior) {
  Vec2 shift;
  size_t n = 0;
  for (size_t i = 0; i < points.size(); ++i)
    if (interior.contains(reference[i])) shift = shift + (points[i] - reference[i]), ++n;
  shift = (1.0 / static_cast<double>(n)) * shift;
  double sum = 0;
  for (size_t i = 0; i < points.size(); ++i)
    if (interior.contains(reference[i])) sum += std::pow(length(points[i] - reference[i] - shift), 2);
  return std::sqrt(sum / static_cast<double>(n));
}

// The largest relative deviation from `a` of the six nearest-neighbour
// distances of the points inside `interior`.
double worstHexagonalDeviation(const std::vector<Vec2>& points, double a, Rect interior) {
  double worst = 0;
  for (const Vec2& p : points) {
    if (!interior.contains(p)) continue;
    std::vector<double> d;
    for (const Vec2& q : points)
      if (&q != &p) d.push_back(length(q - p));
    std::partial_sort(d.begin(), d.begin() + 7, d.end());
    for (int k = 0; k < 6; ++k) worst = std::max(worst, std::abs(d[k] / a - 1));
    worst = std::max(worst, std::max(0.0, 1.5 - d[6] / a));  // the seventh is at √3·a
  }
  return worst;
}

TEST(PixelLloyd, PerturbedHexagonalLatticeReturnsToTheLattice) {
  const double a = 12;
  const int columns = 16, rows = 18;
  const Map map = constantMap(static_cast<int>(columns * a), static_cast<int>(std::ceil(rows * a * std::sqrt(3.0) / 2)),
                              0.5f);
  const Rect interior{3 * a, 3 * a, map.width - 3 * a, map.height - 3 * a};
  RelaxOptions options;
  options.iterations = 400;
  options.tolerance = 1e-4;  // plain Lloyd converges slowly near a lattice
  // The lattice relaxed as it is: the borders move the outer rows a little,
  // the inside stays hexagonal.
  std::vector<Vec2> relaxedLattice = hexagonalLattice(a, columns, rows);
  EXPECT_TRUE(relaxPoints(map.view(), relaxedLattice, options).converged);
  EXPECT_LT(worstHexagonalDeviation(relaxedLattice, a, interior), 0.03);
  // Perturbed by up to 0.15 a, it comes back to that lattice.
  std::vector<Vec2> points = hexagonalLattice(a, columns, rows);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.15 * a, 0.15 * a);
  for (Vec2& p : points) p = p + Vec2{jitter(rng), jitter(rng)};
  const double before = interiorRmsDeviation(points, relaxedLattice, interior);
  EXPECT_GT(worstHexagonalDeviation(points, a, interior), 0.15);
  const RelaxReport report = relaxPoints(map.view(), points, options);
  EXPECT_TRUE(report.converged);  // stopped by the tolerance
  const double after = interiorRmsDeviation(points, relaxedLattice, interior);
  EXPECT_GT(before, 0.08 * a);
  // The moments are exact, so nothing holds a point short of the lattice but
  // the tolerance.
  EXPECT_LT(after, 0.01 * a) << "before " << before / a << " a";
  EXPECT_LT(worstHexagonalDeviation(points, a, interior), 0.03);
}

TEST(PixelLloyd, SameResultForOneTwoAndThreeThreads) {
  const Map map = photoLikeMap(300, 200);
  const std::vector<Vec2> start = penrosePoints(map, 6000, &defaultCorrectionTable());
  std::vector<std::vector<Vec2>> results;
  std::vector<double> energies;
  for (unsigned threads : {1u, 2u, 3u}) {
    std::vector<Vec2> points = start;
    RelaxOptions options;
    options.iterations = 4;
    options.threads = threads;
    const RelaxReport report = relaxPoints(map.view(), points, options);
    ASSERT_EQ(report.iterations.size(), 4u);
    energies.push_back(report.iterations.back().energy);
    results.push_back(points);
  }
  for (size_t t = 1; t < results.size(); ++t) {
    ASSERT_EQ(results[t].size(), results[0].size());
    EXPECT_EQ(0, std::memcmp(results[t].data(), results[0].data(), results[0].size() * sizeof(Vec2))) << t + 1;
    EXPECT_EQ(energies[t], energies[0]);
  }
  EXPECT_NE(0, std::memcmp(results[0].data(), start.data(), start.size() * sizeof(Vec2)));  // they did move
}

TEST(PixelLloyd, CountStaysExactWithPointsOnTheBorderAndInWhiteAreas) {
  Map map = constantMap(100, 80, 0.7f);
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 50; ++x) map.at(x, y) = 0;  // the left half is white
  std::vector<Vec2> points;
  for (int i = 0; i < 400; ++i) points.push_back({(i % 20) * 5.0 + 0.5 * (i % 3), (i / 20) * 4.0});
  points.push_back({0, 0});
  points.push_back({std::nextafter(100.0, 0.0), std::nextafter(80.0, 0.0)});
  points.push_back({99.999, 0});
  const std::vector<Vec2> start = points;
  RelaxOptions options;
  options.iterations = 10;
  const RelaxReport report = relaxPoints(map.view(), points, options);
  ASSERT_EQ(points.size(), start.size());
  size_t stayed = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    EXPECT_TRUE(points[i].x >= 0 && points[i].x < 100 && points[i].y >= 0 && points[i].y < 80) << i;
    if (start[i].x < 40) {  // deep in the white half: no mass, so it stays
      EXPECT_EQ(points[i].x, start[i].x);
      EXPECT_EQ(points[i].y, start[i].y);
      ++stayed;
    }
  }
  EXPECT_GT(stayed, 100u);
  EXPECT_GE(report.iterations.front().emptyCells, stayed);
}

TEST(PixelLloyd, RelaxedSamplesReadTheirImportanceWhereTheyLand) {
  const Map map = photoLikeMap(120, 90);
  const MaxPyramid pyramid(map.view());
  CorrectedSet set = sampleCountCorrected(pyramid, 800, SamplingDomain::forImage(120, 90), &defaultCorrectionTable());
  RelaxOptions options;
  options.iterations = 3;
  relaxSamples(map.view(), set.samples, options);
  ASSERT_EQ(set.samples.size(), 800u);
  for (const Sample& s : set.samples)
    EXPECT_EQ(s.importance, map.view().at(static_cast<int>(s.position.x), static_cast<int>(s.position.y)));
}

// Cells smaller than a pixel still get their exact share of it: at about two
// points per pixel every point gets mass, and the centroids are those of the
// exact polygon Lloyd (OpenCV's Voronoi cells clipped to each pixel).
TEST(PixelLloyd, StepIsTheExactPolygonLloydStep) {
  Map map = photoLikeMap(64, 48);
  map.at(3, 3) = 0.9f;
  std::vector<Vec2> points = penrosePoints(map, 5000, nullptr);  // more points than pixels where it is dark
  ASSERT_GT(points.size(), 4000u);
  std::vector<Vec2> exact = points;
  PixelLloyd lloyd(map.view(), points.size());
  EXPECT_EQ(lloyd.step(points).emptyCells, 0u);
  LloydRelaxation(map.view()).step(exact);
  double worst = 0;
  for (size_t i = 0; i < points.size(); ++i) worst = std::max(worst, length(points[i] - exact[i]));
  EXPECT_LT(worst, 1e-4);  // cv::Subdiv2D takes the points as floats
}

// The centroid of the Voronoi cell of points[i] in [0, w] x [0, h], by brute
// force: the rectangle cut by the bisector with every other point.
Vec2 bruteForceCentroid(const std::vector<Vec2>& points, size_t i, double w, double h) {
  std::vector<Vec2> cell{{0, 0}, {w, 0}, {w, h}, {0, h}};
  for (size_t j = 0; j < points.size(); ++j) {
    if (j == i) continue;
    const Vec2 normal = points[j] - points[i], middle = 0.5 * (points[i] + points[j]);
    auto beyond = [&](Vec2 v) { return dot(normal, v - middle); };  // > 0: nearer points[j]
    std::vector<Vec2> kept;
    for (size_t v = 0; v < cell.size(); ++v) {
      const Vec2 from = cell[v], to = cell[(v + 1) % cell.size()];
      const double sFrom = beyond(from), sTo = beyond(to);
      if (sFrom <= 0) kept.push_back(from);
      if ((sFrom <= 0) != (sTo <= 0)) kept.push_back(from + (sFrom / (sFrom - sTo)) * (to - from));
    }
    cell = std::move(kept);
  }
  double area = 0;
  Vec2 moment;
  for (size_t v = 0; v < cell.size(); ++v) {
    const Vec2 from = cell[v], to = cell[(v + 1) % cell.size()];
    const double c = cross(from, to);
    area += c / 2;
    moment = moment + (c / 6) * (from + to);
  }
  return (1 / area) * moment;
}

// The cell search stops at the security radius (no farther bucket can hold a
// point nearer than twice the cell's farthest vertex) and skips buckets whose
// nearest side is beyond it: on uniform points, and on tight clusters next to
// nearly empty space (cells many buckets wide), every cell is still the one
// clipped by every other point.
TEST(PixelLloyd, CellsAreThoseClippedByEveryOtherPoint) {
  const Map map = constantMap(120, 90, 1);
  std::mt19937 random(9);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Vec2> uniform, clustered;
  for (int i = 0; i < 700; ++i) uniform.push_back({120 * unit(random), 90 * unit(random)});
  for (Vec2 centre : {Vec2{10, 12}, Vec2{60, 45}, Vec2{111, 80}})
    for (int i = 0; i < 150; ++i)
      clustered.push_back({centre.x + 6 * unit(random) - 3, centre.y + 6 * unit(random) - 3});
  for (int i = 0; i < 40; ++i) clustered.push_back({120 * unit(random), 90 * unit(random)});
  for (const std::vector<Vec2>* start : {&uniform, &clustered}) {
    std::vector<Vec2> points = *start;
    PixelLloyd lloyd(map.view(), points.size());
    lloyd.step(points);
    double worst = 0;
    for (size_t i = 0; i < points.size(); ++i)
      worst = std::max(worst, length(points[i] - bruteForceCentroid(*start, i, 120, 90)));
    EXPECT_LT(worst, 1e-7) << (start == &uniform ? "uniform" : "clustered");
  }
}

// docs/quality-metrics.md, "Close pairs where the density changes": the
// default placement (table, then the default relaxation) has no more close
// pairs among the steepest 10 % of points than raw Penrose sampling.
TEST(PixelLloyd, ClosePairsAtLevelTransitionsNoMoreThanRawPenrose) {
  const Map map = photoLikeMap(400, 300);
  const MaxPyramid pyramid(map.view());
  const SamplingDomain domain = SamplingDomain::forImage(map.width, map.height);
  const size_t count = 8000;
  const std::vector<Vec2> raw = positionsOf(sampleCount(pyramid, count, domain).samples);
  const PlacedPoints placed =
      placePoints(pyramid, map.view(), count, domain, &defaultCorrectionTable(), defaultRelaxOptions(2));
  ASSERT_EQ(placed.set.samples.size(), count);
  const ClosePairStats before = closePairsWhereDensityChanges(raw, map.view());
  const ClosePairStats after = closePairsWhereDensityChanges(positionsOf(placed.set.samples), map.view());
  ASSERT_GT(after.steepCount, 500u);
  RecordProperty("raw_steep_close", static_cast<int>(before.steepClose));
  RecordProperty("relaxed_steep_close", static_cast<int>(after.steepClose));
  EXPECT_LE(after.steepFraction, before.steepFraction) << "raw " << before.steepClose << " relaxed " << after.steepClose;
  EXPECT_LE(after.flatFraction, before.flatFraction);
}

}  // namespace
}  // namespace stipple
