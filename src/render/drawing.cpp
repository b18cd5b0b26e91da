// writeStyledDrawing: the styled marks on the page, handed to the back end the
// extension names. The back ends are rows of one table.
#include "render/drawing.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "render/pen_paths.hpp"
#include "render/scene.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/text_sink.hpp"
#include "util/srgb.hpp"

namespace stipple {

namespace {

struct OutputFormat {
  const char* extension;
  void (*write)(const Scene& scene, const std::string& path, const OutputOptions& options, const RasterWriter& raster);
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
    {".svg", [](const Scene& s, const std::string& path, const OutputOptions&, const RasterWriter&) {
       writeTextAtomically(path, [&](TextSink& out) { writeSvg(s, out); });
     }},
    {".pdf", [](const Scene& s, const std::string& path, const OutputOptions&, const RasterWriter&) {
       writeViaTemporary(path, [&](const std::string& tmp) { writePdf(s, tmp); });
     }},
    {".png", [](const Scene& s, const std::string& path, const OutputOptions& o, const RasterWriter& raster) {
       writeViaTemporary(path, [&](const std::string& tmp) { writePng(s, tmp, o.dpi, raster); });
     }},
    {".csv", [](const Scene& s, const std::string& path, const OutputOptions&, const RasterWriter&) {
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

// The layers are moved, not copied: a copy of 10^8 marks was 4 GB.
Scene sceneOf(StyledDrawing&& d, const OutputOptions& o) {
  Scene scene;
  scene.page = pageFor(d.width, d.height, o);
  scene.invert = d.invert;
  scene.layers = std::move(d.layers);
  scene.penWidth = d.penMm / scene.page.mmPerPixel();
  scene.penDots = d.penDots;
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

void checkOutput(const std::string& path, const OutputOptions& o) {
  if (!formatFor(path)) throw UserError(path + ": unknown output format (use .svg, .pdf, .png or .csv)");
  if (o.plotter && extensionOf(path) == ".csv")
    throw UserError(path + ": --plotter draws pen paths, which a CSV of dot centres and radii cannot hold: "
                    "write .svg (or .pdf, .png)");
}

DrawingReport writeStyledDrawing(StyledDrawing d, const std::string& path, const OutputOptions& o,
                                 const RasterWriter& writeRaster) {
  checkOutput(path, o);
  const OutputFormat* format = formatFor(path);
  Scene scene = sceneOf(std::move(d), o);
  DrawingReport report;
  for (const MarkLayer& layer : scene.layers) report.marks += layer.marks.size();
  if (o.plotter) report.plotter = addPenPaths(scene, o.plotterSeconds);
  format->write(scene, path, o, writeRaster);
  return report;
}

DrawingReport writeStyledDrawing(StyledDrawing d, const NextMarks& next, const std::string& path,
                                 const OutputOptions& o, const RasterWriter& writeRaster) {
  checkOutput(path, o);
  const std::string ext = extensionOf(path);
  if (o.plotter || (ext != ".csv" && ext != ".svg")) {
    std::vector<Mark> piece;
    for (size_t i = 0; i < d.layers.size(); ++i)
      while (next(i, piece)) d.layers[i].marks.insert(d.layers[i].marks.end(), piece.begin(), piece.end());
    return writeStyledDrawing(std::move(d), path, o, writeRaster);
  }
  Scene scene = sceneOf(std::move(d), o);
  DrawingReport report;
  for (const MarkLayer& layer : scene.layers) report.marks += layer.marks.size();
  scene.nextMarks = [&](size_t layer, std::vector<Mark>& marks) {
    if (!next(layer, marks)) return false;
    report.marks += marks.size();
    return true;
  };
  formatFor(path)->write(scene, path, o, writeRaster);
  return report;
}

cv::Mat styledLight(const StyledDrawing& d) {
  cv::Mat kept(d.height, d.width, CV_32FC3, cv::Scalar::all(1.0));
  Scene scene;  // for its inks: the page plays no part at map resolution
  scene.invert = d.invert;
  for (const MarkLayer& layer : d.layers) {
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
      const float importance = map ? map->values.at(x, y) : 1.0f;
      layer.points.push_back({{x + 0.5, y + 0.5}, importance});
    }
  return layer;
}

}  // namespace stipple
