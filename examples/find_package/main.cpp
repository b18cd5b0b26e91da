// Samples points from a synthetic importance map (a ramp, dark on the right) through
// the installed core library, relaxes them with the embedded table, and prints how
// many it placed and how they divide between the halves: "points 5000 left 1250 right 3750".
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/correction_table.hpp"
#include "core/default_correction_table.hpp"
#include "core/max_pyramid.hpp"
#include "core/sampler.hpp"

int main(int argc, char** argv) {
  const size_t count = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 5000;
  constexpr int kSide = 256;
  std::vector<float> importance(kSide * kSide);
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) importance[y * kSide + x] = (x + 0.5f) / kSide;  // I = x: 1 : 3 by halves

  const stipple::ImportanceView view{importance.data(), kSide, kSide, kSide};
  const stipple::MaxPyramid pyramid(view);
  const stipple::CorrectedSet set = stipple::sampleCountCorrected(
      pyramid, count, stipple::SamplingDomain::forImage(kSide, kSide), &stipple::defaultCorrectionTable());
  size_t left = 0;
  for (const stipple::Sample& sample : set.samples) left += sample.position.x < kSide / 2.0;
  std::printf("points %zu left %zu right %zu\n", set.samples.size(), left, set.samples.size() - left);
  return set.samples.size() == count ? 0 : 1;
}
