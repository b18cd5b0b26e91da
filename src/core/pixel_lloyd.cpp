#include "core/pixel_lloyd.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>

#include "core/fresh_memory.hpp"
#include "core/parallel_for.hpp"

namespace stipple {

namespace {

// Bucket side in mean point spacings: about one point per bucket keeps the
// candidate search short.
constexpr double kBucketSpacings = 1.0;

// Runs fn(band, slot) for every band, on up to `threads` threads; slot < threads
// names the calling thread's scratch. Which thread runs a band never matters.
template <class Fn>
void forEachBand(int bands, unsigned threads, Fn&& fn) {
  parallelForWithSlot(static_cast<size_t>(std::max(bands, 0)), threads,
                      [&fn](size_t band, unsigned slot) { fn(static_cast<int>(band), slot); });
}

double squared(double v) { return v * v; }

using Moments = PixelLloyd::Moments;

// Points per band of work: a fixed division of the sorted points, so the
// energy is summed in the same order for any thread count.
constexpr size_t kChunkPoints = 1024;

// Rows of the row sums per task of their build.
constexpr int kRowsPerTask = 16;

// The row sums are fresh memory on every relaxation: 2 MB aligned and advised
// for huge pages when large, one page fault maps 2 MB instead of 4 KB (on this
// project's virtual machine a 4 KB fault costs about 8 µs).
constexpr size_t kHugePage = size_t{1} << 21;
constexpr size_t kCacheLine = 64;

// What clipBelow returns when the line leaves out no vertex.
constexpr size_t kUncut = std::numeric_limits<size_t>::max();

// The convex polygon in[0 .. n) clipped to a · u ≤ c, into out (room for
// n + 1 vertices: a line cuts at most one vertex's worth in). `side` holds
// room for n values. Returns the clipped count and sets `farthest` to its
// largest |v|², or kUncut when no vertex lies beyond the line (out is then not
// written: the clip would return the polygon as it is). The same operations,
// in the same order, as clipping edge by edge: each vertex's a · v − c is
// computed once and reused.
size_t clipBelow(const Vec2* in, size_t n, double* side, Vec2* out, Vec2 a, double c, double& farthest) {
  bool cut = false;
  for (size_t i = 0; i < n; ++i) {
    side[i] = dot(a, in[i]) - c;
    cut |= side[i] > 0;
  }
  if (!cut) return kUncut;
  size_t count = 0;
  double r = 0;
  auto keep = [&](Vec2 v) {
    out[count++] = v;
    r = std::max(r, dot(v, v));
  };
  for (size_t i = 0; i < n; ++i) {
    const size_t j = i + 1 == n ? 0 : i + 1;
    const Vec2 p = in[i], q = in[j];
    const double fp = side[i], fq = side[j];
    if (fp <= 0) keep(p);
    if ((fp <= 0) != (fq <= 0)) keep(p + (fp / (fp - fq)) * (q - p));
  }
  farthest = r;
  return count;
}

}  // namespace

void PixelLloyd::RowSumsRelease::operator()(RowSums* sums) const {
  ::operator delete[](sums, std::align_val_t{alignment});
}

PixelLloyd::PixelLloyd(ImportanceView density, size_t pointCount, unsigned threads) : density_(density) {
  if (density.empty()) return;
  const size_t massive = buildRowSums(threads);
  const double count = static_cast<double>(std::max<size_t>(pointCount, 1));
  const double spacing = std::sqrt(static_cast<double>(std::max<size_t>(massive, 1)) / count);
  bucket_ = std::clamp(static_cast<int>(std::lround(kBucketSpacings * spacing)), 1,
                       std::max(density.width, density.height));
  gridWidth_ = (density.width + bucket_ - 1) / bucket_;
  gridHeight_ = (density.height + bucket_ - 1) / bucket_;
}

// The density w is constant on each pixel, so along a row ∫w, ∫w x, ∫w x²
// from the row's start are piecewise polynomials known from their values at
// the pixels' left sides. Rows are independent: bands of them are built on
// `threads`. Returns the count of pixels of non-zero importance.
size_t PixelLloyd::buildRowSums(unsigned threads) {
  // A row's count of non-zero pixels is a float, exact up to 2^24.
  if (density_.width > (1 << 24)) throw std::length_error("pixel Lloyd: rows longer than 2^24 pixels");
  const size_t width = static_cast<size_t>(density_.width);
  const size_t bytes = width * density_.height * sizeof(RowSums);
  const size_t alignment = bytes >= 2 * kHugePage ? kHugePage : kCacheLine;
  const size_t allocated = (bytes + alignment - 1) / alignment * alignment;
  // Not value-initialized: every element is written below.
  rowSums_ = {static_cast<RowSums*>(::operator new[](allocated, std::align_val_t{alignment})), {alignment}};
  adviseHugePages(rowSums_.get(), allocated);
  const int tasks = (density_.height + kRowsPerTask - 1) / kRowsPerTask;
  std::vector<size_t> massive(static_cast<size_t>(tasks), 0);
  parallelFor(static_cast<size_t>(tasks), threads, [&](size_t task) {
    const int rowEnd = std::min(density_.height, static_cast<int>(task + 1) * kRowsPerTask);
    for (int y = static_cast<int>(task) * kRowsPerTask; y < rowEnd; ++y) {
      double w = 0, wx = 0, wxx = 0;
      int area = 0;
      RowSums* row = &rowSums_[y * width];
      for (int x = 0; x < density_.width; ++x) {
        const float d = density_.at(x, y);
        row[x] = {w, wx, wxx, static_cast<float>(area), d};
        w += d;
        wx += d * (x + 0.5);
        wxx += d * (3.0 * x * x + 3.0 * x + 1) / 3;
        area += d > 0;
      }
      massive[task] += static_cast<size_t>(area);
    }
  });
  size_t total = 0;
  for (size_t m : massive) total += m;
  return total;
}

void PixelLloyd::buildBuckets(const std::vector<Vec2>& points) {
  const size_t buckets = static_cast<size_t>(gridWidth_) * gridHeight_;
  std::vector<uint32_t> bucketOf(points.size());
  bucketStart_.assign(buckets + 1, 0);
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec2 p = points[i];
    if (!(p.x >= 0 && p.x < density_.width && p.y >= 0 && p.y < density_.height))
      throw std::invalid_argument("pixel Lloyd: a point lies outside the map");
    const int bx = std::min(static_cast<int>(p.x) / bucket_, gridWidth_ - 1);
    const int by = std::min(static_cast<int>(p.y) / bucket_, gridHeight_ - 1);
    bucketOf[i] = static_cast<uint32_t>(by * gridWidth_ + bx);
    ++bucketStart_[bucketOf[i] + 1];
  }
  for (size_t b = 0; b < buckets; ++b) bucketStart_[b + 1] += bucketStart_[b];
  sorted_.resize(points.size());
  sortedIndex_.resize(points.size());
  std::vector<uint32_t> fill(bucketStart_.begin(), bucketStart_.end() - 1);
  for (size_t i = 0; i < points.size(); ++i) {  // stable: input order within a bucket
    const uint32_t k = fill[bucketOf[i]]++;
    sorted_[k] = points[i];
    sortedIndex_[k] = static_cast<uint32_t>(i);
  }
}

