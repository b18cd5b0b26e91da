// Speed of drawing: 10^5 dots to SVG, PDF and PNG, and the plotter order of 10^5 points.
#include <benchmark/benchmark.h>

#include "render/plotter_order.hpp"
#include "render/scene.hpp"
#include "util/atomic_file.hpp"
#include "util/text_sink.hpp"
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
void BM_DotsToCsv(benchmark::State& state) { writeDots(state, ".csv"); }

// The writers alone: 10^6 circles spread over a 4000 x 3000 map, to a file.
const Scene& millionDots() {
  static const Scene scene = [] {
    Scene s;
    s.page = {4000, 3000, 1058.333, 793.75, 0.2645833333, {0, 0}, false};
    MarkLayer& layer = s.layers.emplace_back();
    uint64_t state = 1;
    const auto next = [&state] { return static_cast<double>((state = state * 6364136223846793005u + 1442695040888963407u) >> 11) / 9007199254740992.0; };
    for (int i = 0; i < 1'000'000; ++i) layer.marks.push_back({{4000 * next(), 3000 * next()}, 0.5 + next()});
    return s;
  }();
  return scene;
}

void writeMillion(benchmark::State& state, void (*write)(const Scene&, TextSink&), const char* extension) {
  const std::string path = testing::temporaryPath(std::string("million") + extension);
  for (auto _ : state) writeTextAtomically(path, [&](TextSink& out) { write(millionDots(), out); });
  state.counters["points_per_s"] = benchmark::Counter(1e6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
}
void BM_WriteCsv(benchmark::State& state) { writeMillion(state, writeCsv, ".csv"); }
void BM_WriteSvg(benchmark::State& state) { writeMillion(state, writeSvg, ".svg"); }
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
BENCHMARK(BM_DotsToCsv)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_WriteCsv)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_WriteSvg)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_DotsToPdf)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_DotsToPng)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_DotsToPng300dpi)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_DotsToPlotterSvg)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_PlotterOrder)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace stipple
