#include "core/pair_shortening.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/metrics.hpp"
#include "core/point_grid.hpp"

namespace stipple {

namespace {

// The smallest rectangle that holds the `count` points position(i).
template <class Position>
Rect boundsOf(size_t count, Position&& position) {
  Vec2 low = position(0), high = low;
  for (size_t i = 1; i < count; ++i) {
    const Vec2 p = position(i);
    low = {std::min(low.x, p.x), std::min(low.y, p.y)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y)};
  }
  return {low.x, low.y, high.x, high.y};
}

// The smallest f in [0, 1] with |a + f·b| = d, given |a| > d > |a + b|.
double fractionAtDistance(Vec2 a, Vec2 b, double d) {
  const double bb = dot(b, b), ab = dot(a, b), excess = dot(a, a) - d * d;
  const double root = (-ab - std::sqrt(std::max(0.0, ab * ab - bb * excess))) / bb;
  return std::clamp(root, 0.0, 1.0);
}

// A cell of about the separation at the points' mean spacing, and no more cells
// than half the points (the grid costs 4 bytes a cell).
double cellSize(const std::vector<Sample>& samples, const std::vector<float>& spacing, double separation) {
  double sum = 0;
  for (float s : spacing) sum += s;
  const Rect bounds = boundsOf(samples.size(), [&](size_t i) { return samples[i].position; });
  const double count = static_cast<double>(samples.size());
  const double area = (bounds.width() + 1) * (bounds.height() + 1);
  return std::max(separation * sum / count, std::sqrt(2 * area / count));
}

// The mean importance at p and 8 probes `distance` about it, inside the map.
double probedMean(const ImportanceView& map, Vec2 p, double distance) {
  double sum = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = std::clamp(static_cast<int>(p.x + dx * distance), 0, map.width - 1);
      const int y = std::clamp(static_cast<int>(p.y + dy * distance), 0, map.height - 1);
      sum += map.at(x, y);
    }
  return sum / 9;
}

}  // namespace

TableMove tableMove(Vec2 sampled, Vec2 corrected) {
  return {static_cast<float>(corrected.x - sampled.x), static_cast<float>(corrected.y - sampled.y)};
}

size_t shortenClosePairs(std::vector<Sample>& samples, const std::vector<TableMove>& moves,
                         double densityPerImportance, const PairShortening& options, const ImportanceView* map,
                         std::vector<float>* shares) {
  const size_t n = samples.size();
  if (n < 2) return 0;
  std::vector<float> spacing(n), kept(n, 1.0f), factor(n);
  auto moveOf = [&](size_t i) { return Vec2{moves[i][0], moves[i][1]}; };
  auto sampledAt = [&](size_t i) { return samples[i].position - moveOf(i); };
  // Spacing 0 marks a point that takes no part: none of its own, or above the caps.
  for (size_t i = 0; i < n; ++i) {
    const double importance = map ? std::min<double>(samples[i].importance,
                                                     probedMean(*map, sampledAt(i), options.probeDistance))
                                  : samples[i].importance;
    const double density = densityPerImportance * importance;
    const double own = density > 0 ? hexagonalSpacing(density) : 0;
    const bool takesPart = own <= options.largestSpacing && length(moveOf(i)) <= options.longestMove;
    spacing[i] = takesPart ? static_cast<float>(own) : 0.0f;
  }
  // Where a point is now: its corrected position, less the part of its move it gave up.
  auto position = [&](size_t i) {
    return kept[i] == 1 ? samples[i].position : samples[i].position - (1.0 - kept[i]) * moveOf(i);
  };
  // The pair's rule, the same for (i, j) and (j, i) to the bit: every term changes sign.
  auto shortenPair = [&](size_t i, size_t j, Vec2 here) {
    const Vec2 gap = here - position(j);
    const Vec2 sampledGap = sampledAt(i) - sampledAt(j);
    const double d = std::min(options.separation * std::max(spacing[i], spacing[j]), 0.999 * length(sampledGap));
    if (dot(gap, gap) >= d * d) return;
    const auto f = static_cast<float>(fractionAtDistance(sampledGap, gap - sampledGap, d));
    factor[i] = std::min(factor[i], f), factor[j] = std::min(factor[j], f);
  };
  const double cell = cellSize(samples, spacing, options.separation);
  const double widest = options.separation * *std::max_element(spacing.begin(), spacing.end());
  std::vector<uint32_t> shortenedLastRound;
  for (int round = 0; round < options.rounds; ++round) {
    const PointGrid grid(n, position, boundsOf(n, position), cell);
    std::fill(factor.begin(), factor.end(), 1.0f);
    if (round == 0) {
      // Every close pair is found from its point with the larger spacing, whose disc holds the other.
      for (size_t i = 0; i < n; ++i) {
        if (spacing[i] == 0) continue;
        const Vec2 here = position(i);
        grid.forEachNear(here, options.separation * spacing[i], [&](uint32_t j) {
          if (j != i && spacing[j] != 0 && (spacing[j] < spacing[i] || (spacing[j] == spacing[i] && j > i)))
            shortenPair(i, j, here);
        });
      }
    } else {
      // A pair can be close now only if one of its points was shortened in the last
      // round: the others are where they were when no pair of them was close.
      for (uint32_t i : shortenedLastRound) {
        const Vec2 here = position(i);
        grid.forEachNear(here, widest, [&](uint32_t j) {
          if (j != i && spacing[j] != 0) shortenPair(i, j, here);
        });
      }
    }
    shortenedLastRound.clear();
    for (size_t i = 0; i < n; ++i)
      if (factor[i] < 1) kept[i] *= factor[i], shortenedLastRound.push_back(static_cast<uint32_t>(i));
    if (shortenedLastRound.empty()) break;
  }
  size_t shortened = 0;
  for (size_t i = 0; i < n; ++i)
    if (kept[i] < 1) {
      samples[i].position = position(i), ++shortened;
      if (shares) (*shares)[i] *= kept[i];
    }
  return shortened;
}

namespace {
// Measured on twelve photos (docs/relaxation.md, section 8): no change in any
// printed figure from no caps; 3 and 1.5 gave the same. The caps in pixels keep
// a streamed band's halo within a few hundred rows when the points are few.
constexpr double kSpacingCap = 4, kMoveCap = 2, kCapPixels = 32;
}  // namespace

PairShortening pairShorteningFor(size_t points, double area) {
  PairShortening options;
  if (points == 0 || !(area > 0)) return options;
  const double mean = hexagonalSpacing(static_cast<double>(points) / area);
  options.largestSpacing = std::min(kSpacingCap * mean, kCapPixels);
  options.longestMove = std::min(kMoveCap * mean, kCapPixels / 2);
  options.probeDistance = std::min(mean, kCapPixels);
  return options;
}

double largestPairShorteningReach() {
  PairShortening options;
  options.largestSpacing = kCapPixels, options.longestMove = kCapPixels / 2;
  return pairShorteningReach(options);
}

// A pair interacts only when its sampled points are within separation × spacing
// plus both moves; a round carries an outcome one such step further.
double pairShorteningReach(const PairShortening& options) {
  return options.rounds * (options.separation * options.largestSpacing + 2 * options.longestMove);
}

}  // namespace stipple
