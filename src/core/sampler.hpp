#pragma once
// Hierarchical importance sampling by threshold on F-code values
// (docs/penrose-sampling.md, section 5).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/max_pyramid.hpp"
#include "core/sampling_domain.hpp"

namespace stipple {

struct Sample {
  Vec2 position;          // in the map's pixel coordinates
  uint64_t value = 0;     // F-code value of the point tile
  float importance = 0;   // I at the position
  uint8_t birthLevel = 0;
  uint8_t birthDir = 0;
  uint16_t birthDigits = 0;  // the last 16 F-code digits at birth, the newest at bit 15
};
static_assert(sizeof(Sample) == 32, "the sampler's output is memory-bound: keep a sample at 32 bytes");

// The samples' positions, in their order.
std::vector<Vec2> positionsOf(const std::vector<Sample>& samples);

struct SamplingStats {
  size_t trianglesVisited = 0;  // triangles subdivided
  size_t candidates = 0;        // points emitted before selecting exactly N
  int deepestLevel = 0;
  int passes = 0;               // sampling passes spent finding a magnitude for N
  bool depthLimitReached = false;
};

struct SampleSet {
  std::vector<Sample> samples;  // depth-first tiling order: spatially coherent
  double magnitude = 0;         // samples == { p : value(p) < magnitude · I(p) }
  double rootScale = 0;         // s0 of the root tile
  SamplingStats stats;
};

// All points with value < magnitude · I(p). Large sets are traversed in bands
// of rows, on up to `threads` threads; the result does not depend on `threads`.
SampleSet sampleByMagnitude(const MaxPyramid& importance, double magnitude, const SamplingDomain& domain,
                            unsigned threads = 1);

// Exactly `count` points (fewer only when the map cannot give that many): the
// first `count` candidates of a generous magnitude in admission order (the
// smallest ratios value / I(p), ties by F-code value: core/exact_count.hpp),
// which is the set of one exact magnitude, since sets are nested in m.
SampleSet sampleCount(const MaxPyramid& importance, size_t count, const SamplingDomain& domain,
                      unsigned threads = 1);

// Expected number of points: m · ∫I dA / (2 · area(root)) (section 5).
double expectedCount(double importanceIntegral, double magnitude, const SamplingDomain& domain);
double magnitudeForCount(double importanceIntegral, double count, const SamplingDomain& domain);
// Points a pixel where I = 1, for a set of this magnitude and root scale: m / (2 · area(root)).
double densityPerImportance(double magnitude, double rootScale);

// The point's tile carried from its birth level to its local level k(T)
// (section 6): its frame (u(dir), u(dir + 5)), scale s_k, and structural index.
struct LocalFrame {
  int level = 0;
  int dir = 0;
  int structure = 0;
  double scale = 0;
  double threshold = 0;  // T = m · I(p)
};
LocalFrame localFrame(const Sample& sample, double magnitude, double rootScale);

// Pieces of localFrame, for code that builds frames in bulk (Corrector):
// the direction after `steps` levels of a -> b -> a (a turn of 10 every second
// step, modulo 20), and φ^{−k}, so that s_k = s0 · inversePhiPower(k).
constexpr int frameDirection(int birthDir, int steps) {
  const int dir = birthDir + ((steps >> 1) & 1) * 10;
  return dir >= 20 ? dir - 20 : dir;
}
double inversePhiPower(int level);

}  // namespace stipple
