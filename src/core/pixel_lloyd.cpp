#include "core/pixel_lloyd.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

namespace stipple {

namespace {

// Bucket side in mean point spacings: about one point per bucket keeps both
// the bucket search and the candidate lists short.
constexpr double kBucketSpacings = 1.0;
constexpr int kMaxSubsamples = 8;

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

struct Candidate {
  double x, y;
  double fromCentre;  // distance to the bucket's centre
  uint32_t sorted;    // index in the bucket-sorted points
};

struct Nearest {
  double distanceSquared = std::numeric_limits<double>::infinity();
  uint32_t sorted = 0;
  double x = 0, y = 0;
};

// The candidate nearest to `centre` (the first in order on a tie). With
// `spread` > 0 (subsamples at centre ± spread in x and y), `near` gets every
// candidate that is the nearest to some subsample: only the winner when the
// whole pixel lies in its cell. Candidates are sorted by distance to their
// bucket's centre, which is `offset` from `centre`, so the scan stops at the
// first one too far from the bucket's centre to qualify.
Nearest nearestToPixel(const std::vector<Candidate>& cands, Vec2 centre, double offset, double spread,
                       std::vector<Candidate>& near) {
  near.clear();
  Nearest n;
  // A subsample is within √2·spread of the centre, so a candidate that wins
  // one is within √best + reach of the centre.
  const double reach = 2 * std::sqrt(2.0) * spread;
  double limit = std::numeric_limits<double>::infinity(), within = limit;
  for (const Candidate& c : cands) {
    if (c.fromCentre > limit) break;
    const double d = squared(c.x - centre.x) + squared(c.y - centre.y);
    if (d < n.distanceSquared) {
      n = {d, c.sorted, c.x, c.y};
      const double root = std::sqrt(d);
      limit = offset + root + reach;
      within = squared(root + reach);
    }
    if (spread > 0 && d <= within) near.push_back({c.x, c.y, d, c.sorted});  // fromCentre holds d² here
  }
  // Candidate j beats the winner w somewhere in the box only if
  // |x − w|² − |x − j|², linear in x, reaches 0 at a corner of the box.
  std::erase_if(near, [&](const Candidate& c) {
    return c.sorted != n.sorted &&
           n.distanceSquared - c.fromCentre + 2 * spread * (std::abs(c.x - n.x) + std::abs(c.y - n.y)) < 0;
  });
  return n;
}

}  // namespace

PixelLloyd::PixelLloyd(ImportanceView density, size_t pointCount, int subsamples) : density_(density) {
  if (density.empty()) return;
  double total = 0, densest = 0;
  size_t massive = 0;
  for (int y = 0; y < density.height; ++y)
    for (int x = 0; x < density.width; ++x) {
      const double w = density.at(x, y);
      total += w;
      densest = std::max(densest, w);
      massive += w > 0;
    }
  const double count = static_cast<double>(std::max<size_t>(pointCount, 1));
  if (subsamples > 0) {
    subsamples_ = std::min(subsamples, kMaxSubsamples);
  } else if (total > 0) {  // enough subsamples that the densest pixel's points all get some
    const double pointsPerPixel = count * densest / total;
    subsamples_ = std::clamp(static_cast<int>(std::ceil(std::sqrt(kSamplesPerPoint * pointsPerPixel))), 1,
                             kMaxSubsamples);
  }
  const double spacing = std::sqrt(static_cast<double>(std::max<size_t>(massive, 1)) / count);
  bucket_ = std::clamp(static_cast<int>(std::lround(kBucketSpacings * spacing)), 1,
                       std::max(density.width, density.height));
  gridWidth_ = (density.width + bucket_ - 1) / bucket_;
  gridHeight_ = (density.height + bucket_ - 1) / bucket_;
  bucketHasMass_.assign(static_cast<size_t>(gridWidth_) * gridHeight_, 0);
  for (int y = 0; y < density.height; ++y)
    for (int x = 0; x < density.width; ++x)
      if (density.at(x, y) > 0) bucketHasMass_[static_cast<size_t>(y / bucket_) * gridWidth_ + x / bucket_] = 1;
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

// Every point that can be the nearest to some place in bucket (cx, cy): the
// point q nearest the bucket's centre is at most U away from every place in
// the bucket (U: its distance to the farthest corner), so only points within
// U of the bucket's rectangle can win. Sorted by distance to the centre.
void PixelLloyd::candidatesOf(int cx, int cy, std::vector<uint32_t>& out) const {
  out.clear();
  if (sorted_.empty()) return;
  const double x0 = cx * bucket_, y0 = cy * bucket_;
  const double x1 = std::min(density_.width, (cx + 1) * bucket_), y1 = std::min(density_.height, (cy + 1) * bucket_);
  const Vec2 centre{(x0 + x1) / 2, (y0 + y1) / 2};
  auto pointsIn = [&](int bx, int by, auto&& visit) {
    if (bx < 0 || by < 0 || bx >= gridWidth_ || by >= gridHeight_) return;
    const size_t b = static_cast<size_t>(by) * gridWidth_ + bx;
    for (uint32_t k = bucketStart_[b]; k < bucketStart_[b + 1]; ++k) visit(k);
  };
  // Nearest to the centre: rings of buckets until no farther ring can hold a nearer point.
  double best = std::numeric_limits<double>::infinity();
  Vec2 nearest{};
  const int maxRing = std::max(gridWidth_, gridHeight_);
  for (int r = 0; r <= maxRing; ++r) {
    for (int by = cy - r; by <= cy + r; ++by)
      for (int bx = cx - r; bx <= cx + r; bx += (by == cy - r || by == cy + r) ? 1 : 2 * r)
        pointsIn(bx, by, [&](uint32_t k) {
          const double d = squared(sorted_[k].x - centre.x) + squared(sorted_[k].y - centre.y);
          if (d < best) best = d, nearest = sorted_[k];
        });
    const double outside = std::min({centre.x - (cx - r) * bucket_, (cx + r + 1) * bucket_ - centre.x,
                                     centre.y - (cy - r) * bucket_, (cy + r + 1) * bucket_ - centre.y});
    if (best <= squared(outside)) break;
  }
  double reach = 0;  // U²
  for (double cornerX : {x0, x1})
    for (double cornerY : {y0, y1}) reach = std::max(reach, squared(nearest.x - cornerX) + squared(nearest.y - cornerY));
  const int rings = static_cast<int>(std::ceil(std::sqrt(reach) / bucket_)) + 1;
  for (int by = cy - rings; by <= cy + rings; ++by)
    for (int bx = cx - rings; bx <= cx + rings; ++bx) {
      const double gapX = bucket_ * std::max(0, std::abs(bx - cx) - 1), gapY = bucket_ * std::max(0, std::abs(by - cy) - 1);
      if (gapX * gapX + gapY * gapY > reach) continue;
      pointsIn(bx, by, [&](uint32_t k) {
        const Vec2 p = sorted_[k];
        const double dx = std::max({x0 - p.x, 0.0, p.x - x1}), dy = std::max({y0 - p.y, 0.0, p.y - y1});
        if (dx * dx + dy * dy <= reach) out.push_back(k);
      });
    }
}

// The moments of one row of buckets, in a fixed order: buckets left to right,
// pixels row by row, subsamples row by row.
void PixelLloyd::accumulateBand(int cy, Scratch& scratch, std::vector<Entry>& out, double& energy) const {
  out.clear();
  energy = 0;
  std::vector<uint32_t> ids;
  std::vector<Candidate> cands, near;
  const int s = subsamples_;
  const double step = 1.0 / s, subMass = 1.0 / (s * s);
  // Mean |x − centre|² over a pixel's subsamples: 2 · (s² − 1) / (12 s²).
  const double subsampleVariance = (s * s - 1) / (6.0 * s * s);
  const double spread = (s - 1) / (2.0 * s);  // subsamples lie at a pixel's centre ± spread
  auto addMass = [&](Scratch& sc, uint32_t winner, double mass, double massX, double massY, uint32_t count,
                     double energyTerm) {
    Moments& m = sc.dense[winner];
    if (m.count == 0) sc.touched.push_back(winner);
    m.mass += mass;
    m.x += massX;
    m.y += massY;
    m.count += count;
    energy += energyTerm;
  };
  std::vector<Moments> shares;
  for (int cx = 0; cx < gridWidth_; ++cx) {
    if (!bucketHasMass_[static_cast<size_t>(cy) * gridWidth_ + cx]) continue;
    candidatesOf(cx, cy, ids);
    if (ids.empty()) continue;
    const int x0 = cx * bucket_, y0 = cy * bucket_;
    const int x1 = std::min(density_.width, x0 + bucket_), y1 = std::min(density_.height, y0 + bucket_);
    const double mx = (x0 + x1) / 2.0, my = (y0 + y1) / 2.0;
    cands.clear();
    for (uint32_t k : ids)
      cands.push_back({sorted_[k].x, sorted_[k].y, std::sqrt(squared(sorted_[k].x - mx) + squared(sorted_[k].y - my)), k});
    std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
      return a.fromCentre != b.fromCentre ? a.fromCentre < b.fromCentre : a.sorted < b.sorted;
    });
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const double w = density_.at(x, y);
        if (!(w > 0)) continue;
        const Vec2 centre{x + 0.5, y + 0.5};
        const double offset = std::sqrt(squared(centre.x - mx) + squared(centre.y - my));
        const Nearest nearest = nearestToPixel(cands, centre, offset, spread, near);
        if (near.size() <= 1) {  // the whole pixel is nearest to one point
          addMass(scratch, nearest.sorted, w, w * centre.x, w * centre.y, static_cast<uint32_t>(s * s),
                  w * (nearest.distanceSquared + subsampleVariance));
          continue;
        }
        // The subsamples shared among the few candidates, summed here first.
        shares.assign(near.size(), {});
        double pixelEnergy = 0;
        for (int b = 0; b < s; ++b)
          for (int a = 0; a < s; ++a) {
            const double px = x + (a + 0.5) * step, py = y + (b + 0.5) * step;
            double best = std::numeric_limits<double>::infinity();
            size_t winner = 0;
            for (size_t j = 0; j < near.size(); ++j) {
              const double d = squared(near[j].x - px) + squared(near[j].y - py);
              if (d < best) best = d, winner = j;
            }
            Moments& share = shares[winner];
            share.x += px;
            share.y += py;
            ++share.count;
            pixelEnergy += best;
          }
        const double mass = w * subMass;
        for (size_t j = 0; j < near.size(); ++j)
          if (shares[j].count)
            addMass(scratch, near[j].sorted, mass * shares[j].count, mass * shares[j].x, mass * shares[j].y,
                    shares[j].count, 0);
        energy += mass * pixelEnergy;
      }
  }
  for (uint32_t k : scratch.touched) {
    out.push_back({k, scratch.dense[k]});
    scratch.dense[k] = {};
  }
  scratch.touched.clear();
}

