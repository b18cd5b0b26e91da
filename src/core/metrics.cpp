#include "core/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/point_grid.hpp"

namespace stipple {

double hexagonalSpacing(double density) { return std::sqrt(2 / (std::sqrt(3.0) * density)); }

namespace {

// Distance from points[self] to its nearest other point (infinity if alone),
// ring by ring of the grid's cells about it.
double nearestDistance(const PointGrid& grid, const std::vector<Vec2>& points, size_t self) {
  const Vec2 p = points[self];
  const int cx = grid.column(p.x), cy = grid.row(p.y);
  double best2 = std::numeric_limits<double>::infinity();
  auto visit = [&](uint32_t j) {
    if (j == self) return;
    const Vec2 d = points[j] - p;
    best2 = std::min(best2, dot(d, d));
  };
  const int maxRing = std::max(grid.columns(), grid.rows());
  for (int ring = 0; ring <= maxRing; ++ring) {
    for (int y = cy - ring; y <= cy + ring; ++y)
      for (int x = cx - ring; x <= cx + ring; ++x)
        if (std::max(std::abs(x - cx), std::abs(y - cy)) == ring) grid.forEachInCell(x, y, visit);
    // Every cell beyond this ring is at least ring · cell away.
    const double reach = ring * grid.cell();
    if (best2 <= reach * reach) break;
  }
  return std::sqrt(best2);
}

PointGrid gridOf(const std::vector<Vec2>& points, Rect domain, double cell) {
  return PointGrid(points.size(), [&](size_t i) { return points[i]; }, domain, cell);
}

double distanceToBorder(Vec2 p, Rect r) { return std::min({p.x - r.x0, r.x1 - p.x, p.y - r.y0, r.y1 - p.y}); }

}  // namespace

NearestNeighbourStats nearestNeighbourRho(const std::vector<Vec2>& points, Rect domain, double borderSpacings) {
  const double area = domain.width() * domain.height();
  const double density = area > 0 ? static_cast<double>(points.size()) / area : 0;
  return nearestNeighbourRho(points, domain, std::vector<double>(points.size(), density), borderSpacings);
}

NearestNeighbourStats nearestNeighbourRho(const std::vector<Vec2>& points, Rect domain,
                                          const std::vector<double>& localDensity, double borderSpacings) {
  NearestNeighbourStats stats;
  if (points.size() < 2) return stats;
  const double area = domain.width() * domain.height();
  const PointGrid grid = gridOf(points, domain, hexagonalSpacing(static_cast<double>(points.size()) / area));
  double sum = 0;
  stats.rhoMin = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < points.size(); ++i) {
    if (!(localDensity[i] > 0)) continue;
    const double spacing = hexagonalSpacing(localDensity[i]);
    if (distanceToBorder(points[i], domain) < borderSpacings * spacing) continue;
    const double rho = nearestDistance(grid, points, i) / spacing;
    stats.rhoMin = std::min(stats.rhoMin, rho);
    sum += rho;
    ++stats.measured;
  }
  if (stats.measured == 0) return NearestNeighbourStats{};
  stats.rhoAvg = sum / static_cast<double>(stats.measured);
  return stats;
}

std::array<double, 4> edgeBandDensity(const std::vector<Vec2>& points, Rect domain, double bandWidth) {
  std::array<double, 4> inBand{};
  size_t inside = 0;
  for (const Vec2 p : points) {
    if (!domain.contains(p)) continue;
    ++inside;
    if (p.y < domain.y0 + bandWidth) ++inBand[0];
    if (p.y >= domain.y1 - bandWidth) ++inBand[1];
    if (p.x < domain.x0 + bandWidth) ++inBand[2];
    if (p.x >= domain.x1 - bandWidth) ++inBand[3];
  }
  const double density = static_cast<double>(inside) / (domain.width() * domain.height());
  const double lengths[4] = {domain.width(), domain.width(), domain.height(), domain.height()};
  std::array<double, 4> ratio{};
  for (size_t e = 0; e < 4; ++e) ratio[e] = inside == 0 ? 0 : inBand[e] / (density * bandWidth * lengths[e]);
  return ratio;
}

std::vector<double> densityFromImportance(const std::vector<Vec2>& points, const ImportanceView& importance) {
  double integral = 0;
  for (int y = 0; y < importance.height; ++y)
    for (int x = 0; x < importance.width; ++x) integral += importance.at(x, y);
  std::vector<double> density(points.size(), 0);
  if (!(integral > 0)) return density;
  const double perUnitImportance = static_cast<double>(points.size()) / integral;
  for (size_t i = 0; i < points.size(); ++i) {
    const int x = static_cast<int>(std::floor(points[i].x)), y = static_cast<int>(std::floor(points[i].y));
    if (x >= 0 && y >= 0 && x < importance.width && y < importance.height)
      density[i] = perUnitImportance * importance.at(x, y);
  }
  return density;
}

