// Halftone methods of `stipple compare` on 1-4 megapixel greys, and the
// generation of the void-and-cluster matrix at several sizes.
#include <benchmark/benchmark.h>

#include <cmath>

#include "methods/blue_noise_matrix.hpp"
#include "methods/error_diffusion.hpp"
#include "methods/ordered_dither.hpp"

namespace stipple {
namespace {

// A smooth square darkness image of `megapixels` (waves, so every grey occurs).
cv::Mat smoothDarkness(int64_t megapixels) {
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(megapixels) * 1e6)));
  cv::Mat m(side, side, CV_32FC1);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x)
      m.at<float>(y, x) = static_cast<float>(0.5 + 0.25 * std::sin(x * 0.01) + 0.25 * std::cos(y * 0.013));
  return m;
}

void setPixelRate(benchmark::State& state, const cv::Mat& image) {
  state.counters["pixels_per_s"] =
      benchmark::Counter(static_cast<double>(image.total()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ErrorDiffusion(benchmark::State& state, const char* kernelName) {
  const cv::Mat image = smoothDarkness(state.range(0));
  const DiffusionKernel& kernel = findDiffusionKernel(kernelName);
  for (auto _ : state) benchmark::DoNotOptimize(diffuseError(image, kernel).data);
  setPixelRate(state, image);
}
BENCHMARK_CAPTURE(BM_ErrorDiffusion, floyd_steinberg, "floyd-steinberg")->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ErrorDiffusion, jarvis_judice_ninke, "jarvis-judice-ninke")->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_ThresholdDither(benchmark::State& state, cv::Mat (*matrix)()) {
  const cv::Mat image = smoothDarkness(state.range(0));
  const cv::Mat ranks = matrix();  // made before timing, as in `stipple compare`
  for (auto _ : state) benchmark::DoNotOptimize(thresholdDither(image, ranks).data);
  setPixelRate(state, image);
}
BENCHMARK_CAPTURE(BM_ThresholdDither, bayer8, [] { return bayerMatrix(8); })->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ThresholdDither, blue_noise_64, [] { return blueNoiseMatrix64(); })
    ->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);

// O(size⁴): every rank updates and scans the whole torus.
void BM_VoidAndClusterMatrix(benchmark::State& state) {
  VoidAndClusterOptions options;
  options.size = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(voidAndClusterMatrix(options).data);
}
BENCHMARK(BM_VoidAndClusterMatrix)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace stipple
