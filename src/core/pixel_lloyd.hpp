#pragma once
// Weighted Lloyd relaxation (centroidal Voronoi iterations) on the pixels of
// an importance map (docs/relaxation.md, "Fast relaxation"): every pixel of
// non-zero importance, or every subsample of it, goes to its nearest point,
// found through a uniform grid of buckets, and each point moves to the
// importance-weighted centroid of what it received. One iteration costs about
// as much as the pixels and the points. The moments are summed by fixed bands
// of grid rows and the bands reduced in order, so the result is bit-identical
// for any thread count. The exact polygon Lloyd (methods/lloyd.hpp) stays the
// reference.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/importance_view.hpp"
#include "core/sampler.hpp"

namespace stipple {

struct RelaxOptions {
  int iterations = 0;  // at most this many; 0 = no relaxation
  // Stop once the root-mean-square movement of an iteration, each point's in
  // units of its own cell's spacing (√area), falls below this.
  double tolerance = 1e-3;
  // Step factor ω: p += ω (centroid − p). 1 = plain Lloyd (the only value whose
  // energy is sure to decrease); values in (1, 2) over-relax.
  double overRelaxation = 1.0;
  int subsamples = 0;   // per pixel side; 0 = from the density (kSamplesPerPoint)
  unsigned threads = 1;
};

// Subsamples per point in the densest pixel, when RelaxOptions::subsamples is 0
// (at most 8 x 8 per pixel). Fewer leave Lloyd stuck where no pixel changes
// cell, short of the exact polygon Lloyd (docs/relaxation.md).
inline constexpr double kSamplesPerPoint = 40;

struct RelaxIteration {
  double energy = 0;        // discrete CVT energy Σ w |x − p(x)|² before the move
  double rmsMovement = 0;   // in units of the local spacing, over the points that moved
  double maxMovement = 0;   // in pixels
  size_t emptyCells = 0;    // points that received no mass and stayed
};

struct RelaxReport {
  std::vector<RelaxIteration> iterations;  // one per iteration run
  int subsamples = 1;
  bool converged = false;  // stopped by the tolerance before `iterations`
};

class PixelLloyd {
 public:
  // `pointCount` sets the bucket size and, unless `subsamples` > 0, the subsampling.
  PixelLloyd(ImportanceView density, size_t pointCount, int subsamples = 0);

  // One iteration; points must lie inside [0, width) x [0, height) and stay there.
  RelaxIteration step(std::vector<Vec2>& points, double overRelaxation = 1.0, unsigned threads = 1);
  // The discrete CVT energy of `points`, without moving them.
  double energy(const std::vector<Vec2>& points, unsigned threads = 1);

  int subsamples() const { return subsamples_; }
  int bucketSize() const { return bucket_; }

  // Per point: ∫w, ∫w x, ∫w y and the number of subsamples of its cell.
  struct Moments {
    double mass = 0, x = 0, y = 0;
    uint32_t count = 0;
  };

 private:
  struct Entry {
    uint32_t point;
    Moments moments;
  };
  struct Scratch {
    std::vector<Moments> dense;
    std::vector<uint32_t> touched;
  };
  void buildBuckets(const std::vector<Vec2>& points);
  double accumulate(const std::vector<Vec2>& points, unsigned threads);
  void accumulateBand(int band, Scratch& scratch, std::vector<Entry>& out, double& energy) const;
  void candidatesOf(int cx, int cy, std::vector<uint32_t>& out) const;

  ImportanceView density_;
  int subsamples_ = 1;
  int bucket_ = 1;  // pixels per bucket side
  int gridWidth_ = 0, gridHeight_ = 0;
  std::vector<uint8_t> bucketHasMass_;
  // Points sorted by bucket: bucketStart_[b] .. bucketStart_[b + 1] in sorted_/sortedIndex_.
  std::vector<uint32_t> bucketStart_;
  std::vector<Vec2> sorted_;
  std::vector<uint32_t> sortedIndex_;
  std::vector<Moments> moments_;
  std::vector<std::vector<Entry>> bandEntries_;
  std::vector<double> bandEnergy_;
  std::vector<Scratch> scratch_;  // per thread; all zero between bands
};

// Up to options.iterations iterations of PixelLloyd on `points` (kept in
// their order, exactly as many), stopping early at the tolerance.
RelaxReport relaxPoints(ImportanceView density, std::vector<Vec2>& points, const RelaxOptions& options);
// The same on samples: positions relaxed, each importance read again where its point now lies.
RelaxReport relaxSamples(ImportanceView density, std::vector<Sample>& samples, const RelaxOptions& options);

}  // namespace stipple
