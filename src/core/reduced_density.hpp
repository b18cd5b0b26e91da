#pragma once
// Relaxation on a box-reduced copy of the importance map when the map has far
// more pixels than there are points (a 12 MP photo at 10^5 points has 120
// pixels a point): the row sums of the pixel Lloyd relaxation are 32 bytes a
// pixel of the map it is given, so a map f times smaller each way costs f²
// less to build and its cells' edges cross f times fewer pixels. Each coarse
// pixel holds the exact integral of the density over the f x f pixels it
// covers, so every cell's mass is the same as on the full map wherever its
// edges follow coarse pixels; its first moments move by at most f/2 pixels
// times its mass (the density inside a coarse pixel is taken as even).
#include <cstddef>
#include <vector>

#include "core/importance_view.hpp"
#include "core/pixel_lloyd.hpp"
#include "core/sampler.hpp"

namespace stipple {

// Pixels of non-zero importance each point keeps in the reduced map at least
// (measured on photos: docs/relaxation.md, "Relaxing on a reduced map").
inline constexpr double kReducedPixelsPerPoint = 16;

// Map pixels a side per pixel of the map relaxed on: the largest f that keeps
// kReducedPixelsPerPoint non-zero pixels per point (1 = the map itself).
// `massivePixels` is the count of pixels of non-zero importance.
int relaxationReduction(size_t massivePixels, size_t points);

// The map reduced f times each way: ceil(w / f) x ceil(h / f) pixels, pixel
// (I, J) the integral of the density over map pixels [fI, fI + f) x [fJ, fJ + f)
// (those inside the map) divided by f², the area of a coarse pixel in map pixels.
struct ReducedDensity {
  std::vector<float> pixels;
  int width = 0, height = 0, factor = 1;
  ImportanceView view() const { return {pixels.data(), width, height, width}; }
};
ReducedDensity boxReduce(ImportanceView density, int factor);

// Pixels of `density` with non-zero importance.
size_t massivePixels(ImportanceView density);

// relaxSamples on the map reduced by relaxationReduction (the map itself when
// that is 1: the same result, bit for bit): positions relaxed in the reduced
// map's coordinates, mapped back, and each importance read again from
// `density` where its point now lies.
RelaxReport relaxSamplesReduced(ImportanceView density, std::vector<Sample>& samples, const RelaxOptions& options);

}  // namespace stipple