// The Voronoi cell of sorted point k inside the map, in coordinates relative
// to the point (into scratch.polygon[0 .. returned count), counter-clockwise
// as the map's corners (0,0), (W,0), (W,H), (0,H)): the map clipped by the
// bisectors with the points of the rings of buckets around it, until no
// farther ring can hold a point nearer than twice the cell's farthest corner.
// 0 if the cell is empty (a repeated point loses to the first in bucket order).
size_t PixelLloyd::cellOf(size_t k, Scratch& scratch) const {
  const Vec2 p = sorted_[k];
  std::vector<Vec2>* cell = &scratch.polygon;
  std::vector<Vec2>* clipped = &scratch.clipped;
  if (cell->size() < 4) cell->resize(4);
  (*cell)[0] = {-p.x, -p.y};
  (*cell)[1] = {density_.width - p.x, -p.y};
  (*cell)[2] = {density_.width - p.x, density_.height - p.y};
  (*cell)[3] = {-p.x, density_.height - p.y};
  size_t n = 4;
  double farthest = 0;  // the largest |v|² of the cell's vertices
  for (size_t i = 0; i < n; ++i) farthest = std::max(farthest, dot((*cell)[i], (*cell)[i]));
  double limit = 4 * farthest;  // (2 × the farthest corner)²
  const int cx = std::min(static_cast<int>(p.x) / bucket_, gridWidth_ - 1);
  const int cy = std::min(static_cast<int>(p.y) / bucket_, gridHeight_ - 1);
  const int maxRing = std::max(gridWidth_, gridHeight_);
  const double inf = std::numeric_limits<double>::infinity();
  // A lower bound of |q − p| along one axis for q in bucket column (or row)
  // b, as computed (rounding is monotonic): when the bounds' squares reach
  // the limit, no point of the bucket would pass `d < limit` below.
  auto gap = [&](int b, int c, double v) {
    return b > c ? b * bucket_ - v : b < c ? v - (b + 1) * bucket_ : 0.0;
  };
  for (int ring = 0; ring <= maxRing; ++ring) {
    const int y0 = std::max(cy - ring, 0), y1 = std::min(cy + ring, gridHeight_ - 1);
    for (int by = y0; by <= y1; ++by) {
      const bool edgeRow = by == cy - ring || by == cy + ring;
      const double gapY = gap(by, cy, p.y), gapY2 = gapY * gapY;
      if (edgeRow && gapY2 > 0 && gapY2 >= limit) continue;
      for (int bx = cx - ring; bx <= cx + ring; bx += edgeRow ? 1 : 2 * ring) {
        const double gapX = gap(bx, cx, p.x), least = gapX * gapX + gapY2;
        if (bx >= 0 && bx < gridWidth_ && !(least > 0 && least >= limit)) {
          const size_t b = static_cast<size_t>(by) * gridWidth_ + bx;
          for (uint32_t j = bucketStart_[b]; j < bucketStart_[b + 1]; ++j) {
            if (j == k) continue;
            const Vec2 a = sorted_[j] - p;
            const double d = dot(a, a);
            if (d == 0) {
              if (j < k) return 0;
              continue;
            }
            if (d >= limit) continue;
            if (clipped->size() < n + 1) clipped->resize(n + 1);
            if (scratch.side.size() < n) scratch.side.resize(n);
            // Nearer p than sorted_[j].
            const size_t kept = clipBelow(cell->data(), n, scratch.side.data(), clipped->data(), a, d / 2, farthest);
            if (kept == kUncut) continue;
            std::swap(cell, clipped);
            n = kept;
            if (n < 3) return 0;
            limit = 4 * farthest;
          }
        }
        if (ring == 0) break;
      }
    }
    // Every point not yet seen lies outside the square of rings 0 .. ring.
    const double outside =
        std::min({cx - ring > 0 ? p.x - (cx - ring) * bucket_ : inf,
                  cx + ring < gridWidth_ - 1 ? (cx + ring + 1) * bucket_ - p.x : inf,
                  cy - ring > 0 ? p.y - (cy - ring) * bucket_ : inf,
                  cy + ring < gridHeight_ - 1 ? (cy + ring + 1) * bucket_ - p.y : inf});
    if (squared(outside) >= limit) break;
  }
  if (cell != &scratch.polygon) std::swap(scratch.polygon, scratch.clipped);
  return n;
}

