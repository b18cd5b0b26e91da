// How the coverage table of styles/shared_params.cpp is measured: equal dots of the
// plain area rule (overlap=0) at x = density · dot area, on 800² patches of raw and of
// relaxed points, 5000 and 20000 dots averaged. Counter "coverage": the mean darkness
// of the PNG, read in linear light. Not a speed figure: run it alone,
//   stipple_bench --benchmark_filter=BM_CoverageOfDots
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>

#include "render/drawing.hpp"
#include "tests/drawing_fixtures.hpp"
#include "tests/test_support.hpp"

namespace stipple {
namespace {

void BM_CoverageOfDots(benchmark::State& state) {
  const bool relaxed = state.range(0) != 0;
  const double x = static_cast<double>(state.range(1)) / 10;
  double coverage = 0;
  for (auto _ : state) {
    coverage = 0;
    for (size_t n : {5000u, 20000u}) {
      const ImportanceMap map = fixtures::constantMap(800, 800, static_cast<float>(std::min(x, 1.0)));
      OutputOptions o;
      o.styleOptions = {"overlap=0", "size=" + std::to_string(std::max(x, 1.0))};
      const std::string path = testing::temporaryPath("calibration.png");
      writeDrawing(fixtures::drawingOf(map, n, relaxed), path, o);
      const cv::Mat darkness = fixtures::readDarkness(path);
      if (darkness.empty()) return state.SkipWithError(("cannot read " + path).c_str());
      coverage += cv::mean(darkness)[0] / 2;
    }
  }
  state.counters["coverage"] = coverage;
  state.SetLabel(std::string(relaxed ? "relaxed" : "raw") + " x " + std::to_string(x).substr(0, 3));
}
BENCHMARK(BM_CoverageOfDots)
    ->ArgsProduct({{0, 1}, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 14, 16, 18}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace stipple
