#include "methods/cdf_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "methods/ordered_dither.hpp"

namespace stipple {

namespace {

// The position in [0, n) where a piecewise-linear CDF (n + 1 knots) reaches `target`.
double invertPiecewiseLinear(const double* cdf, int n, double target) {
  const double* knot = std::upper_bound(cdf + 1, cdf + n + 1, target);
  const int cell = std::min(static_cast<int>(knot - cdf) - 1, n - 1);
  const double mass = cdf[cell + 1] - cdf[cell];
  const double within = mass > 0 ? (target - cdf[cell]) / mass : 0.5;
  return cell + std::clamp(within, 0.0, std::nextafter(1.0, 0.0));
}

}  // namespace

InverseCdf::InverseCdf(const cv::Mat& density) : width_(density.cols) {
  CV_Assert(density.type() == CV_32FC1 && !density.empty());
  rowCdf_.assign(static_cast<size_t>(density.rows) + 1, 0.0);
  columnCdf_.assign(static_cast<size_t>(density.rows) * (width_ + 1), 0.0);
  for (int y = 0; y < density.rows; ++y) {
    double* row = &columnCdf_[static_cast<size_t>(y) * (width_ + 1)];
    for (int x = 0; x < width_; ++x) row[x + 1] = row[x] + std::max(0.0f, density.at<float>(y, x));
    rowCdf_[static_cast<size_t>(y) + 1] = rowCdf_[static_cast<size_t>(y)] + row[width_];
  }
  if (!(total() > 0)) throw std::invalid_argument("InverseCdf: the density is zero everywhere");
}

Vec2 InverseCdf::operator()(double u, double v) const {
  const int rows = static_cast<int>(rowCdf_.size()) - 1;
  const double y = invertPiecewiseLinear(rowCdf_.data(), rows, v * total());
  const double* row = &columnCdf_[static_cast<size_t>(y) * (width_ + 1)];
  return {invertPiecewiseLinear(row, width_, u * row[width_]), y};
}

std::vector<Vec2> whiteNoiseCdfPoints(const InverseCdf& cdf, size_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Vec2> points(count);
  for (Vec2& p : points) {
    const double u = unitInterval(static_cast<uint32_t>(rng()));
    p = cdf(u, unitInterval(static_cast<uint32_t>(rng())));
  }
  return points;
}

std::vector<Vec2> stratifiedCdfPoints(const InverseCdf& cdf, size_t count, uint32_t seed) {
  const auto k = static_cast<size_t>(std::ceil(std::sqrt(static_cast<double>(count))));
  std::vector<size_t> cells(k * k);
  std::iota(cells.begin(), cells.end(), size_t{0});
  std::mt19937 rng(seed);
  // A partial Fisher–Yates shuffle picks `count` distinct cells.
  for (size_t i = 0; i < count && i + 1 < cells.size(); ++i)
    std::swap(cells[i], cells[i + rng() % (cells.size() - i)]);
  std::vector<Vec2> points(count);
  for (size_t i = 0; i < count; ++i) {
    const double cx = static_cast<double>(cells[i] % k), cy = static_cast<double>(cells[i] / k);
    const double u = (cx + unitInterval(static_cast<uint32_t>(rng()))) / static_cast<double>(k);
    points[i] = cdf(u, (cy + unitInterval(static_cast<uint32_t>(rng()))) / static_cast<double>(k));
  }
  return points;
}

double radicalInverse(uint64_t index, unsigned base) {
  double result = 0, digitWeight = 1.0 / base;
  for (; index > 0; index /= base, digitWeight /= base) result += static_cast<double>(index % base) * digitWeight;
  return result;
}

std::vector<Vec2> haltonCdfPoints(const InverseCdf& cdf, size_t count) {
  std::vector<Vec2> points(count);
  for (size_t i = 0; i < count; ++i) points[i] = cdf(radicalInverse(i + 1, 2), radicalInverse(i + 1, 3));
  return points;
}

}  // namespace stipple
