// The fast Lloyd stage (core/pixel_lloyd.hpp): one iteration at 10^4, 10^5 and
// 10^6 points on a photograph's importance (samples/camera.png, 512x512, and
// upscaled 3x to 1536x1536 so that 10^6 points are under a point per pixel),
// started from the corrected Penrose points, on one and two threads.
#include <benchmark/benchmark.h>

#include <map>

#include "core/correction_table.hpp"
#include "core/max_pyramid.hpp"
#include "core/pixel_lloyd.hpp"
#include "pipeline/importance_source.hpp"

namespace stipple {
namespace {

const ImportanceMap& cameraMap(int scale) {
  static std::map<int, ImportanceMap> maps;
  auto found = maps.find(scale);
  if (found == maps.end()) {
    ImportanceOptions options;
    if (scale != 1) options.filters = {"resize=" + std::to_string(static_cast<int>(scale))};
    found = maps.emplace(scale, loadImportance(std::string(STIPPLE_SOURCE_DIR) + "/samples/camera.png", options).front())
                .first;
  }
  return found->second;
}

std::vector<Vec2> startingPoints(const ImportanceMap& map, size_t count) {
  const MaxPyramid pyramid(map.view());
  return positionsOf(sampleCountCorrected(pyramid, count, map.domain, &defaultCorrectionTable()).samples);
}

// One iteration from the same start every time (the state is restored untimed).
void BM_RelaxIteration(benchmark::State& state) {
  const auto count = static_cast<size_t>(state.range(0));
  const auto threads = static_cast<unsigned>(state.range(1));
  const ImportanceMap& map = cameraMap(count >= 1'000'000 ? 3 : 1);
  const std::vector<Vec2> start = startingPoints(map, count);
  PixelLloyd lloyd(map.view(), start.size());
  std::vector<Vec2> points;
  for (auto _ : state) {
    state.PauseTiming();
    points = start;
    state.ResumeTiming();
    benchmark::DoNotOptimize(lloyd.step(points, 1.0, threads).energy);
  }
  state.counters["bucket"] = lloyd.bucketSize();
  state.counters["pixels"] = static_cast<double>(map.width()) * map.height();
  state.counters["points_per_s"] = benchmark::Counter(static_cast<double>(count), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RelaxIteration)
    ->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, 2}})
    ->ArgNames({"points", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace stipple
