#include "core/pair_shortening.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "core/metrics.hpp"

namespace stipple {
namespace {

// Points on a jittered grid whose importance falls from left to right (spacings
// from 4 to about 12 pixels), each moved by up to `move` pixels in a random direction.
struct MovedSet {
  std::vector<Sample> samples;  // at their corrected positions
  std::vector<TableMove> moves;
  std::vector<Vec2> sampled;
};

MovedSet movedSet(int side, double move, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  MovedSet set;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const Vec2 sampled{x * 5 + 4 * unit(rng), y * 5 + 4 * unit(rng)};
      const double angle = 2 * kPi * unit(rng), length = move * unit(rng);
      Sample s;
      s.position = sampled + length * Vec2{std::cos(angle), std::sin(angle)};
      s.importance = static_cast<float>(std::exp(-2.0 * sampled.x / (5 * side)));
      set.samples.push_back(s);
      set.sampled.push_back(sampled);
      set.moves.push_back(tableMove(sampled, s.position));
    }
  return set;
}

// hexagonalSpacing(density · I) = 4 pixels where I = 1.
const double kDensity = 2 / (std::sqrt(3.0) * 16);

double spacingOf(const Sample& s) { return hexagonalSpacing(kDensity * s.importance); }

// Pairs closer than `separation` × the larger spacing that were not sampled that close.
size_t closePairs(const std::vector<Sample>& samples, const std::vector<Vec2>& sampled, double separation) {
  size_t count = 0;
  for (size_t i = 0; i < samples.size(); ++i)
    for (size_t j = i + 1; j < samples.size(); ++j) {
      const double d = separation * std::max(spacingOf(samples[i]), spacingOf(samples[j]));
      if (length(samples[i].position - samples[j].position) < d - 1e-9 && length(sampled[i] - sampled[j]) >= d / 0.999)
        ++count;
    }
  return count;
}

TEST(PairShortening, TwoPointsMovingTogetherStopAtTheSeparation) {
  Sample a, b;
  a.importance = b.importance = 1;
  const Vec2 sa{10, 10}, sb{14, 10};  // 4 apart: one spacing
  a.position = {11.5, 10}, b.position = {12.5, 10};
  std::vector<Sample> pair{a, b};
  const std::vector<TableMove> moves{tableMove(sa, a.position), tableMove(sb, b.position)};
  EXPECT_EQ(shortenClosePairs(pair, moves, kDensity), 2u);
  EXPECT_NEAR(length(pair[0].position - pair[1].position), 0.6 * 4, 1e-5);
  EXPECT_NEAR(pair[0].position.x - sa.x, sb.x - pair[1].position.x, 1e-5) << "both moves shortened alike";
}

TEST(PairShortening, APairSampledCloseMayNotComeCloser) {
  Sample a, b;
  a.importance = b.importance = 1;
  const Vec2 sa{10, 10}, sb{11, 10};  // 1 apart, well inside 0.6 spacings
  a.position = {10.4, 10}, b.position = {10.6, 10};
  std::vector<Sample> pair{a, b};
  shortenClosePairs(pair, {tableMove(sa, a.position), tableMove(sb, b.position)}, kDensity);
  EXPECT_GE(length(pair[0].position - pair[1].position), 0.999 * 1 - 1e-6);
}

TEST(PairShortening, PointsStayOnTheirMovesAndThoseWithoutClosePairsAreUntouched) {
  MovedSet set = movedSet(40, 3, 7);
  const std::vector<Sample> corrected = set.samples;
  const size_t before = closePairs(set.samples, set.sampled, 0.6);
  const size_t shortened = shortenClosePairs(set.samples, set.moves, kDensity);
  ASSERT_GT(before, 20u) << "the set must have close pairs to shorten";
  EXPECT_GT(shortened, 0u);
  size_t moved = 0;
  for (size_t i = 0; i < set.samples.size(); ++i) {
    const Vec2 p = set.samples[i].position, a = set.sampled[i], c = corrected[i].position;
    if (p.x == c.x && p.y == c.y) continue;
    ++moved;
    EXPECT_NEAR(length(p - a) + length(c - p), length(c - a), 1e-4) << "point " << i << " left its segment";
  }
  EXPECT_EQ(moved, shortened) << "only shortened points move, and each one does";
  const size_t after = closePairs(set.samples, set.sampled, 0.6);
  EXPECT_LT(after, before / 5) << "before " << before << ", after " << after;
}

TEST(PairShortening, TheResultDoesNotDependOnThePointsOrder) {
  MovedSet set = movedSet(30, 3, 11);
  std::vector<size_t> order(set.samples.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(5));
  std::vector<Sample> shuffled;
  std::vector<TableMove> shuffledMoves;
  for (size_t i : order) shuffled.push_back(set.samples[i]), shuffledMoves.push_back(set.moves[i]);
  shortenClosePairs(set.samples, set.moves, kDensity);
  shortenClosePairs(shuffled, shuffledMoves, kDensity);
  for (size_t k = 0; k < order.size(); ++k) {
    EXPECT_EQ(shuffled[k].position.x, set.samples[order[k]].position.x);
    EXPECT_EQ(shuffled[k].position.y, set.samples[order[k]].position.y);
  }
}

// What the streamed run relies on: a band given the points within the rule's reach
// of its rows gets, for its own points, exactly the whole set's outcome. Without
// the halo some band point differs (the rule does reach beyond a point's neighbours).
TEST(PairShortening, ABandWithThePointsWithinReachGetsTheWholeSetsOutcome) {
  const MovedSet set = movedSet(60, 3, 3);
  PairShortening rule;
  rule.largestSpacing = 12, rule.longestMove = 3;
  std::vector<Sample> whole = set.samples;
  shortenClosePairs(whole, set.moves, kDensity, rule);
  auto bandOutcomeDiffers = [&](double y0, double y1, double reach) {
    std::vector<Sample> band;
    std::vector<TableMove> moves;
    std::vector<size_t> index;
    for (size_t i = 0; i < set.samples.size(); ++i)
      if (set.sampled[i].y >= y0 - reach && set.sampled[i].y < y1 + reach)
        band.push_back(set.samples[i]), moves.push_back(set.moves[i]), index.push_back(i);
    shortenClosePairs(band, moves, kDensity, rule);
    size_t differ = 0;
    for (size_t k = 0; k < band.size(); ++k) {
      const double y = set.sampled[index[k]].y;
      if (y < y0 || y >= y1) continue;
      if (band[k].position.x != whole[index[k]].position.x || band[k].position.y != whole[index[k]].position.y) ++differ;
    }
    return differ;
  };
  const double reach = pairShorteningReach(rule);
  EXPECT_DOUBLE_EQ(reach, 3 * (0.6 * 12 + 2 * 3));
  for (double y0 : {0.0, 37.0, 101.5, 200.0}) EXPECT_EQ(bandOutcomeDiffers(y0, y0 + 23, reach), 0u) << y0;
  size_t differ = 0;
  for (double y0 = 20; y0 < 260; y0 += 7) differ += bandOutcomeDiffers(y0, y0 + 3, 0);
  EXPECT_GT(differ, 0u) << "without the halo the bands should differ somewhere";
}

// A streamed band reads the rows within the reach: a few hundred at most, even
// when the points are few and far apart.
TEST(PairShortening, TheRuleForARunCapsTheReach) {
  const PairShortening many = pairShorteningFor(20000, 512.0 * 512);
  EXPECT_NEAR(many.largestSpacing, 4 * hexagonalSpacing(20000 / (512.0 * 512)), 1e-12);
  EXPECT_NEAR(many.probeDistance, hexagonalSpacing(20000 / (512.0 * 512)), 1e-12);
  const PairShortening few = pairShorteningFor(10, 40000.0 * 30000);
  EXPECT_EQ(few.largestSpacing, 32);
  EXPECT_EQ(few.longestMove, 16);
  EXPECT_LE(pairShorteningReach(few), 3 * (0.6 * 32 + 2 * 16));
  EXPECT_TRUE(std::isinf(pairShorteningReach(PairShortening{})));
}

TEST(PairShortening, PointsAboveTheCapsTakeNoPart) {
  Sample a, b;
  a.importance = b.importance = 1;
  const Vec2 sa{10, 10}, sb{14, 10};
  a.position = {11.5, 10}, b.position = {12.5, 10};  // moves of 1.5
  std::vector<Sample> pair{a, b};
  PairShortening rule;
  rule.longestMove = 1.4;
  EXPECT_EQ(shortenClosePairs(pair, {tableMove(sa, a.position), tableMove(sb, b.position)}, kDensity, rule), 0u);
  EXPECT_EQ(pair[0].position.x, 11.5);
  rule.longestMove = 1.6, rule.largestSpacing = 3.9;  // the spacing is 4
  EXPECT_EQ(shortenClosePairs(pair, {tableMove(sa, a.position), tableMove(sb, b.position)}, kDensity, rule), 0u);
}

}  // namespace
}  // namespace stipple
