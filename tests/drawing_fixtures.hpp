#pragma once
// Importance maps and sampled drawings for the render tests and benchmarks (which use
// tests/test_support.hpp for everything else).
#include <cmath>
#include <string>

#include <OpenImageIO/imageio.h>
#include <opencv2/imgproc.hpp>

#include "core/correction_table.hpp"
#include "core/max_pyramid.hpp"
#include "core/sampler.hpp"
#include "io/image_input.hpp"
#include "pipeline/drawing_output.hpp"

namespace stipple::fixtures {

inline ImportanceMap constantMap(int width, int height, float darkness) {
  ImportanceMap map;
  map.values = FloatImage(width, height, darkness);
  map.domain = SamplingDomain::forImage(width, height);
  return map;
}

// Darkness rising from left to right with a soft diagonal ripple: density and
// structure direction both vary.
inline ImportanceMap photoLikeMap(int width, int height) {
  ImportanceMap map = constantMap(width, height, 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      map.values.at(x, y) =
          static_cast<float>(0.1 + 0.7 * x / width + 0.15 * std::sin(0.05 * (x + y)));
  return map;
}

// Exactly n Penrose samples of the map (fewer if it cannot give them), the map
// kept by pointer; relaxed by the built-in table (what a user gets by default) or raw.
inline Layer sampledLayer(const ImportanceMap& map, size_t n, bool relaxed = false) {
  const MaxPyramid pyramid(map.view());
  Layer layer;
  layer.map = &map;
  layer.relaxed = relaxed;
  const CorrectedSet set = sampleCountCorrected(pyramid, n, map.domain, relaxed ? &defaultCorrectionTable() : nullptr);
  for (size_t i = 0; i < set.samples.size(); ++i)
    layer.points.push_back({set.samples[i].position, set.samples[i].importance, set.shareOf(i)});
  return layer;
}

inline Drawing drawingOf(const ImportanceMap& map, size_t n, bool relaxed = false) {
  Drawing d;
  d.width = map.width();
  d.height = map.height();
  d.layers.push_back(sampledLayer(map, n, relaxed));
  return d;
}

// Four dots of radius 10 touching the map's corners: with style option
// radius=10 their ink spans exactly the map's rectangle, so its place on a
// page can be measured.
inline Drawing cornerDots(const ImportanceMap& map) {
  Drawing d;
  d.width = map.width();
  d.height = map.height();
  Layer& layer = d.layers.emplace_back();
  layer.map = &map;
  const double right = d.width - 10.0, bottom = d.height - 10.0;
  for (const Vec2 p : {Vec2{10, 10}, Vec2{right, 10}, Vec2{10, bottom}, Vec2{right, bottom}})
    layer.points.push_back({p, 1});
  return d;
}

// The bounding box of the pixels darker than half grey.
inline cv::Rect inkBox(const cv::Mat& darkness) {
  cv::Mat ink = darkness > 0.5f;
  return cv::boundingRect(ink);
}

// A rendered image as a viewer sees it, in linear light: the sRGB decoding of
// each channel (CV_32FC3 for colour files, CV_32FC1 for grey), empty if unreadable.
inline cv::Mat readLinearLight(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> pixels(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data())) return {};
  const int colours = spec.nchannels >= 3 ? 3 : 1;
  cv::Mat light(spec.height, spec.width, CV_32FC(colours));
  for (int i = 0; i < spec.width * spec.height; ++i)
    for (int c = 0; c < colours; ++c)
      light.ptr<float>(i / spec.width)[(i % spec.width) * colours + c] =
          srgbToLinear(pixels[static_cast<size_t>(i) * spec.nchannels + c]);
  return light;
}

// A rendered image as darkness, 1 − linear luminance (Rec. 709), CV_32FC1; empty if unreadable.
inline cv::Mat readDarkness(const std::string& path) {
  cv::Mat light = readLinearLight(path);
  if (light.empty()) return {};
  if (light.channels() == 3) cv::transform(light, light, cv::Matx13f(0.2126f, 0.7152f, 0.0722f));
  return 1.0f - light;
}

// The photo-like map (400 x 300) and its 6000 relaxed dots drawn for a pen plotter,
// 200 mm wide at 300 dpi, pen 0.3 mm, read back as darkness. Drawn once per process
// (to `scratchPng` at the first call): PngPlotter compares it with the filled drawing,
// ToneReproduction with the map, and the two suites share a ctest entry
// (kSuitesTogether in cmake/discover_test_suites.cmake).
struct PlottedPhoto {
  ImportanceMap map;
  Drawing drawing;  // its layer points at `map`
  OutputOptions options;
  cv::Mat darkness;
};

inline const PlottedPhoto& plottedPhotoLike(const std::string& scratchPng) {
  static const PlottedPhoto* const plotted = [&] {
    auto* p = new PlottedPhoto;  // never freed: the drawing points into it until exit
    p->map = photoLikeMap(400, 300);
    p->drawing = drawingOf(p->map, 6000, true);
    p->options.widthMm = 200;
    p->options.dpi = 300;
    p->options.plotter = true;
    p->options.plotterSeconds = 0.2;
    writeDrawing(p->drawing, scratchPng, p->options);
    p->darkness = readDarkness(scratchPng);
    return p;
  }();
  return *plotted;
}

}  // namespace stipple::fixtures
