// Speed of drawing: 10^5 dots to SVG, PDF and PNG, and the plotter order of 10^5 points.
#include <benchmark/benchmark.h>

#include "render/plotter_order.hpp"
#include "tests/drawing_fixtures.hpp"
#include "tests/test_support.hpp"

namespace stipple {
namespace {

constexpr size_t kDots = 100'000;

const ImportanceMap& benchMap() {
  static const ImportanceMap map = fixtures::photoLikeMap(1200, 900);
  return map;
}

const Drawing& benchDrawing() {
  static const Drawing drawing = fixtures::drawingOf(benchMap(), kDots);
  return drawing;
}

void writeDots(benchmark::State& state, const std::string& extension, const OutputOptions& options = {}) {
  const std::string path = testing::temporaryPath("bench" + extension);
  for (auto _ : state) writeDrawing(benchDrawing(), path, options);
  state.counters["dots"] = static_cast<double>(benchDrawing().layers[0].points.size());
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
}

void BM_DotsToSvg(benchmark::State& state) { writeDots(state, ".svg"); }
void BM_DotsToPdf(benchmark::State& state) { writeDots(state, ".pdf"); }
void BM_DotsToPng(benchmark::State& state) { writeDots(state, ".png"); }
void BM_DotsToPng300dpi(benchmark::State& state) {
  OutputOptions options;
  options.dpi = 300;
  options.widthMm = 200;
  writeDots(state, ".png", options);
}

// What --plotter costs end to end: pen paths, their order and the SVG, on A4.
void BM_DotsToPlotterSvg(benchmark::State& state) {
  OutputOptions options;
  options.plotter = true;
  options.page = PageSizeMm{210, 297};
  writeDots(state, ".svg", options);
}

void BM_PlotterOrder(benchmark::State& state) {
  std::vector<Vec2> points;
  for (const Stipple& s : benchDrawing().layers[0].points) points.push_back(s.position);
  double before = 0, after = 0;
  bool converged = false;
  for (auto _ : state) {
    std::vector<size_t> identity(points.size());
    for (size_t i = 0; i < identity.size(); ++i) identity[i] = i;
    before = tourLength(points, identity, {0, 0});
    const TourResult tour = plotterOrder(points, {0, 0}, {/*timeLimitSeconds=*/4.5});
    after = tourLength(points, tour.order, {0, 0});
    converged = tour.converged;
  }
  state.counters["converged"] = converged;  // 0: stopped by the time limit
  state.counters["travel_before_px"] = before;
  state.counters["travel_after_px"] = after;
}

BENCHMARK(BM_DotsToSvg)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_DotsToPdf)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_DotsToPng)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_DotsToPng300dpi)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_DotsToPlotterSvg)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_PlotterOrder)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace stipple