// Adds to m the line integrals along the edge a → b whose sum over a closed
// counter-clockwise polygon are its moments (Green's theorem: ∫∫ w = ∮ F dy
// with F the row sum ∫w dx, and so on). Split where the edge crosses pixel
// sides, every piece is a polynomial of degree ≤ 3 along the edge, integrated
// exactly by two-point Gauss–Legendre.
void PixelLloyd::integrateEdge(Vec2 a, Vec2 b, Moments& m) const {
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (dy == 0) return;  // a horizontal edge adds nothing to ∮ · dy
  const int stepX = dx > 0 ? 1 : -1, stepY = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  // The next vertical and horizontal pixel sides the edge crosses.
  double kx = dx > 0 ? std::floor(a.x) + 1 : std::ceil(a.x) - 1;
  double ky = dy > 0 ? std::floor(a.y) + 1 : std::ceil(a.y) - 1;
  double tx = dx != 0 ? (kx - a.x) / dx : inf, ty = (ky - a.y) / dy;
  const double g0 = 0.5 - 0.5 / std::sqrt(3.0), g1 = 0.5 + 0.5 / std::sqrt(3.0);
  const int maxX = density_.width - 1, maxY = density_.height - 1;
  // The pixel the piece lies in, stepped as the edge crosses its sides.
  int column = static_cast<int>(dx > 0 ? std::floor(a.x) : std::ceil(a.x) - 1);
  int row = static_cast<int>(dy > 0 ? std::floor(a.y) : std::ceil(a.y) - 1);
  // The sums in locals (the stores through m would chain every addition
  // through memory); each is added to in the same order as into m.
  double mass = m.mass, mx = m.x, my = m.y, mxx = m.xx, area = m.area;
  const RowSums* sums = rowSums_.get();
  const size_t width = static_cast<size_t>(density_.width);
  double t0 = 0;
  while (t0 < 1) {
    const double t1 = std::min(std::min(tx, ty), 1.0);
    const int px = std::clamp(column, 0, maxX), py = std::clamp(row, 0, maxY);
    const RowSums& s = sums[static_cast<size_t>(py) * width + px];
    const double c = px, weight = dy * (t1 - t0) / 2, span = t1 - t0;
    const double density = s.density, massive = s.density > 0 ? 1.0 : 0.0;
    for (double g : {g0, g1}) {
      const double t = t0 + span * g;
      const double x = a.x + dx * t, y = a.y + dy * t, u = x - c;
      const double f = s.w + density * u;
      mass += weight * f;
      mx += weight * (s.wx + density * u * (x + c) * 0.5);
      my += weight * y * f;
      mxx += weight * (s.wxx + density * u * (x * x + x * c + c * c) * (1.0 / 3) + y * y * f);
      area += weight * (s.area + massive * u);
    }
    if (t1 == tx) kx += stepX, tx = (kx - a.x) / dx, column += stepX;
    if (t1 == ty) ky += stepY, ty = (ky - a.y) / dy, row += stepY;
    t0 = t1;
  }
  m = {mass, mx, my, mxx, area};
}

