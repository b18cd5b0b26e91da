// Speed of the sampler alone (points per second), constant and photo importance.
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "core/sampler.hpp"

namespace stipple {
namespace {

// A smooth synthetic "photo": a radial gradient times a zone-plate-like ripple,
// so density varies over several levels across the image.
std::vector<float> syntheticPhoto(int w, int h) {
  std::vector<float> v(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double dx = (x - w / 2.0) / w, dy = (y - h / 2.0) / h;
      const double r2 = dx * dx + dy * dy;
      v[static_cast<size_t>(y) * w + x] = static_cast<float>(0.05 + 0.95 * (0.5 + 0.5 * std::cos(60 * r2)) * (1 - r2));
    }
  return v;
}

void runSampler(benchmark::State& state, const std::vector<float>& pixels, int w, int h, unsigned threads = 1) {
  const ImportanceView view{pixels.data(), w, h, w};
  const MaxPyramid pyramid(view);
  const auto count = static_cast<size_t>(state.range(0));
  size_t emitted = 0;
  for (auto _ : state) {
    SampleSet set = sampleCount(pyramid, count, SamplingDomain::forImage(w, h), threads);
    emitted = set.samples.size();
    benchmark::DoNotOptimize(set.samples.data());
  }
  state.counters["points_per_s"] = benchmark::Counter(static_cast<double>(emitted), benchmark::Counter::kIsIterationInvariantRate);
}

// The traversal alone, at the magnitude that gives about N points.
void BM_TraverseConstant(benchmark::State& state) {
  static const std::vector<float> grey(1024 * 1024, 0.5f);
  const MaxPyramid pyramid(ImportanceView{grey.data(), 1024, 1024, 1024});
  const SamplingDomain domain = SamplingDomain::forImage(1024, 1024);
  const double m = magnitudeForCount(pyramid.sum(), static_cast<double>(state.range(0)), domain);
  size_t emitted = 0;
  for (auto _ : state) {
    SampleSet set = sampleByMagnitude(pyramid, m, domain);
    emitted = set.samples.size();
    benchmark::DoNotOptimize(set.samples.data());
  }
  state.counters["points_per_s"] = benchmark::Counter(static_cast<double>(emitted), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TraverseConstant)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

void BM_SampleConstant(benchmark::State& state) {
  static const std::vector<float> grey(1024 * 1024, 0.5f);
  runSampler(state, grey, 1024, 1024);
}
BENCHMARK(BM_SampleConstant)->RangeMultiplier(10)->Range(10'000, 10'000'000)->Unit(benchmark::kMillisecond);

void BM_SamplePhoto(benchmark::State& state) {
  static const std::vector<float> photo = syntheticPhoto(2048, 1536);
  runSampler(state, photo, 2048, 1536);
}
BENCHMARK(BM_SamplePhoto)->RangeMultiplier(10)->Range(10'000, 10'000'000)->Unit(benchmark::kMillisecond);

// Bands of rows on both cores of this machine.
void BM_SamplePhotoTwoThreads(benchmark::State& state) {
  static const std::vector<float> photo = syntheticPhoto(2048, 1536);
  runSampler(state, photo, 2048, 1536, 2);
}
BENCHMARK(BM_SamplePhotoTwoThreads)->Arg(1'000'000)->Arg(10'000'000)->Unit(benchmark::kMillisecond)->UseRealTime();

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The child of BM_FreshSampler (fresh_process_bench.cpp): one sampleCount call on
// the synthetic photo in this fresh process, its wall and CPU seconds (the
// page faults' kernel time included) printed on stdout.
int freshSample(size_t count) {
  const std::vector<float> photo = syntheticPhoto(2048, 1536);
  const MaxPyramid pyramid(ImportanceView{photo.data(), 2048, 1536, 2048});
  const double startCpu = processCpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  const SampleSet set = sampleCount(pyramid, count, SamplingDomain::forImage(2048, 1536));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = processCpuSeconds() - startCpu;
  if (set.samples.size() != count) return 1;
  std::printf("%.6f %.6f\n", seconds, cpu);
  return 0;
}

}  // namespace
}  // namespace stipple

int main(int argc, char** argv) {
  if (argc == 3 && std::string_view(argv[1]) == "--fresh-sample") return stipple::freshSample(std::stoul(argv[2]));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
