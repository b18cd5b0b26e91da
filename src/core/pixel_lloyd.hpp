#pragma once
// Weighted Lloyd relaxation (centroidal Voronoi iterations) on the pixels of
// an importance map (docs/relaxation.md, "Fast relaxation"). The density is
// the importance, constant per pixel, as for the exact polygon Lloyd
// (methods/lloyd.hpp), and the moments of every cell are exact: blocks of
// pixels that lie wholly in one cell (a quadtree, down from blocks a few
// spacings wide) are added at once from precomputed moments, and a pixel cut
// by cell edges is clipped by the bisectors of its few candidates. One
// iteration costs about the cell edges' pixels plus the points. The moments
// are summed by fixed bands of blocks and the bands reduced in order, so the
// result is bit-identical for any thread count.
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
  unsigned threads = 1;
};

struct RelaxIteration {
  double energy = 0;        // CVT energy ∫ w |x − p(x)|² before the move
  double rmsMovement = 0;   // in units of the local spacing, over the points that moved
  double maxMovement = 0;   // in pixels
  size_t emptyCells = 0;    // points that received no mass and stayed
};

struct RelaxReport {
  std::vector<RelaxIteration> iterations;  // one per iteration run
  bool converged = false;  // stopped by the tolerance before `iterations`
};

class PixelLloyd {
 public:
  // `pointCount` sets the bucket and block sizes.
  PixelLloyd(ImportanceView density, size_t pointCount);

  // One iteration; points must lie inside [0, width) x [0, height) and stay there.
  RelaxIteration step(std::vector<Vec2>& points, double overRelaxation = 1.0, unsigned threads = 1);
  // The CVT energy of `points`, without moving them.
  double energy(const std::vector<Vec2>& points, unsigned threads = 1);

  int bucketSize() const { return bucket_; }
  int blockSize() const { return 1 << rootLevel_; }

  // Of a cell, or of a block of pixels relative to its top-left corner:
  // ∫w, ∫w x, ∫w y, ∫w |x|² and the area of its pixels of non-zero importance.
  struct Moments {
    double mass = 0, x = 0, y = 0, xx = 0, area = 0;
  };
  struct Candidate {
    double x, y;
    uint32_t sorted;  // index in the bucket-sorted points
  };

 private:
  struct Entry {
    uint32_t point;
    Moments moments;
  };
  struct Scratch {
    std::vector<Moments> dense;
    std::vector<uint32_t> touched;
    std::vector<std::vector<Candidate>> near;  // per quadtree level
    std::vector<Vec2> polygon, clipped;
    double energy = 0;
  };
  void buildBlocks();
  void buildBuckets(const std::vector<Vec2>& points);
  double accumulate(const std::vector<Vec2>& points, unsigned threads);
  void accumulateBand(int band, Scratch& scratch, std::vector<Entry>& out, double& energy) const;
  void candidatesOf(Rect r, std::vector<Candidate>& out) const;
  Moments blockMoments(int level, int x0, int y0) const;
  void visit(int level, int x0, int y0, const std::vector<Candidate>& candidates, Scratch& scratch) const;
  void splitPixel(int x, int y, double w, const Candidate* near, size_t count, Scratch& scratch) const;

  ImportanceView density_;
  int bucket_ = 1;     // pixels per bucket side
  int rootLevel_ = 2;  // blocks of 2^rootLevel_ pixels are the quadtrees' roots
  int gridWidth_ = 0, gridHeight_ = 0;
  // Moments of the aligned blocks of 2^L pixels, L = 2 .. rootLevel_ (index L − 2).
  std::vector<std::vector<Moments>> blocks_;
  std::vector<int> blocksWide_;
  // Points sorted by bucket: bucketStart_[b] .. bucketStart_[b + 1] in sorted_/sortedIndex_.
  std::vector<uint32_t> bucketStart_;
  std::vector<Vec2> sorted_;
  std::vector<uint32_t> sortedIndex_;
  std::vector<Moments> moments_;
  std::vector<std::vector<Entry>> bandEntries_;
  std::vector<double> bandEnergy_;
  std::vector<Scratch> scratch_;  // per thread; `dense` all zero between bands
};

// Up to options.iterations iterations of PixelLloyd on `points` (kept in
// their order, exactly as many), stopping early at the tolerance.
RelaxReport relaxPoints(ImportanceView density, std::vector<Vec2>& points, const RelaxOptions& options);
// The same on samples: positions relaxed, each importance read again where its point now lies.
RelaxReport relaxSamples(ImportanceView density, std::vector<Sample>& samples, const RelaxOptions& options);

}  // namespace stipple
