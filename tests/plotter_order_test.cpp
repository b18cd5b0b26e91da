// The plotter tour: a permutation, and short compared with tours computed here
// independently (the exact optimum on a few points, exhaustive 2-opt + Or-opt
// on 200) and with a lower bound of any tour on a full stipple.
#include "render/plotter_order.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <opencv2/flann.hpp>
#include <random>

#include "tests/drawing_fixtures.hpp"

namespace stipple {
namespace {

std::vector<Vec2> randomPoints(size_t n, unsigned seed, double size = 100) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, size);
  std::vector<Vec2> p(n);
  for (Vec2& v : p) v = {u(rng), u(rng)};
  return p;
}

bool isPermutation(std::vector<size_t> order, size_t n) {
  if (order.size() != n) return false;
  std::sort(order.begin(), order.end());
  for (size_t i = 0; i < n; ++i)
    if (order[i] != i) return false;
  return true;
}

double optimalLength(const std::vector<Vec2>& p, Vec2 home) {
  std::vector<size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  double best = 1e300;
  do best = std::min(best, tourLength(p, order, home));
  while (std::next_permutation(order.begin(), order.end()));
  return best;
}

// Exhaustive 2-opt and single-point moves over all pairs, to convergence: slow, simple, independent.
double referenceLength(const std::vector<Vec2>& p, Vec2 home) {
  std::vector<Vec2> cycle{home};
  cycle.insert(cycle.end(), p.begin(), p.end());
  const size_t n = cycle.size();
  const auto d = [&](size_t i, size_t j) { return length(cycle[i % n] - cycle[j % n]); };
  for (bool improved = true; improved;) {
    improved = false;
    for (size_t i = 0; i + 1 < n; ++i)
      for (size_t j = i + 2; j < n; ++j)
        if (d(i, j) + d(i + 1, j + 1) < d(i, i + 1) + d(j, j + 1) - 1e-12) {
          std::reverse(cycle.begin() + static_cast<long>(i) + 1, cycle.begin() + static_cast<long>(j) + 1);
          improved = true;
        }
    for (size_t i = 1; i < n; ++i)
      for (size_t j = 0; j < n; ++j) {
        if (j == i || j + 1 == i || (j + 1) % n == i) continue;
        const double removed = d(i - 1, i) + d(i, i + 1) - d(i - 1, i + 1);
        const double added = d(j, i) + d(i, j + 1) - d(j, j + 1);
        if (added < removed - 1e-12) {
          const Vec2 moved = cycle[i];
          cycle.erase(cycle.begin() + static_cast<long>(i));
          cycle.insert(cycle.begin() + static_cast<long>(j < i ? j + 1 : j), moved);
          improved = true;
        }
      }
  }
  double total = 0;
  for (size_t i = 0; i < n; ++i) total += d(i, i + 1);
  return total;
}

TEST(PlotterOrder, VisitsEveryPointOnce) {
  for (size_t n : {0, 1, 2, 3, 7, 1000, 20000}) {
    const std::vector<Vec2> p = randomPoints(n, static_cast<unsigned>(n));
    EXPECT_TRUE(isPermutation(plotterOrder(p, {0, 0}).order, n)) << n << " points";
  }
}

TEST(PlotterOrder, CopesWithRepeatedAndCollinearPoints) {
  std::vector<Vec2> p(500, Vec2{3, 3});
  for (int i = 0; i < 500; ++i) p.push_back({static_cast<double>(i % 50), 7});
  const TourResult tour = plotterOrder(p, {0, 0});
  EXPECT_TRUE(isPermutation(tour.order, p.size()));
  EXPECT_LE(tourLength(p, tour.order, {0, 0}), 1.25 * (2 * 49 + 2 * std::hypot(3, 7)));
}

TEST(PlotterOrder, WithinAQuarterOfTheOptimumOnSmallSets) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const std::vector<Vec2> p = randomPoints(8, seed);
    const double found = tourLength(p, plotterOrder(p, {0, 0}).order, {0, 0});
    EXPECT_LE(found, 1.25 * optimalLength(p, {0, 0}) + 1e-9) << "seed " << seed;
  }
}

TEST(PlotterOrder, WithinAQuarterOfExhaustiveLocalSearchOn200Points) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const std::vector<Vec2> p = randomPoints(200, seed);
    const TourResult tour = plotterOrder(p, {0, 0});
    EXPECT_TRUE(tour.converged);
    EXPECT_LE(tourLength(p, tour.order, {0, 0}), 1.25 * referenceLength(p, {0, 0})) << "seed " << seed;
  }
}

// A lower bound of every closed tour: each point's two tour edges are at
// least as long as its nearest and second-nearest neighbours (exact k-d tree
// search), so the tour is at least half the sum of those distances.
double neighbourBound(const std::vector<Vec2>& p) {
  cv::Mat features(static_cast<int>(p.size()), 2, CV_32F);
  for (size_t i = 0; i < p.size(); ++i)
    features.at<float>(static_cast<int>(i), 0) = static_cast<float>(p[i].x),
    features.at<float>(static_cast<int>(i), 1) = static_cast<float>(p[i].y);
  cv::flann::Index index(features, cv::flann::KDTreeIndexParams(1));
  cv::Mat indices, squared;
  index.knnSearch(features, indices, squared, 3, cv::flann::SearchParams(-1));  // itself and two neighbours
  double bound = 0;
  for (int i = 0; i < squared.rows; ++i) bound += (std::sqrt(squared.at<float>(i, 1)) + std::sqrt(squared.at<float>(i, 2))) / 2;
  return bound;
}

// On what a user draws, 20000 relaxed Penrose points of a photo-like map: the
// tour measured 1.054 times the lower bound; the nearest-neighbour tour alone
// (without 2-opt and Or-opt) 1.246, which this bound rejects.
TEST(PlotterOrder, Within15PercentOfALowerBoundOnAFullStipple) {
  const ImportanceMap map = fixtures::photoLikeMap(1200, 900);
  std::vector<Vec2> p;
  for (const Stipple& s : fixtures::sampledLayer(map, 20000, true).points) p.push_back(s.position);
  const Vec2 home{0, 0};
  const double found = tourLength(p, plotterOrder(p, home).order, home);
  const double bound = neighbourBound(p);
  std::printf("tour %.0f px, lower bound %.0f px: ratio %.3f\n", found, bound, found / bound);
  EXPECT_LE(found, 1.15 * bound);
}

TEST(PlotterOrder, FarShorterThanARandomOrder) {
  const std::vector<Vec2> p = randomPoints(5000, 9);
  std::vector<size_t> shuffled(p.size());
  std::iota(shuffled.begin(), shuffled.end(), 0);
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(1));
  // A good tour of n uniform points in a square of side L is about 0.7124 · L · √n.
  const double found = tourLength(p, plotterOrder(p, {0, 0}).order, {0, 0});
  EXPECT_LT(found, 0.85 * 100 * std::sqrt(5000.0));
  EXPECT_LT(found, 0.05 * tourLength(p, shuffled, {0, 0}));
}

}  // namespace
}  // namespace stipple