namespace {

// The map blurred with a Gaussian of this σ (truncated at 3σ), renormalised at
// the border so that a constant map stays constant.
std::vector<double> gaussianBlurred(const ImportanceView& map, double sigma) {
  const int w = map.width, h = map.height, radius = std::max(1, static_cast<int>(std::ceil(3 * sigma)));
  std::vector<double> kernel(static_cast<size_t>(2 * radius + 1));
  for (int t = -radius; t <= radius; ++t) kernel[static_cast<size_t>(t + radius)] = std::exp(-0.5 * t * t / (sigma * sigma));
  auto blurLine = [&](auto value, int n, auto store) {
    for (int i = 0; i < n; ++i) {
      double sum = 0, weight = 0;
      for (int t = std::max(-radius, -i); t <= std::min(radius, n - 1 - i); ++t) {
        const double k = kernel[static_cast<size_t>(t + radius)];
        sum += k * value(i + t);
        weight += k;
      }
      store(i, sum / weight);
    }
  };
  std::vector<double> rows(static_cast<size_t>(w) * h), out(rows.size());
  for (int y = 0; y < h; ++y)
    blurLine([&](int x) { return static_cast<double>(map.at(x, y)); }, w,
             [&](int x, double v) { rows[static_cast<size_t>(y) * w + x] = v; });
  for (int x = 0; x < w; ++x)
    blurLine([&](int y) { return rows[static_cast<size_t>(y) * w + x]; }, h,
             [&](int y, double v) { out[static_cast<size_t>(y) * w + x] = v; });
  return out;
}

// The `share` of the candidates with the largest (or smallest) key; ties by index.
std::vector<size_t> extremeShare(const std::vector<size_t>& candidates, const std::vector<double>& key, double share,
                                 bool largest) {
  std::vector<size_t> sorted = candidates;
  const auto count = static_cast<size_t>(std::llround(share * static_cast<double>(sorted.size())));
  auto before = [&](size_t a, size_t b) {
    if (key[a] != key[b]) return largest ? key[a] > key[b] : key[a] < key[b];
    return a < b;
  };
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(std::min(count, sorted.size())),
                   sorted.end(), before);
  sorted.resize(std::min(count, sorted.size()));
  return sorted;
}

}  // namespace

ClosePairStats closePairsWhereDensityChanges(const std::vector<Vec2>& points, const ImportanceView& importance,
                                             const ClosePairOptions& options) {
  ClosePairStats stats;
  if (points.size() < 2 || importance.empty()) return stats;
  const int w = importance.width, h = importance.height;
  const Rect domain{0, 0, static_cast<double>(w), static_cast<double>(h)};
  const double meanSpacing = hexagonalSpacing(static_cast<double>(points.size()) / (domain.width() * domain.height()));
  stats.blurSigma = std::max(0.5, options.blurSpacings * meanSpacing);
  const std::vector<double> blurred = gaussianBlurred(importance, stats.blurSigma);
  double integral = 0;
  for (double v : blurred) integral += v;
  if (!(integral > 0)) return stats;
  auto value = [&](int x, int y) {
    return blurred[static_cast<size_t>(std::clamp(y, 0, h - 1)) * w + std::clamp(x, 0, w - 1)];
  };

  const PointGrid grid = gridOf(points, domain, meanSpacing);
  std::vector<double> rho(points.size(), 0), steepness(points.size(), 0);
  std::vector<size_t> measured;
  for (size_t i = 0; i < points.size(); ++i) {
    if (!domain.contains(points[i])) continue;
    const int x = static_cast<int>(points[i].x), y = static_cast<int>(points[i].y);
    const double density = static_cast<double>(points.size()) * value(x, y) / integral;
    if (!(density > 0)) continue;
    const double spacing = hexagonalSpacing(density);
    if (distanceToBorder(points[i], domain) < options.borderSpacings * spacing) continue;
    rho[i] = nearestDistance(grid, points, i) / spacing;
    steepness[i] = std::hypot(value(x + 1, y) - value(x - 1, y), value(x, y + 1) - value(x, y - 1)) / 2;
    measured.push_back(i);
  }
  auto countClose = [&](const std::vector<size_t>& group, size_t& count, size_t& close, double& fraction) {
    count = group.size();
    close = static_cast<size_t>(std::count_if(group.begin(), group.end(), [&](size_t i) { return rho[i] < options.closeRho; }));
    fraction = count > 0 ? static_cast<double>(close) / static_cast<double>(count) : 0;
  };
  countClose(extremeShare(measured, steepness, options.steepShare, true), stats.steepCount, stats.steepClose,
             stats.steepFraction);
  countClose(extremeShare(measured, steepness, options.flatShare, false), stats.flatCount, stats.flatClose,
             stats.flatFraction);
  return stats;
}