// The moments and energy of the cells of sorted points begin .. end.
double PixelLloyd::accumulateChunk(size_t begin, size_t end, Scratch& scratch) {
  double energy = 0;
  for (size_t k = begin; k < end; ++k) {
    Moments m;
    if (const size_t n = cellOf(k, scratch)) {
      const Vec2 p = sorted_[k];
      const Vec2* cell = scratch.polygon.data();
      for (size_t i = 0; i < n; ++i) integrateEdge(p + cell[i], p + cell[i + 1 == n ? 0 : i + 1], m);
      if (m.mass > 0) energy += m.xx - 2 * (p.x * m.x + p.y * m.y) + dot(p, p) * m.mass;
    }
    moments_[k] = m;
  }
  return energy;
}

double PixelLloyd::accumulate(const std::vector<Vec2>& points, unsigned threads) {
  buildBuckets(points);
  const unsigned workers = std::max(1u, threads);
  if (scratch_.size() < workers) scratch_.resize(workers);
  moments_.assign(points.size(), {});
  const int chunks = static_cast<int>((points.size() + kChunkPoints - 1) / kChunkPoints);
  chunkEnergy_.assign(static_cast<size_t>(chunks), 0);
  forEachBand(chunks, workers, [&](int chunk, unsigned slot) {
    const size_t begin = static_cast<size_t>(chunk) * kChunkPoints;
    chunkEnergy_[static_cast<size_t>(chunk)] =
        accumulateChunk(begin, std::min(points.size(), begin + kChunkPoints), scratch_[slot]);
  });
  double energy = 0;  // the chunks in order: the same sum whichever thread made them
  for (double e : chunkEnergy_) energy += e;
  return energy;
}

double PixelLloyd::energy(const std::vector<Vec2>& points, unsigned threads) {
  if (density_.empty() || points.empty()) return 0;
  return accumulate(points, threads);
}

RelaxIteration PixelLloyd::step(std::vector<Vec2>& points, double overRelaxation, unsigned threads) {
  RelaxIteration it;
  if (density_.empty() || points.empty()) return it;
  it.energy = accumulate(points, threads);
  const double maxX = std::nextafter(static_cast<double>(density_.width), 0.0);
  const double maxY = std::nextafter(static_cast<double>(density_.height), 0.0);
  double sumSquares = 0;
  size_t moved = 0;
  for (size_t k = 0; k < sorted_.size(); ++k) {
    const Moments& m = moments_[k];
    if (!(m.mass > 0)) {  // no mass: the point stays
      ++it.emptyCells;
      continue;
    }
    const Vec2 p = sorted_[k];
    const Vec2 centroid{m.x / m.mass, m.y / m.mass};
    Vec2 next = p + overRelaxation * (centroid - p);
    next = {std::clamp(next.x, 0.0, maxX), std::clamp(next.y, 0.0, maxY)};
    const double distance = length(next - p);
    sumSquares += squared(distance) / m.area;
    ++moved;
    it.maxMovement = std::max(it.maxMovement, distance);
    points[sortedIndex_[k]] = next;
  }
  it.rmsMovement = moved ? std::sqrt(sumSquares / static_cast<double>(moved)) : 0;
  return it;
}

RelaxReport relaxPoints(ImportanceView density, std::vector<Vec2>& points, const RelaxOptions& options) {
  RelaxReport report;
  if (options.iterations <= 0 || points.empty() || density.empty()) return report;
  PixelLloyd lloyd(density, points.size(), options.threads);
  const int most = options.iterations + std::max(0, options.extraIterations);
  for (int i = 0; i < most; ++i) {
    if (i >= options.iterations && !(report.iterations.back().rmsMovement > options.continueAbove)) break;
    report.iterations.push_back(lloyd.step(points, options.overRelaxation, options.threads));
    if (report.iterations.back().rmsMovement < options.tolerance) {
      report.converged = i + 1 < options.iterations;
      break;
    }
  }
  return report;
}

RelaxReport relaxSamples(ImportanceView density, std::vector<Sample>& samples, const RelaxOptions& options) {
  if (options.iterations <= 0 || samples.empty() || density.empty()) return {};
  std::vector<Vec2> points = positionsOf(samples);
  RelaxReport report = relaxPoints(density, points, options);
  for (size_t i = 0; i < samples.size(); ++i) {
    samples[i].position = points[i];
    samples[i].importance = density.at(static_cast<int>(points[i].x), static_cast<int>(points[i].y));
  }
  return report;
}

}  // namespace stipple
