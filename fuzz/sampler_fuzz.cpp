// libFuzzer: arbitrary small importance maps (any floats, any shape, any count)
// through the sampler; the invariants of section 5 must hold for all of them.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <set>
#include <vector>

#include "core/sampler.hpp"

namespace {

void check(bool condition) {
  if (!condition) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace stipple;
  if (size < 4) return 0;
  const int width = 1 + data[0] % 48, height = 1 + data[1] % 48;
  const size_t count = static_cast<size_t>(data[2]) * (1 + data[3] % 8);
  data += 4;
  size -= 4;
  // Importance from the bytes: finite and non-negative, as the adapters guarantee,
  // spanning many decades so that deep and shallow levels mix.
  std::vector<float> pixels(static_cast<size_t>(width) * height, 0.0f);
  for (size_t i = 0; i < pixels.size() && i < size; ++i)
    pixels[i] = data[i] < 16 ? 0.0f : std::ldexp(1.0f, data[i] % 48 - 24) * static_cast<float>(data[i] % 7 + 1);
  const MaxPyramid pyramid({pixels.data(), width, height, width});
  const SampleSet set = sampleCount(pyramid, count, SamplingDomain::forImage(width, height));
  check(set.samples.size() <= count);
  if (pyramid.sum() > 0 && !set.stats.depthLimitReached) check(set.samples.size() == count);
  std::set<uint64_t> values;
  for (const Sample& s : set.samples) {
    check(s.position.x >= 0 && s.position.x < width && s.position.y >= 0 && s.position.y < height);
    check(s.importance > 0);
    // By magnitude: value < m * I. By count, m is the smallest rejected ratio value / I, and
    // points whose ratio ties with it may be kept (the fuzzer found such ties, and value
    // equal to m * I after rounding): the kept ratios are at most m.
    check(static_cast<double>(s.value) / s.importance <= set.magnitude);
    check(values.insert(s.value).second);
  }
  return 0;
}
