// The whole main job: file -> importance -> sampler -> relaxation -> drawing -> file.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "pipeline/stipple_job.hpp"

namespace stipple {
namespace {

void BM_MainJob(benchmark::State& state, const char* extension) {
  const std::string input = std::string(STIPPLE_SOURCE_DIR) + "/samples/camera.png";
  const std::string output = (std::filesystem::temp_directory_path() / "stipple-bench-main-job").string() + extension;
  StippleJob job;
  job.points = static_cast<size_t>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(runStippleJob(input, output, job).points);
  std::filesystem::remove(output);
  state.counters["points_per_s"] = benchmark::Counter(static_cast<double>(state.range(0)), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_CAPTURE(BM_MainJob, svg, ".svg")->Arg(20'000)->Arg(100'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MainJob, png, ".png")->Arg(20'000)->Arg(100'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MainJob, csv, ".csv")->Arg(20'000)->Unit(benchmark::kMillisecond);

// `stipple camera.png -o out.svg` (20 000 points) with the default relaxation
// and without it (--relax 0), side by side: the difference is what it adds.
void BM_MainJobRelaxation(benchmark::State& state) {
  const std::string input = std::string(STIPPLE_SOURCE_DIR) + "/samples/camera.png";
  const std::string output = (std::filesystem::temp_directory_path() / "stipple-bench-relax.svg").string();
  StippleJob job;
  job.points = 20'000;
  job.relaxIterations = static_cast<int>(state.range(0));
  job.samplerThreads = defaultThreadCount();  // as the main command without -j
  double relaxSeconds = 0;
  for (auto _ : state) relaxSeconds += runStippleJob(input, output, job).relaxSeconds;
  std::filesystem::remove(output);
  state.counters["relax_ms"] = 1e3 * relaxSeconds / static_cast<double>(state.iterations());
}
BENCHMARK(BM_MainJobRelaxation)->ArgName("relax")->Arg(0)->Arg(kDefaultRelaxIterations)->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace stipple
