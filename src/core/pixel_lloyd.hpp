#pragma once
// Weighted Lloyd relaxation (centroidal Voronoi iterations) on the pixels of
// an importance map (docs/relaxation.md, "Fast relaxation"). The density is
// the importance, constant per pixel, as for the exact polygon Lloyd
// (methods/lloyd.hpp), and the moments of every cell are exact: each point's
// Voronoi cell is clipped from its bucket neighbours' bisectors, and its
// moments are line integrals along its edges of the rows' running sums of
// the density (Green's theorem). One iteration costs about the cells'
// perimeters in pixels plus the points. Every cell is computed on its own and
// the energy summed by fixed chunks in order, so the result is bit-identical
// for any thread count.
#include <cstddef>
#include <cstdint>
#include <memory>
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
  // After `iterations`, up to this many more while the last one still moved
  // the points by more than `continueAbove` (root-mean-square, in spacings):
  // texture at the scale of the spacing converges more slowly.
  int extraIterations = 0;
  double continueAbove = 0;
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
  // `pointCount` sets the bucket size; `threads` build the row sums.
  PixelLloyd(ImportanceView density, size_t pointCount, unsigned threads = 1);

  // One iteration; points must lie inside [0, width) x [0, height) and stay there.
  RelaxIteration step(std::vector<Vec2>& points, double overRelaxation = 1.0, unsigned threads = 1);
  // The CVT energy of `points`, without moving them.
  double energy(const std::vector<Vec2>& points, unsigned threads = 1);

  int bucketSize() const { return bucket_; }

  // Of a cell: ∫w, ∫w x, ∫w y, ∫w |x|² and the area of its pixels of non-zero importance.
  struct Moments {
    double mass = 0, x = 0, y = 0, xx = 0, area = 0;
  };
  // Along each row, from the row's left end to the left side of each pixel:
  // ∫w, ∫w x, ∫w x² and the count of pixels of non-zero importance (exact as
  // a float up to 2^24 pixels), with the pixel's own w (the map's float):
  // 32 bytes a pixel, two to a cache line.
  struct RowSums {
    double w, wx, wxx;
    float area, density;
  };

 private:
  struct Scratch {  // grown as needed, never shrunk: no allocation per cell
    std::vector<Vec2> polygon, clipped;
    std::vector<double> side;  // each vertex's signed distance to the clipping line
  };
  struct RowSumsRelease {  // frees what buildRowSums allocated at this alignment
    size_t alignment;
    void operator()(RowSums* sums) const;
  };
  size_t buildRowSums(unsigned threads);
  void buildBuckets(const std::vector<Vec2>& points);
  double accumulate(const std::vector<Vec2>& points, unsigned threads);
  double accumulateChunk(size_t begin, size_t end, Scratch& scratch);
  size_t cellOf(size_t k, Scratch& scratch) const;
  void integrateEdge(Vec2 a, Vec2 b, Moments& m) const;

  ImportanceView density_;
  int bucket_ = 1;  // pixels per bucket side
  int gridWidth_ = 0, gridHeight_ = 0;
  std::unique_ptr<RowSums[], RowSumsRelease> rowSums_;  // width × height
  // Points sorted by bucket: bucketStart_[b] .. bucketStart_[b + 1] in sorted_/sortedIndex_.
  std::vector<uint32_t> bucketStart_;
  std::vector<Vec2> sorted_;
  std::vector<uint32_t> sortedIndex_;
  std::vector<Moments> moments_;
  std::vector<double> chunkEnergy_;
  std::vector<Scratch> scratch_;  // per thread
};

// Up to options.iterations iterations of PixelLloyd on `points` (kept in
// their order, exactly as many), stopping early at the tolerance.
RelaxReport relaxPoints(ImportanceView density, std::vector<Vec2>& points, const RelaxOptions& options);
// The same on samples: positions relaxed, each importance read again where its point now lies.
RelaxReport relaxSamples(ImportanceView density, std::vector<Sample>& samples, const RelaxOptions& options);

}  // namespace stipple
