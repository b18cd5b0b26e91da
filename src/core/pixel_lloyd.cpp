#include "core/pixel_lloyd.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

namespace stipple {

namespace {

// Bucket side in mean point spacings: about one point per bucket keeps the
// candidate search short.
constexpr double kBucketSpacings = 1.0;
// Quadtree roots about two spacings wide (a power of two, 4 to 64 pixels):
// wider roots have more candidates to sort out, narrower ones fewer whole blocks.
constexpr double kRootSpacings = 2.0;
constexpr int kMinRootLevel = 2, kMaxRootLevel = 6;

// Runs fn(band, slot) for every band, on up to `threads` threads; slot < threads
// names the calling thread's scratch. Which thread runs a band never matters.
template <class Fn>
void forEachBand(int bands, unsigned threads, Fn&& fn) {
  const unsigned workers = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(std::max(bands, 1))));
  std::atomic<int> next{0};
  auto work = [&](unsigned slot) {
    for (int band; (band = next++) < bands;) fn(band, slot);
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < workers; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& t : pool) t.join();
}

double squared(double v) { return v * v; }

using Moments = PixelLloyd::Moments;
using Candidate = PixelLloyd::Candidate;

// `m` (relative to a corner c) relative to the corner c − offset.
Moments shifted(const Moments& m, double ox, double oy) {
  return {m.mass, m.x + ox * m.mass, m.y + oy * m.mass,
          m.xx + 2 * (ox * m.x + oy * m.y) + (ox * ox + oy * oy) * m.mass, m.area};
}

void add(Moments& into, const Moments& m) {
  into.mass += m.mass;
  into.x += m.x;
  into.y += m.y;
  into.xx += m.xx;
  into.area += m.area;
}

// One pixel relative to its own corner: its centre at (0.5, 0.5).
Moments pixelMoments(double w) { return {w, 0.5 * w, 0.5 * w, 0.5 * w, w > 0 ? 1.0 : 0.0}; }

// A convex polygon in storage with room for every corner it can get: a
// pixel's part is the unit square clipped by at most k − 1 bisectors, so at
// most 4 + k − 1 corners.
struct SmallPolygon {
  Vec2* v;
  size_t n = 0;
};

// Keeps the part of the convex polygon `in` where a · u ≤ c.
void clipBelow(const SmallPolygon& in, SmallPolygon& out, Vec2 a, double c) {
  out.n = 0;
  const size_t n = in.n;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 p = in.v[i], q = in.v[i + 1 == n ? 0 : i + 1];
    const double fp = dot(a, p) - c, fq = dot(a, q) - c;
    if (fp <= 0) out.v[out.n++] = p;
    if ((fp <= 0) != (fq <= 0)) out.v[out.n++] = p + (fp / (fp - fq)) * (q - p);
  }
}

// Area, ∫u, ∫|u|² of a counter-clockwise polygon (Green's theorem).
Moments polygonMoments(const SmallPolygon& polygon) {
  Moments m;
  const size_t n = polygon.n;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = polygon.v[i], b = polygon.v[i + 1 == n ? 0 : i + 1];
    const double c = cross(a, b);
    m.area += c;
    m.x += (a.x + b.x) * c;
    m.y += (a.y + b.y) * c;
    m.xx += (a.x * a.x + a.x * b.x + b.x * b.x + a.y * a.y + a.y * b.y + b.y * b.y) * c;
  }
  m.area /= 2;
  m.x /= 6;
  m.y /= 6;
  m.xx /= 12;
  return m;
}

}  // namespace

PixelLloyd::PixelLloyd(ImportanceView density, size_t pointCount) : density_(density) {
  if (density.empty()) return;
  size_t massive = 0;
  for (int y = 0; y < density.height; ++y)
    for (int x = 0; x < density.width; ++x) massive += density.at(x, y) > 0;
  const double count = static_cast<double>(std::max<size_t>(pointCount, 1));
  const double spacing = std::sqrt(static_cast<double>(std::max<size_t>(massive, 1)) / count);
  bucket_ = std::clamp(static_cast<int>(std::lround(kBucketSpacings * spacing)), 1,
                       std::max(density.width, density.height));
  gridWidth_ = (density.width + bucket_ - 1) / bucket_;
  gridHeight_ = (density.height + bucket_ - 1) / bucket_;
  rootLevel_ = std::clamp(static_cast<int>(std::ceil(std::log2(kRootSpacings * spacing))), kMinRootLevel,
                          kMaxRootLevel);
  buildBlocks();
}

