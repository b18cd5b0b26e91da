// The paper's section 5 timing: lights from a 1024x512 environment map
// (paper: 300 lights in 8 ms, 3006 points in 64 ms on a 2.6 GHz Pentium 4).
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "lights/environment_lights.hpp"

namespace stipple {
namespace {

const cv::Mat& syntheticEnvironment() {
  static const cv::Mat map = [] {
    cv::Mat m(512, 1024, CV_32FC3);
    for (int v = 0; v < 512; ++v)
      for (int u = 0; u < 1024; ++u) {
        const float sky = 0.2f + 0.8f * static_cast<float>(v) / 256;
        m.at<cv::Vec3f>(v, u) = v < 256 ? cv::Vec3f(0.4f * sky, 0.6f * sky, sky)
                                        : cv::Vec3f(0.08f, 0.06f, 0.05f) * (1.0f + 0.5f * std::sin(u * 0.05f));
      }
    cv::circle(m, {700, 120}, 4, cv::Scalar(5e4, 4.5e4, 4e4), cv::FILLED);  // sun
    cv::rectangle(m, {100, 200}, {180, 250}, cv::Scalar(40, 40, 35), cv::FILLED);  // a window
    return m;
  }();
  return map;
}

void BM_EnvironmentLights(benchmark::State& state) {
  LightsOptions options;
  options.count = static_cast<size_t>(state.range(0));
  double sampling = 0;
  for (auto _ : state) {
    const LightsResult r = environmentLights(syntheticEnvironment(), options);
    sampling = r.samplingSeconds;
    benchmark::DoNotOptimize(r.lights.data());
  }
  state.counters["sampling_ms"] = sampling * 1e3;
}
BENCHMARK(BM_EnvironmentLights)->Arg(236)->Arg(300)->Arg(930)->Arg(3006)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace stipple
