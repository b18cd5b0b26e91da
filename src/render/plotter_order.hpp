#pragma once
// A short drawing order for a pen plotter: the pen-up tour from the home
// corner through every mark and back, as a travelling-salesman heuristic that
// scales to 10^5 marks: a nearest-neighbour tour over a uniform grid, then
// 2-opt and Or-opt moves restricted to each point's nearest neighbours, with
// don't-look bits, until no move improves or the time limit is reached.
#include <cstddef>
#include <vector>

#include "core/geometry.hpp"

namespace stipple {

struct TourOptions {
  double timeLimitSeconds = 4;
  int neighbours = 10;  // candidate list length per point
};

struct TourResult {
  std::vector<size_t> order;  // every index of `points` exactly once
  bool converged = false;     // no improving move left (else: stopped by the time limit)
};

TourResult plotterOrder(const std::vector<Vec2>& points, Vec2 home, const TourOptions& options = {});

// Length of home -> points[order[0]] -> ... -> points[order.back()] -> home.
double tourLength(const std::vector<Vec2>& points, const std::vector<size_t>& order, Vec2 home);

}  // namespace stipple
