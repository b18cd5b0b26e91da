// Cost of the table correction (docs/relaxation.md): sampleCount against
// sampleCountCorrected with the shipped table, at 10^5 and 10^6 points.
// The issue asks for the correction to cost at most 20 % of sampling.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/correction_table.hpp"

namespace stipple {
namespace {

// Constant grey, and a horizontal ramp whose importance spans five levels.
const std::vector<float>& benchMap(bool ramp) {
  static const std::vector<float> grey(1024 * 1024, 0.5f);
  static const std::vector<float> gradient = [] {
    std::vector<float> v(1024 * 1024);
    for (int y = 0; y < 1024; ++y)
      for (int x = 0; x < 1024; ++x) v[static_cast<size_t>(y) * 1024 + x] = 0.01f + 0.99f * static_cast<float>(x) / 1024;
    return v;
  }();
  return ramp ? gradient : grey;
}

void runCount(benchmark::State& state, bool ramp, const CorrectionTable* table) {
  const std::vector<float>& pixels = benchMap(ramp);
  const MaxPyramid pyramid(ImportanceView{pixels.data(), 1024, 1024, 1024});
  const auto count = static_cast<size_t>(state.range(0));
  const SamplingDomain domain = SamplingDomain::forImage(1024, 1024);
  for (auto _ : state) {
    if (table) {
      CorrectedSet set = sampleCountCorrected(pyramid, count, domain, table);
      benchmark::DoNotOptimize(set.samples.data());
    } else {
      SampleSet set = sampleCount(pyramid, count, domain);
      benchmark::DoNotOptimize(set.samples.data());
    }
  }
  state.counters["points_per_s"] = benchmark::Counter(static_cast<double>(count), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_SampleCountGrey(benchmark::State& state) { runCount(state, false, nullptr); }
void BM_SampleCountCorrectedGrey(benchmark::State& state) { runCount(state, false, &defaultCorrectionTable()); }
void BM_SampleCountRamp(benchmark::State& state) { runCount(state, true, nullptr); }
void BM_SampleCountCorrectedRamp(benchmark::State& state) { runCount(state, true, &defaultCorrectionTable()); }

BENCHMARK(BM_SampleCountGrey)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SampleCountCorrectedGrey)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SampleCountRamp)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SampleCountCorrectedRamp)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace stipple
