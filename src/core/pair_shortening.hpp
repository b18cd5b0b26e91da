#pragma once
// The table's moves shortened pair by pair where they would make a close pair
// (docs/relaxation.md, section 8, "Pair by pair").
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "core/importance_view.hpp"
#include "core/sampler.hpp"

namespace stipple {

struct PairShortening {
  double separation = 0.6;  // of the pair's larger local spacing
  int rounds = 3;           // Jacobi rounds: each reads only the previous one
  // Points with a larger spacing or move take no part (they keep their move and
  // are no one's neighbour): what bounds how far a point's outcome reaches.
  double largestSpacing = std::numeric_limits<double>::infinity();
  double longestMove = std::numeric_limits<double>::infinity();
  // A point's spacing is the larger of its own importance's and that of the mean
  // importance of 3 x 3 probes this far apart about where it was sampled (about
  // the metric's blur: docs/quality-metrics.md), when a map is given.
  double probeDistance = 0;
};

// The rule for `points` points on `area` pixels, in memory or streamed alike: points
// with a spacing up to 4 mean spacings (and 32 pixels) and a move up to 2 (and
// 16 pixels) take part; the probes are a mean spacing (up to 32 pixels) apart.
PairShortening pairShorteningFor(size_t points, double area);

// A point's move by the table (corrected − sampled), in floats: a point costs
// 8 bytes more while its pairs are shortened, and no more is kept.
using TableMove = std::array<float, 2>;
TableMove tableMove(Vec2 sampled, Vec2 corrected);

// `samples` are at their corrected positions; the point was sampled at its
// position − moves[i] and its local spacing is the hexagonal lattice's at
// densityPerImportance × its importance points a pixel. Every pair that ends
// closer than d = min(separation × the larger of the two spacings, 0.999 × the
// sampled distance) has both moves shortened to the fraction at which the pair
// is d apart, each point keeping the smallest fraction over its close pairs.
// Every point of a round is updated at once, so the result does not depend on
// the points' order; a pair sampled closer than d may not come closer; a point
// stays on the segment from sampled to corrected, and one with no close pair
// keeps its corrected position bit for bit. Returns how many were shortened.
// With `shares` (one a point), each is multiplied by the fraction of its move
// the point kept.
size_t shortenClosePairs(std::vector<Sample>& samples, const std::vector<TableMove>& moves,
                         double densityPerImportance, const PairShortening& options = {},
                         const ImportanceView* map = nullptr, std::vector<float>* shares = nullptr);

// How far apart two sampled positions may be and one still change the other's
// outcome: a band given the points within this of its rows gets its own points'
// outcome exactly (infinite without the caps).
double pairShorteningReach(const PairShortening& options);
// The reach of pairShorteningFor's rule for any run: its caps in pixels bound it.
double largestPairShorteningReach();

}  // namespace stipple
