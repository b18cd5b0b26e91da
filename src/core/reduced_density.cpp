#include "core/reduced_density.hpp"

#include <algorithm>
#include <cmath>

namespace stipple {

int relaxationReduction(size_t massivePixels, size_t points) {
  if (points == 0) return 1;
  const double perPoint = static_cast<double>(massivePixels) / static_cast<double>(points);
  const double side = std::floor(std::sqrt(perPoint / kReducedPixelsPerPoint));
  return static_cast<int>(std::clamp(side, 1.0, 65536.0));
}

size_t massivePixels(ImportanceView density) {
  size_t count = 0;
  for (int y = 0; y < density.height; ++y) {
    const float* row = density.data + static_cast<std::ptrdiff_t>(y) * density.stride;
    for (int x = 0; x < density.width; ++x) count += row[x] > 0;
  }
  return count;
}

ReducedDensity boxReduce(ImportanceView density, int factor) {
  ReducedDensity reduced;
  if (density.empty() || factor < 1) return reduced;
  reduced.factor = factor;
  reduced.width = (density.width + factor - 1) / factor;
  reduced.height = (density.height + factor - 1) / factor;
  reduced.pixels.assign(static_cast<size_t>(reduced.width) * reduced.height, 0.0f);
  const double perArea = 1.0 / (static_cast<double>(factor) * factor);
  std::vector<double> sums(static_cast<size_t>(reduced.width));
  for (int cy = 0; cy < reduced.height; ++cy) {
    std::fill(sums.begin(), sums.end(), 0.0);
    const int yEnd = std::min(density.height, (cy + 1) * factor);
    for (int y = cy * factor; y < yEnd; ++y) {
      const float* row = density.data + static_cast<std::ptrdiff_t>(y) * density.stride;
      for (int x = 0; x < density.width; ++x) sums[static_cast<size_t>(x / factor)] += row[x];
    }
    float* out = &reduced.pixels[static_cast<size_t>(cy) * reduced.width];
    for (int cx = 0; cx < reduced.width; ++cx) out[cx] = static_cast<float>(sums[static_cast<size_t>(cx)] * perArea);
  }
  return reduced;
}

RelaxReport relaxSamplesReduced(ImportanceView density, std::vector<Sample>& samples, const RelaxOptions& options) {
  if (options.iterations <= 0 || samples.empty() || density.empty()) return {};
  // Counting costs a pass over the map: only when even every pixel would allow a reduction.
  const size_t all = static_cast<size_t>(density.width) * density.height;
  const int factor = relaxationReduction(all, samples.size()) > 1
                         ? relaxationReduction(massivePixels(density), samples.size())
                         : 1;
  if (factor == 1) return relaxSamples(density, samples, options);
  const ReducedDensity reduced = boxReduce(density, factor);
  const double f = factor;
  // Rounding of x / f could reach the reduced map's edge, outside it.
  const double coarseX = std::nextafter(static_cast<double>(reduced.width), 0.0);
  const double coarseY = std::nextafter(static_cast<double>(reduced.height), 0.0);
  std::vector<Vec2> points;
  points.reserve(samples.size());
  for (const Sample& s : samples)
    points.push_back({std::min(s.position.x / f, coarseX), std::min(s.position.y / f, coarseY)});
  RelaxReport report = relaxPoints(reduced.view(), points, options);
  // A coarse pixel on the right or bottom edge may reach past the map: points stay inside it.
  const double maxX = std::nextafter(static_cast<double>(density.width), 0.0);
  const double maxY = std::nextafter(static_cast<double>(density.height), 0.0);
  for (size_t i = 0; i < samples.size(); ++i) {
    const Vec2 p{std::min(points[i].x * f, maxX), std::min(points[i].y * f, maxY)};
    samples[i].position = p;
    samples[i].importance = density.at(static_cast<int>(p.x), static_cast<int>(p.y));
  }
  return report;
}

}  // namespace stipple