std::vector<Vec2> cropToUnitSquare(const std::vector<Vec2>& points, Rect window) {
  std::vector<Vec2> out;
  const double size = window.width();
  for (const Vec2& p : points)
    if (window.contains(p)) out.push_back({(p.x - window.x0) / size, (p.y - window.y0) / size});
  return out;
}

namespace {

// Σ_j exp(−2πi k·x_j) for kx in [0, K], ky in [−K, K], as real and imaginary
// parts, row-major by kx. Separable: exp(−2πi(kx·x + ky·y)) = ex(kx) · ey(ky),
// each a power of one phasor, so no trigonometry inside the double loop.
struct FourierSums {
  int maxFrequency;
  std::vector<double> re, im;
  std::vector<double> exRe, exIm, eyRe, eyIm;  // per-point phasor powers, reused

  explicit FourierSums(int k)
      : maxFrequency(k), re(size(), 0), im(size(), 0), exRe(k + 1), exIm(k + 1), eyRe(2 * k + 1), eyIm(2 * k + 1) {}
  size_t size() const { return static_cast<size_t>(maxFrequency + 1) * (2 * maxFrequency + 1); }

  void add(Vec2 p) {
    const int k = maxFrequency, width = 2 * k + 1;
    powersOf(p.x, 0, exRe, exIm);
    powersOf(p.y, -k, eyRe, eyIm);
    for (int kx = 0; kx <= k; ++kx) {
      const double ar = exRe[kx], ai = exIm[kx];
      double* rowRe = &re[static_cast<size_t>(kx) * width];
      double* rowIm = &im[static_cast<size_t>(kx) * width];
      for (int j = 0; j < width; ++j) {
        rowRe[j] += ar * eyRe[j] - ai * eyIm[j];
        rowIm[j] += ar * eyIm[j] + ai * eyRe[j];
      }
    }
  }

  // out[j] = exp(−2πi (first + j) t), by recurrence from exact start values.
  static void powersOf(double t, int first, std::vector<double>& outRe, std::vector<double>& outIm) {
    const double stepRe = std::cos(-2 * kPi * t), stepIm = std::sin(-2 * kPi * t);
    double r = std::cos(-2 * kPi * t * first), i = std::sin(-2 * kPi * t * first);
    for (size_t j = 0; j < outRe.size(); ++j) {
      outRe[j] = r;
      outIm[j] = i;
      const double nr = r * stepRe - i * stepIm;
      i = r * stepIm + i * stepRe;
      r = nr;
    }
  }
};

}  // namespace

RadialSpectrum radialSpectrum(const std::vector<std::vector<Vec2>>& unitSquareSets, int maxFrequency) {
  RadialSpectrum spectrum;
  const int k = maxFrequency, width = 2 * k + 1;
  std::vector<double> power(static_cast<size_t>(k + 1) * width, 0);
  size_t sets = 0;
  for (const auto& set : unitSquareSets) {
    if (set.empty()) continue;
    FourierSums sums(k);
    for (const Vec2& p : set) sums.add(p);
    const double n = static_cast<double>(set.size());
    for (size_t i = 0; i < power.size(); ++i) power[i] += (sums.re[i] * sums.re[i] + sums.im[i] * sums.im[i]) / n;
    spectrum.meanCount += n;
    ++sets;
  }
  if (sets == 0 || k < 1) return spectrum;
  spectrum.meanCount /= static_cast<double>(sets);
  // Rings of |k| over the half plane kx > 0 or (kx = 0, ky > 0): P(−k) = P(k) for real points.
  std::vector<double> sum(k + 1, 0), sumSquares(k + 1, 0), count(k + 1, 0);
  for (int kx = 0; kx <= k; ++kx)
    for (int ky = -k; ky <= k; ++ky) {
      if (kx == 0 && ky <= 0) continue;
      const auto ring = static_cast<size_t>(std::lround(std::hypot(kx, ky)));
      if (ring > static_cast<size_t>(k)) continue;
      const double p = power[static_cast<size_t>(kx) * width + (ky + k)] / static_cast<double>(sets);
      sum[ring] += p;
      sumSquares[ring] += p * p;
      count[ring] += 1;
    }
  const double nyquistScale = std::sqrt(spectrum.meanCount) / 2;
  for (int r = 1; r <= k; ++r) {
    const double mean = sum[r] / count[r];
    const double variance = std::max(0.0, sumSquares[r] / count[r] - mean * mean);
    spectrum.frequency.push_back(r / nyquistScale);
    spectrum.power.push_back(mean);
    spectrum.anisotropyDb.push_back(mean > 0 ? 10 * std::log10(variance / (mean * mean)) : 0);
  }
  return spectrum;
}

}  // namespace stipple