double PixelLloyd::accumulate(const std::vector<Vec2>& points, unsigned threads) {
  buildBuckets(points);
  const unsigned workers = std::max(1u, threads);
  if (scratch_.size() < workers) scratch_.resize(workers);
  for (Scratch& sc : scratch_)  // left all zero by every band
    if (sc.dense.size() != points.size()) sc.dense.assign(points.size(), {});
  bandEntries_.resize(static_cast<size_t>(gridHeight_));
  bandEnergy_.assign(static_cast<size_t>(gridHeight_), 0);
  forEachBand(gridHeight_, workers, [&](int band, unsigned slot) {
    accumulateBand(band, scratch_[slot], bandEntries_[static_cast<size_t>(band)], bandEnergy_[static_cast<size_t>(band)]);
  });
  // The bands in order: the same sums whichever thread made them.
  moments_.assign(points.size(), {});
  double energy = 0;
  for (int band = 0; band < gridHeight_; ++band) {
    for (const Entry& e : bandEntries_[static_cast<size_t>(band)]) {
      Moments& m = moments_[e.point];
      m.mass += e.moments.mass;
      m.x += e.moments.x;
      m.y += e.moments.y;
      m.count += e.moments.count;
    }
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
  const double subsampleArea = 1.0 / (subsamples_ * subsamples_);
  double sumSquares = 0;
  size_t moved = 0;
  for (size_t k = 0; k < sorted_.size(); ++k) {
    const Moments& m = moments_[k];
    if (m.count == 0) {  // no mass: the point stays
      ++it.emptyCells;
      continue;
    }
    const Vec2 p = sorted_[k];
    const Vec2 centroid{m.x / m.mass, m.y / m.mass};
    Vec2 next = p + overRelaxation * (centroid - p);
    next = {std::clamp(next.x, 0.0, maxX), std::clamp(next.y, 0.0, maxY)};
    const double distance = length(next - p);
    sumSquares += squared(distance) / (m.count * subsampleArea);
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
  PixelLloyd lloyd(density, points.size(), options.subsamples);
  report.subsamples = lloyd.subsamples();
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
