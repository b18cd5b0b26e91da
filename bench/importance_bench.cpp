// Loading plus filtering of a 12-megapixel 8-bit photo (issue 4: well under a second).
// Run: build/stipple_bench --benchmark_filter=Importance
// The photo is skimage's "astronaut" upscaled to 4000x3000 and written once to /tmp.
#include <OpenImageIO/imageio.h>
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/importance_source.hpp"

namespace stipple {
namespace {

constexpr int kWidth = 4000, kHeight = 3000;
const char* kSource = "/usr/lib/python3/dist-packages/skimage/data/astronaut.png";

// Writes the upscaled photo as `extension` once; later runs reuse it.
std::string twelveMegapixelPhoto(const std::string& extension) {
  const std::string path = "/tmp/stipple-bench-12mp." + extension;
  if (std::filesystem::exists(path)) return path;
  auto in = OIIO::ImageInput::open(kSource);
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  cv::Mat small(spec.height, spec.width, CV_8UC(spec.nchannels));
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, small.data);
  cv::Mat large;
  cv::resize(small, large, cv::Size(kWidth, kHeight), 0, 0, cv::INTER_CUBIC);
  const std::string temporary = path + ".part";
  auto out = OIIO::ImageOutput::create(path);
  OIIO::ImageSpec outSpec(kWidth, kHeight, spec.nchannels, OIIO::TypeDesc::UINT8);
  outSpec.attribute("CompressionQuality", 90);
  if (!out || !out->open(temporary, outSpec) || !out->write_image(OIIO::TypeDesc::UINT8, large.data) || !out->close())
    return {};
  std::filesystem::rename(temporary, path);
  return path;
}

void ImportanceLoadAndFilter(benchmark::State& state, const std::string& extension, std::vector<std::string> filters,
                   ColorMode mode) {
  const std::string path = twelveMegapixelPhoto(extension);
  if (path.empty()) {
    state.SkipWithError("cannot make the 12 MP photo");
    return;
  }
  ImportanceOptions options;
  options.filters = std::move(filters);
  options.colorMode = mode;
  for (auto _ : state) benchmark::DoNotOptimize(loadImportance(path, options));
  state.counters["megapixels"] = kWidth * kHeight / 1e6;
}

void configure(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3)->Repetitions(5)->ReportAggregatesOnly(true);
}

BENCHMARK_CAPTURE(ImportanceLoadAndFilter, jpeg_no_filters, std::string("jpg"), {}, ColorMode::Luminance)->Apply(configure);
BENCHMARK_CAPTURE(ImportanceLoadAndFilter, jpeg_gamma_unsharp, std::string("jpg"),
                  std::vector<std::string>{"gamma=1.8", "unsharp=2"}, ColorMode::Luminance)
    ->Apply(configure);
BENCHMARK_CAPTURE(ImportanceLoadAndFilter, jpeg_crop_then_blur, std::string("jpg"),
                  std::vector<std::string>{"crop=x:1000,y:750,width:2000,height:1500", "blur=2"}, ColorMode::Luminance)
    ->Apply(configure);
BENCHMARK_CAPTURE(ImportanceLoadAndFilter, jpeg_rgb_inks, std::string("jpg"), {}, ColorMode::Rgb)->Apply(configure);
BENCHMARK_CAPTURE(ImportanceLoadAndFilter, png_no_filters, std::string("png"), {}, ColorMode::Luminance)->Apply(configure);

}  // namespace
}  // namespace stipple
