#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/drawing.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace stipple {

namespace {

std::string extensionOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Radius that makes the dots cover the mean darkness: N · π r² = ∫ min(I, 1) dA.
double coverageRadius(const Layer& layer) {
  if (layer.points.empty() || !layer.map) return 0.5;
  const double ink = cv::sum(cv::min(layer.map->values, 1.0f))[0];
  return std::sqrt(ink / (static_cast<double>(layer.points.size()) * kPi));
}

struct PageSize {
  double widthPt, heightPt;
};

PageSize pageSize(const Drawing& d, const OutputOptions& o) {
  const double aspect = static_cast<double>(d.height) / d.width;
  double widthIn = d.width / o.dpi;
  if (o.widthMm) widthIn = *o.widthMm / 25.4;
  else if (o.heightMm) widthIn = *o.heightMm / 25.4 / aspect;
  double heightIn = o.heightMm ? *o.heightMm / 25.4 : widthIn * aspect;
  return {widthIn * 72, heightIn * 72};
}

void drawDots(cairo_t* cr, const Drawing& d) {
  cairo_set_source_rgb(cr, d.invert ? 0 : 1, d.invert ? 0 : 1, d.invert ? 0 : 1);
  cairo_paint(cr);
  for (const Layer& layer : d.layers) {
    const double r = coverageRadius(layer);
    for (const Stipple& s : layer.points) {
      cairo_new_sub_path(cr);
      cairo_arc(cr, s.position.x, s.position.y, r, 0, 2 * kPi);
    }
    const double* ink = layer.map ? layer.map->inkRgb : nullptr;
    if (d.invert) cairo_set_source_rgb(cr, 1, 1, 1);
    else cairo_set_source_rgb(cr, ink ? ink[0] : 0, ink ? ink[1] : 0, ink ? ink[2] : 0);
    cairo_fill(cr);
  }
}

void render(cairo_surface_t* surface, const Drawing& d, double scale) {
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, scale, scale);
  drawDots(cr, d);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) throw UserError(std::string("drawing failed: ") + cairo_status_to_string(status));
}

std::string csvText(const Drawing& d) {
  std::ostringstream out;
  out << "x,y,radius\n";
  out.precision(6);
  for (const Layer& layer : d.layers) {
    const double r = coverageRadius(layer);
    for (const Stipple& s : layer.points) out << s.position.x << ',' << s.position.y << ',' << r << '\n';
  }
  return out.str();
}

}  // namespace

bool isSupportedOutput(const std::string& path) {
  if (path == "-") return true;
  const std::string ext = extensionOf(path);
  return ext == ".svg" || ext == ".pdf" || ext == ".png" || ext == ".csv";
}

void writeDrawing(const Drawing& d, const std::string& path, const OutputOptions& o) {
  if (!isSupportedOutput(path)) throw UserError(path + ": unknown output format (use .svg, .pdf, .png or .csv)");
  const std::string ext = path == "-" ? ".svg" : extensionOf(path);
  if (ext == ".csv") return writeFileAtomically(path, csvText(d));
  const PageSize page = pageSize(d, o);
  const double scale = page.widthPt / d.width;  // points per map pixel
  if (path == "-") {
    std::ostringstream svg;
    auto write = [](void* closure, const unsigned char* data, unsigned int n) {
      static_cast<std::ostringstream*>(closure)->write(reinterpret_cast<const char*>(data), n);
      return CAIRO_STATUS_SUCCESS;
    };
    render(cairo_svg_surface_create_for_stream(write, &svg, page.widthPt, page.heightPt), d, scale);
    return writeFileAtomically("-", svg.str());
  }
  AtomicFile file(path);
  const std::string tmp = file.temporaryPath().string();
  if (ext == ".svg") render(cairo_svg_surface_create(tmp.c_str(), page.widthPt, page.heightPt), d, scale);
  else if (ext == ".pdf") render(cairo_pdf_surface_create(tmp.c_str(), page.widthPt, page.heightPt), d, scale);
  else {
    const int w = static_cast<int>(std::lround(page.widthPt / 72 * o.dpi));
    const int h = static_cast<int>(std::lround(page.heightPt / 72 * o.dpi));
    cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_t* cr = cairo_create(img);
    cairo_scale(cr, static_cast<double>(w) / d.width, static_cast<double>(w) / d.width);
    drawDots(cr, d);
    cairo_destroy(cr);
    const cairo_status_t status = cairo_surface_write_to_png(img, tmp.c_str());
    cairo_surface_destroy(img);
    if (status != CAIRO_STATUS_SUCCESS) throw UserError(path + ": " + cairo_status_to_string(status));
  }
  file.commit();
}

}  // namespace stipple
