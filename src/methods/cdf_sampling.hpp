#pragma once
// Baselines that sample the cumulative density of a map: white noise,
// jittered strata and a Halton sequence, each pushed through the same inverse CDF.
#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.hpp"

namespace stipple {

// The inverse of the map's cumulative density (rows first, then columns
// within the row), for a density constant on each pixel: (u, v) in [0,1)²
// goes to a point whose probability density is proportional to the map.
class InverseCdf {
 public:
  explicit InverseCdf(const cv::Mat& density);  // CV_32FC1, >= 0, not all zero
  Vec2 operator()(double u, double v) const;
  double total() const { return rowCdf_.back(); }

 private:
  int width_ = 0;
  std::vector<double> rowCdf_;     // height + 1 entries, from 0 to the total
  std::vector<double> columnCdf_;  // height x (width + 1), each row from 0 to its row's sum
};

// Exactly `count` points; the same seed gives the same points.
std::vector<Vec2> whiteNoiseCdfPoints(const InverseCdf& cdf, size_t count, uint32_t seed);
// One jittered point in each of `count` cells of a grid over [0,1)² (a k x k
// grid, k = ceil(√count), of which `count` cells are chosen at random when count is not a square).
std::vector<Vec2> stratifiedCdfPoints(const InverseCdf& cdf, size_t count, uint32_t seed);
// The first `count` points of the Halton sequence in bases 2 and 3 (from index 1).
std::vector<Vec2> haltonCdfPoints(const InverseCdf& cdf, size_t count);

// The radical inverse of `index` in `base`: digits mirrored about the point.
double radicalInverse(uint64_t index, unsigned base);

}  // namespace stipple