// Moments of the aligned blocks of 4, 8, .. 2^rootLevel_ pixels, each from its
// four children (pixels outside the map weigh nothing).
void PixelLloyd::buildBlocks() {
  blocks_.assign(static_cast<size_t>(rootLevel_ - 1), {});
  blocksWide_.assign(static_cast<size_t>(rootLevel_ - 1), 0);
  for (int level = 2; level <= rootLevel_; ++level) {
    const int size = 1 << level, half = size / 2;
    const int wide = (density_.width + size - 1) / size, high = (density_.height + size - 1) / size;
    std::vector<Moments>& blocks = blocks_[static_cast<size_t>(level - 2)];
    blocks.assign(static_cast<size_t>(wide) * high, {});
    blocksWide_[static_cast<size_t>(level - 2)] = wide;
    for (int by = 0; by < high; ++by)
      for (int bx = 0; bx < wide; ++bx) {
        Moments& m = blocks[static_cast<size_t>(by) * wide + bx];
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const int x0 = bx * size + dx * half, y0 = by * size + dy * half;
            if (x0 < density_.width && y0 < density_.height)
              add(m, shifted(blockMoments(level - 1, x0, y0), dx * half, dy * half));
          }
      }
  }
}

PixelLloyd::Moments PixelLloyd::blockMoments(int level, int x0, int y0) const {
  if (level >= 2) {
    const size_t l = static_cast<size_t>(level - 2);
    return blocks_[l][static_cast<size_t>(y0 >> level) * blocksWide_[l] + (x0 >> level)];
  }
  if (level == 0) return pixelMoments(density_.at(x0, y0));
  Moments m;
  for (int dy = 0; dy < 2 && y0 + dy < density_.height; ++dy)
    for (int dx = 0; dx < 2 && x0 + dx < density_.width; ++dx)
      add(m, shifted(pixelMoments(density_.at(x0 + dx, y0 + dy)), dx, dy));
  return m;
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

// Every point that can be the nearest to some place in `r`: the point q
// nearest r's centre is at most U away from every place in r (U: its distance
// to r's farthest corner), so only points within U of r can win. In bucket
// order.
void PixelLloyd::candidatesOf(Rect r, std::vector<Candidate>& out) const {
  out.clear();
  if (sorted_.empty()) return;
  const Vec2 centre{(r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2};
  const int cx = std::min(static_cast<int>(centre.x) / bucket_, gridWidth_ - 1);
  const int cy = std::min(static_cast<int>(centre.y) / bucket_, gridHeight_ - 1);
  auto pointsIn = [&](int bx, int by, auto&& visit) {
    if (bx < 0 || by < 0 || bx >= gridWidth_ || by >= gridHeight_) return;
    const size_t b = static_cast<size_t>(by) * gridWidth_ + bx;
    for (uint32_t k = bucketStart_[b]; k < bucketStart_[b + 1]; ++k) visit(k);
  };
  // Nearest to the centre: rings of buckets until no farther ring can hold a nearer point.
  double best = std::numeric_limits<double>::infinity();
  Vec2 nearest{};
  const int maxRing = std::max(gridWidth_, gridHeight_);
  for (int ring = 0; ring <= maxRing; ++ring) {
    for (int by = cy - ring; by <= cy + ring; ++by)
      for (int bx = cx - ring; bx <= cx + ring; bx += (by == cy - ring || by == cy + ring) ? 1 : 2 * ring)
        pointsIn(bx, by, [&](uint32_t k) {
          const double d = squared(sorted_[k].x - centre.x) + squared(sorted_[k].y - centre.y);
          if (d < best) best = d, nearest = sorted_[k];
        });
    const double outside = std::min({centre.x - (cx - ring) * bucket_, (cx + ring + 1) * bucket_ - centre.x,
                                     centre.y - (cy - ring) * bucket_, (cy + ring + 1) * bucket_ - centre.y});
    if (best <= squared(outside)) break;
  }
  double reach = 0;  // U²
  for (double cornerX : {r.x0, r.x1})
    for (double cornerY : {r.y0, r.y1}) reach = std::max(reach, squared(nearest.x - cornerX) + squared(nearest.y - cornerY));
  const double u = std::sqrt(reach);
  const int bx0 = std::max(0, static_cast<int>(std::floor((r.x0 - u) / bucket_)));
  const int bx1 = std::min(gridWidth_ - 1, static_cast<int>(std::floor((r.x1 + u) / bucket_)));
  const int by0 = std::max(0, static_cast<int>(std::floor((r.y0 - u) / bucket_)));
  const int by1 = std::min(gridHeight_ - 1, static_cast<int>(std::floor((r.y1 + u) / bucket_)));
  for (int by = by0; by <= by1; ++by)
    for (int bx = bx0; bx <= bx1; ++bx)
      pointsIn(bx, by, [&](uint32_t k) {
        const Vec2 p = sorted_[k];
        const double dx = std::max({r.x0 - p.x, 0.0, p.x - r.x1}), dy = std::max({r.y0 - p.y, 0.0, p.y - r.y1});
        if (dx * dx + dy * dy <= reach) out.push_back({p.x, p.y, k});
      });
}

// The block of 2^level pixels at (x0, y0), given every point that can be
// nearest somewhere in it: the winner at its centre takes it whole unless
// another candidate beats the winner at one of its corners (|x − w|² − |x − j|²
// is linear in x, so that is where it peaks; cells are convex, so a candidate
// that beats nobody there has no part of the block). Otherwise its quarters, in
// a fixed order, with only those candidates; a pixel is cut exactly.
void PixelLloyd::visit(int level, int x0, int y0, const std::vector<Candidate>& candidates, Scratch& scratch) const {
  if (x0 >= density_.width || y0 >= density_.height || candidates.empty()) return;
  const Moments block = blockMoments(level, x0, y0);
  if (!(block.mass > 0)) return;
  const int size = 1 << level;
  const double hx = (std::min(x0 + size, density_.width) - x0) / 2.0;
  const double hy = (std::min(y0 + size, density_.height) - y0) / 2.0;
  const double cx = x0 + hx, cy = y0 + hy;
  const Candidate* winner = &candidates.front();
  double best = std::numeric_limits<double>::infinity();
  for (const Candidate& c : candidates) {
    const double d = squared(c.x - cx) + squared(c.y - cy);
    if (d < best) best = d, winner = &c;  // the first in order on a tie
  }
  std::vector<Candidate>& near = scratch.near[static_cast<size_t>(level)];
  near.clear();
  for (const Candidate& c : candidates) {
    if (&c == winner) {
      near.push_back(c);
      continue;
    }
    if (c.x == winner->x && c.y == winner->y) continue;  // a repeat loses every tie
    const double d = squared(c.x - cx) + squared(c.y - cy);
    if (best - d + 2 * (hx * std::abs(c.x - winner->x) + hy * std::abs(c.y - winner->y)) >= 0) near.push_back(c);
  }
  if (near.size() == 1) {
    const double px = winner->x - x0, py = winner->y - y0;
    Moments& m = scratch.dense[winner->sorted];
    if (m.area == 0 && m.mass == 0) scratch.touched.push_back(winner->sorted);
    m.mass += block.mass;
    m.x += block.x + x0 * block.mass;
    m.y += block.y + y0 * block.mass;
    m.area += block.area;
    // Σ w |c − p|² over the pixel centres c, and w/6 for the spread inside each pixel.
    scratch.energy += block.xx - 2 * (px * block.x + py * block.y) + (px * px + py * py + 1.0 / 6) * block.mass;
    return;
  }
  if (level == 0) {
    splitPixel(x0, y0, block.mass, near.data(), near.size(), scratch);
    return;
  }
  const int half = size / 2;
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) visit(level - 1, x0 + dx * half, y0 + dy * half, near, scratch);
}

// Pixel (x, y) of importance w shared among the candidates near[0 .. count):
// each one's part is the unit square clipped by its bisectors with the others
// (in the pixel's own coordinates), the last one's is what the others leave.
void PixelLloyd::splitPixel(int x, int y, double w, const Candidate* near, size_t count, Scratch& scratch) const {
  Moments left{1, 0.5, 0.5, 2.0 / 3, 1};  // the unit square's area, ∫u, ∫|u|²
  auto give = [&](const Candidate& c, const Moments& part) {
    const double px = c.x - x, py = c.y - y;
    Moments& m = scratch.dense[c.sorted];
    if (m.area == 0 && m.mass == 0) scratch.touched.push_back(c.sorted);
    m.mass += w * part.area;
    m.x += w * (part.x + x * part.area);
    m.y += w * (part.y + y * part.area);
    m.area += part.area;
    scratch.energy += w * (part.xx - 2 * (px * part.x + py * part.y) + (px * px + py * py) * part.area);
  };
  if (scratch.polygon.size() < count + 4) scratch.polygon.resize(count + 4), scratch.clipped.resize(count + 4);
  SmallPolygon polygon{scratch.polygon.data()}, clipped{scratch.clipped.data()};
  for (size_t i = 0; i + 1 < count; ++i) {
    const Vec2 p{near[i].x - x, near[i].y - y};
    polygon.n = 4;
    polygon.v[0] = {0, 0}, polygon.v[1] = {1, 0}, polygon.v[2] = {1, 1}, polygon.v[3] = {0, 1};
    for (size_t j = 0; j < count && polygon.n > 0; ++j) {
      if (j == i) continue;
      const Vec2 q{near[j].x - x, near[j].y - y};
      if (q.x == p.x && q.y == p.y) {  // a repeat: the first in bucket order takes it all
        if (near[j].sorted < near[i].sorted) polygon.n = 0;
        continue;
      }
      clipBelow(polygon, clipped, q - p, (dot(q, q) - dot(p, p)) / 2);  // nearer p than q
      std::swap(polygon, clipped);
    }
    if (polygon.n < 3) continue;
    const Moments part = polygonMoments(polygon);
    if (!(part.area > 0)) continue;
    give(near[i], part);
    left = {0, left.x - part.x, left.y - part.y, left.xx - part.xx, left.area - part.area};
  }
  if (left.area > 1e-12) give(near[count - 1], left);
}

// The moments of one row of quadtree roots, in a fixed order.
void PixelLloyd::accumulateBand(int band, Scratch& scratch, std::vector<Entry>& out, double& energy) const {
  out.clear();
  scratch.energy = 0;
  scratch.near.resize(static_cast<size_t>(rootLevel_) + 2);
  std::vector<Candidate>& roots = scratch.near[static_cast<size_t>(rootLevel_) + 1];
  const int size = 1 << rootLevel_, y0 = band * size;
  for (int x0 = 0; x0 < density_.width; x0 += size) {
    if (!(blockMoments(rootLevel_, x0, y0).mass > 0)) continue;
    candidatesOf({static_cast<double>(x0), static_cast<double>(y0), static_cast<double>(std::min(x0 + size, density_.width)),
                  static_cast<double>(std::min(y0 + size, density_.height))},
                 roots);
    visit(rootLevel_, x0, y0, roots, scratch);
  }
  for (uint32_t k : scratch.touched) {
    out.push_back({k, scratch.dense[k]});
    scratch.dense[k] = {};
  }
  scratch.touched.clear();
  energy = scratch.energy;
}

double PixelLloyd::accumulate(const std::vector<Vec2>& points, unsigned threads) {
  buildBuckets(points);
  const unsigned workers = std::max(1u, threads);
  if (scratch_.size() < workers) scratch_.resize(workers);
  for (Scratch& sc : scratch_)  // left all zero by every band
    if (sc.dense.size() != points.size()) sc.dense.assign(points.size(), {});
  const int size = 1 << rootLevel_;
  const int bands = (density_.height + size - 1) / size;
  bandEntries_.resize(static_cast<size_t>(bands));
  bandEnergy_.assign(static_cast<size_t>(bands), 0);
  forEachBand(bands, workers, [&](int band, unsigned slot) {
    accumulateBand(band, scratch_[slot], bandEntries_[static_cast<size_t>(band)], bandEnergy_[static_cast<size_t>(band)]);
  });
  // The bands in order: the same sums whichever thread made them.
  moments_.assign(points.size(), {});
  double energy = 0;
  for (int band = 0; band < bands; ++band) {
    for (const Entry& e : bandEntries_[static_cast<size_t>(band)]) add(moments_[e.point], e.moments);
    energy += bandEnergy_[static_cast<size_t>(band)];
  }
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
  PixelLloyd lloyd(density, points.size());
  for (int i = 0; i < options.iterations; ++i) {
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
  std::vector<Vec2> points;
  points.reserve(samples.size());
  for (const Sample& s : samples) points.push_back(s.position);
  RelaxReport report = relaxPoints(density, points, options);
  for (size_t i = 0; i < samples.size(); ++i) {
    samples[i].position = points[i];
    samples[i].importance = density.at(static_cast<int>(points[i].x), static_cast<int>(points[i].y));
  }
  return report;
}

}  // namespace stipple
