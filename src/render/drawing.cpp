// writeDrawing: style the points, then hand the scene to the back end the
// extension names. The back ends are rows of one table.
#include "render/drawing.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "io/image_input.hpp"
#include "render/pen_paths.hpp"
#include "render/scene.hpp"
#include "render/tone_calibration.hpp"
#include "styles/style.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/text_sink.hpp"

namespace stipple {

namespace {

struct OutputFormat {
  const char* extension;
  void (*write)(const Scene& scene, const std::string& path, const OutputOptions& options);
};

void writeViaTemporary(const std::string& path, const auto& writeTo) {
  AtomicFile file(path);
  try {
    writeTo(file.temporaryPath().string());
  } catch (const UserError& e) {  // the back ends name the file they were given
    throw UserError(file.userMessage(e.what()));
  }
  file.commit();
}

const OutputFormat kFormats[] = {
    {".svg", [](const Scene& s, const std::string& path, const OutputOptions&) {
       writeTextAtomically(path, [&](TextSink& out) { writeSvg(s, out); });
     }},
    {".pdf", [](const Scene& s, const std::string& path, const OutputOptions&) {
       writeViaTemporary(path, [&](const std::string& tmp) { writePdf(s, tmp); });
     }},
    {".png", [](const Scene& s, const std::string& path, const OutputOptions& o) {
       writeViaTemporary(path, [&](const std::string& tmp) { writePng(s, tmp, o.dpi, o.pngLevel); });
     }},
    {".csv", [](const Scene& s, const std::string& path, const OutputOptions&) {
       writeTextAtomically(path, [&](TextSink& out) { writeCsv(s, out); });
     }},
};

std::string extensionOf(const std::string& path) {
  if (path == "-") return ".svg";
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

const OutputFormat* formatFor(const std::string& path) {
  const std::string ext = extensionOf(path);
  for (const OutputFormat& f : kFormats)
    if (ext == f.extension) return &f;
  return nullptr;
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

RGB parseInk(const std::string& text) {
  static const std::map<std::string, RGB> named = {
      {"black", {0, 0, 0}},   {"white", {1, 1, 1}},   {"red", {1, 0, 0}},     {"green", {0, 0.5, 0}},
      {"blue", {0, 0, 1}},    {"cyan", {0, 1, 1}},    {"magenta", {1, 0, 1}}, {"yellow", {1, 1, 0}},
      {"sepia", {0.44, 0.26, 0.08}}, {"navy", {0, 0, 0.5}}};
  if (const auto it = named.find(text); it != named.end()) return it->second;
  const bool hex = text.size() == 7 && text[0] == '#' &&
                   std::all_of(text.begin() + 1, text.end(), [](char c) { return hexDigit(c) >= 0; });
  if (!hex) throw UserError("ink '" + text + "': want #rrggbb or a colour name (black, red, cyan, sepia, ...)");
  const auto channel = [&](int i) { return (hexDigit(text[1 + 2 * i]) * 16 + hexDigit(text[2 + 2 * i])) / 255.0; };
  return {channel(0), channel(1), channel(2)};
}

void applyInk(MarkLayer& out, const Layer& layer, const StyleOptions& options, size_t layerCount) {
  if (layer.map) {
    out.name = layer.map->name;
    std::copy(layer.map->inkRgb, layer.map->inkRgb + 3, out.ink);
  }
  if (options.text("ink").empty()) return;
  if (layerCount > 1) throw UserError("ink= colours a one-layer drawing; colour modes draw each layer in its own ink");
  const RGB ink = parseInk(options.text("ink"));
  out.ink[0] = ink.r, out.ink[1] = ink.g, out.ink[2] = ink.b;
}

Scene styledScene(const Drawing& d, const OutputOptions& o) {
  const Page page = pageFor(d.width, d.height, o);
  const ResolvedStyle resolved = resolveStyle(o.style, o.styleOptions);
  const StyleOptions options(resolved.info->name, resolved.info->params, resolved.keyValues);
  const std::unique_ptr<Style> style = resolved.info->make(options);
  Scene scene;
  scene.page = page;
  scene.invert = d.invert;
  const int calibrationRounds = static_cast<int>(options.number("calibrate"));
  for (const Layer& layer : d.layers) {
    MarkLayer& marks = scene.layers.emplace_back(style->marks({layer, d.width, d.height}));
    calibrateTone(marks, layer, d.width, d.height, calibrationRounds);
    applyInk(marks, layer, options, d.layers.size());
  }
  scene.penWidth = options.number("pen") / scene.page.mmPerPixel();
  const std::string& penDots = options.text("pendots");
  scene.penDots = penDots == "loop" ? Scene::PenDots::Loop : penDots == "tick" ? Scene::PenDots::Tick : Scene::PenDots::Auto;
  return scene;
}

PlotterReport addPenPaths(Scene& scene, double seconds) {
  const auto start = std::chrono::steady_clock::now();
  scene.plotter = true;
  PlotterReport report;
  for (const MarkLayer& layer : scene.layers) {
    const double layerSeconds = seconds / static_cast<double>(scene.layers.size());
    PenOrder order = penPathsInPlotterOrder(layer, scene, layerSeconds);
    report.marks += layer.marks.size();
    report.travelBeforeMm += order.travelBefore * scene.page.mmPerPixel();
    report.travelAfterMm += order.travelAfter * scene.page.mmPerPixel();
    scene.pen.push_back(std::move(order.layer));
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace

bool isSupportedOutput(const std::string& path) { return formatFor(path) != nullptr; }

void checkStyle(const OutputOptions& o) {
  const ResolvedStyle resolved = resolveStyle(o.style, o.styleOptions);
  const StyleOptions options(resolved.info->name, resolved.info->params, resolved.keyValues);
  resolved.info->make(options);  // a glyph style reads its SVG or font here
  if (!options.text("ink").empty()) parseInk(options.text("ink"));
}

void checkOutput(const std::string& path, const OutputOptions& o) {
  if (!formatFor(path)) throw UserError(path + ": unknown output format (use .svg, .pdf, .png or .csv)");
  if (o.plotter && extensionOf(path) == ".csv")
    throw UserError(path + ": --plotter draws pen paths, which a CSV of dot centres and radii cannot hold: "
                    "write .svg (or .pdf, .png)");
}

DrawingReport writeDrawing(const Drawing& d, const std::string& path, const OutputOptions& o) {
  checkOutput(path, o);
  const OutputFormat* format = formatFor(path);
  Scene scene = styledScene(d, o);
  DrawingReport report;
  for (const MarkLayer& layer : scene.layers) report.marks += layer.marks.size();
  if (o.plotter) report.plotter = addPenPaths(scene, o.plotterSeconds);
  format->write(scene, path, o);
  return report;
}

std::vector<MarkLayer> drawingMarks(const Drawing& d, const OutputOptions& o) { return styledScene(d, o).layers; }

cv::Mat drawingLight(const Drawing& d, const OutputOptions& o) {
  const Scene scene = styledScene(d, o);
  cv::Mat kept(d.height, d.width, CV_32FC3, cv::Scalar::all(1.0));
  for (const MarkLayer& layer : scene.layers) {
    const cv::Mat coverage = coverageOf(layer, d.width, d.height);
    const RGB ink = scene.inkOf(layer);
    const float linear[3] = {srgbToLinear(static_cast<float>(ink.r)), srgbToLinear(static_cast<float>(ink.g)),
                             srgbToLinear(static_cast<float>(ink.b))};
    kept.forEach<cv::Vec3f>([&](cv::Vec3f& pixel, const int* at) {
      const float a = coverage.at<float>(at[0], at[1]);
      for (int c = 0; c < 3; ++c) pixel[c] *= static_cast<float>(keptFraction(a, linear[c], scene.invert));
    });
  }
  if (scene.invert) cv::subtract(cv::Scalar::all(1.0), kept, kept);
  return kept;
}

cv::Mat drawingDarkness(const Drawing& d, const OutputOptions& o) {
  cv::Mat luminance;
  cv::transform(drawingLight(d, o), luminance, cv::Matx13f(0.2126f, 0.7152f, 0.0722f));  // Rec. 709
  return 1.0f - luminance;
}

std::string describe(const PlotterReport& r) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(0);
  out << "plotter: " << r.marks << " marks, pen-up travel " << r.travelBeforeMm << " mm -> " << r.travelAfterMm
      << " mm";
  out.precision(2);
  out << " (ordered in " << r.seconds << " s)";
  return out.str();
}

Layer rasterLayer(const cv::Mat& dots, const ImportanceMap* map) {
  CV_Assert(dots.type() == CV_8UC1);
  Layer layer;
  layer.map = map;
  for (int y = 0; y < dots.rows; ++y)
    for (int x = 0; x < dots.cols; ++x) {
      if (!dots.at<uint8_t>(y, x)) continue;
      const float importance = map ? map->values.at<float>(y, x) : 1.0f;
      layer.points.push_back({{x + 0.5, y + 0.5}, importance});
    }
  return layer;
}

}  // namespace stipple
