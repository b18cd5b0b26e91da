// PDF and PNG through Cairo, from the same marks as the SVG text.
#include <cairo-pdf.h>
#include <cairo.h>


#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <tuple>
#include <vector>

#include "render/disc_coverage.hpp"
#include "render/scene.hpp"
#include "render/streamed_drawing.hpp"
#include "util/error.hpp"
#include "util/srgb.hpp"

namespace stipple {

namespace {

void tracePolyline(cairo_t* cr, const Polyline& line, bool closed) {
  if (line.empty()) return;
  cairo_move_to(cr, line[0].x, line[0].y);
  for (size_t i = 1; i < line.size(); ++i) cairo_line_to(cr, line[i].x, line[i].y);
  if (closed) cairo_close_path(cr);
}

// Circles and ellipses as true arcs (Cairo keeps them as Béziers in PDF);
// the rest as their outline polygons.
void traceMark(cairo_t* cr, const MarkLayer& layer, const Mark& m) {
  switch (layer.shape) {
    case MarkShape::Circle:
      cairo_new_sub_path(cr);
      cairo_arc(cr, m.center.x, m.center.y, m.radius, 0, 2 * kPi);
      return;
    case MarkShape::Ellipse:
      cairo_save(cr);  // the path stays in device space; only the transform is restored
      cairo_translate(cr, m.center.x, m.center.y);
      cairo_rotate(cr, m.angle);
      cairo_scale(cr, m.radius, m.radius / m.aspect);
      cairo_new_sub_path(cr);
      cairo_arc(cr, 0, 0, 1, 0, 2 * kPi);
      cairo_restore(cr);
      return;
    case MarkShape::Stroke:
      tracePolyline(cr, markOutlines(layer, m, 1).front(), false);
      return;
    case MarkShape::Square:
    case MarkShape::Glyph:
      for (const Polyline& contour : markOutlines(layer, m, 1)) tracePolyline(cr, contour, true);
      return;
  }
}

void setInk(cairo_t* cr, const Scene& scene, const MarkLayer& layer) {
  const RGB ink = scene.inkOf(layer);
  cairo_set_source_rgb(cr, ink.r, ink.g, ink.b);
}

void drawPenLayer(cairo_t* cr, const Scene& scene, const PenLayer& pen) {
  for (size_t k = 0; k < pen.paths.size(); ++k) tracePolyline(cr, pen.paths[k], pen.closed[k]);
  cairo_set_line_width(cr, scene.penWidth);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
}

// PDF dots as zero-length round-capped strokes, one stroke per distinct
// radius: viewers render those as exact discs (PDF 1.7, 8.5.3.2) and the file
// holds one point per dot instead of four Bézier curves, which is what makes
// 10^5 dots cheap to write and to compress.
void drawDots(cairo_t* cr, const MarkLayer& layer) {
  std::vector<std::pair<double, Vec2>> dots;
  dots.reserve(layer.marks.size());
  for (const Mark& m : layer.marks) dots.push_back({std::round(m.radius * 1e3) / 1e3, m.center});
  // In a total order (radius, then position): the same dots in any order, as a streamed
  // run gives them band by band, make the same strokes, the same bytes.
  std::sort(dots.begin(), dots.end(), [](const auto& a, const auto& b) {
    return std::tie(a.first, a.second.y, a.second.x) < std::tie(b.first, b.second.y, b.second.x);
  });
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (size_t i = 0; i < dots.size();) {
    const double radius = dots[i].first;
    for (; i < dots.size() && dots[i].first == radius; ++i) {
      cairo_move_to(cr, dots[i].second.x, dots[i].second.y);
      cairo_close_path(cr);
    }
    cairo_set_line_width(cr, 2 * radius);
    cairo_stroke(cr);
  }
}

enum class Surface { Vector, Raster };

void drawMarkLayer(cairo_t* cr, const MarkLayer& layer, Surface surface) {
  if (layer.shape == MarkShape::Circle && surface == Surface::Vector) return drawDots(cr, layer);
  if (layer.shape != MarkShape::Stroke) {
    // Filled in batches of neighbouring marks (the sampler's order is
    // spatially coherent): Cairo's scan converter then sweeps small areas.
    for (size_t i = 0; i < layer.marks.size(); ++i) {
      traceMark(cr, layer, layer.marks[i]);
      if (i % 512 == 511) cairo_fill(cr);
    }
    return cairo_fill(cr);
  }
  for (const Mark& m : layer.marks) traceMark(cr, layer, m);
  cairo_set_line_width(cr, layer.strokeWidth);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_stroke(cr);
}

void paintPaper(cairo_t* cr, const Scene& scene) {
  const RGB paper = scene.paper();
  cairo_set_source_rgb(cr, paper.r, paper.g, paper.b);
  cairo_paint(cr);
}

// Draws the scene's layers into a context whose user space is map pixels.
void drawLayers(cairo_t* cr, const Scene& scene, Surface surface) {
  for (size_t i = 0; i < scene.layers.size(); ++i) {
    // Each layer is drawn whole, then mixed with the others like inks on
    // paper (multiply) or lights on black (screen).
    if (scene.blendsLayers()) cairo_push_group(cr);
    setInk(cr, scene, scene.layers[i]);
    if (scene.plotter) drawPenLayer(cr, scene, scene.pen[i]);
    else drawMarkLayer(cr, scene.layers[i], surface);
    if (!scene.blendsLayers()) continue;
    cairo_pop_group_to_source(cr);
    cairo_set_operator(cr, scene.invert ? CAIRO_OPERATOR_SCREEN : CAIRO_OPERATOR_MULTIPLY);
    cairo_paint(cr);
    cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
  }
}

// Maps map pixels onto a surface of the page's size in `unitsPerMm`.
void placeOnPage(cairo_t* cr, const Page& page, double unitsPerMm) {
  const Vec2 offset = page.offsetMm();
  cairo_translate(cr, offset.x * unitsPerMm, offset.y * unitsPerMm);
  cairo_scale(cr, page.mmPerPixel() * unitsPerMm, page.mmPerPixel() * unitsPerMm);
}

void check(cairo_status_t status, const std::string& path) {
  if (status != CAIRO_STATUS_SUCCESS) throw UserError(path + ": " + cairo_status_to_string(status));
}

// Black, white and grey inks make a one-channel PNG: a third of the bytes.
bool isGrey(const Scene& scene) {
  return std::all_of(scene.layers.begin(), scene.layers.end(), [&](const MarkLayer& layer) {
    const RGB ink = scene.inkOf(layer);
    return ink.r == ink.g && ink.g == ink.b;
  });
}

// One layer's ink coverage (alpha in [0, 255]) at the PNG's resolution. Cairo's
// coverage is geometric, so it is linear in light; blending is done afterwards.
struct CoverageMask {
  cairo_surface_t* surface;
  explicit CoverageMask(int w, int h) : surface(cairo_image_surface_create(CAIRO_FORMAT_A8, w, h)) {}
  ~CoverageMask() { cairo_surface_destroy(surface); }
  CoverageMask(const CoverageMask&) = delete;
  CoverageMask& operator=(const CoverageMask&) = delete;
  const unsigned char* row(int y) const {
    return cairo_image_surface_get_data(surface) + static_cast<size_t>(y) * cairo_image_surface_get_stride(surface);
  }
};

// Draws into `mask` through `draw`, with map pixels as user space; the mask's first row
// is subpixel row `firstRow` of the whole PNG (an integer translation).
template <class Draw>
void drawCoverage(CoverageMask& mask, const Scene& scene, double dpi, int firstRow, const std::string& path,
                  const Draw& draw) {
  check(cairo_surface_status(mask.surface), path);
  cairo_t* cr = cairo_create(mask.surface);
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_GOOD);
  cairo_translate(cr, 0, -firstRow);
  placeOnPage(cr, scene.page, dpi / 25.4);
  draw(cr);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_flush(mask.surface);
  check(status, path);
}

void drawLayerCoverage(CoverageMask& mask, const Scene& scene, size_t i, double dpi, const std::string& path) {
  drawCoverage(mask, scene, dpi, 0, path, [&](cairo_t* cr) {
    if (scene.plotter) drawPenLayer(cr, scene, scene.pen[i]);
    else drawMarkLayer(cr, scene.layers[i], Surface::Raster);
  });
}

// A layer's discs as the share of each pixel's 8 x 8 samples inside their union
// (render/disc_coverage.hpp): the exact union at the samples, whatever the discs' order
// (so the in-memory run, which has the marks in the sampling order, and a streamed run,
// which has them band by band, draw the same strip), and the mean area right at any
// radius. Cairo's fill of the same arcs (flattened to polygons inside the circle) drew
// 0.6 % less ink at radius 6.6 px, more below, and took 58 % of a 12 MP PNG run.
// `firstRow`: the PNG row of the mask's row 0.
void drawDiscSamples(CoverageMask& mask, const Scene& scene, const MarkLayer& layer, double dpi, int firstRow,
                     const std::string& path) {
  check(cairo_surface_status(mask.surface), path);
  DiscCoverage coverage(cairo_image_surface_get_width(mask.surface), cairo_image_surface_get_height(mask.surface));
  const double perMm = dpi / 25.4, scale = scene.page.mmPerPixel() * perMm;
  const Vec2 offset = scene.page.offsetMm();
  for (const Mark& m : layer.marks)
    coverage.add(offset.x * perMm + m.center.x * scale, offset.y * perMm + m.center.y * scale - firstRow,
                 m.radius * scale);
  cairo_surface_flush(mask.surface);
  coverage.toAlpha(cairo_image_surface_get_data(mask.surface), cairo_image_surface_get_stride(mask.surface));
  cairo_surface_mark_dirty(mask.surface);
}

// Every layer is dots and no pen draws them: the PNG is drawn as disc samples, in strips.
bool onlyDiscs(const Scene& scene) {
  return !scene.plotter && std::all_of(scene.layers.begin(), scene.layers.end(),
                                       [](const MarkLayer& layer) { return layer.shape == MarkShape::Circle; });
}

// Linear light -> 8-bit sRGB through a table fine enough for the darkest steps
// (1/65535 in linear light is 0.05 of a code value).
class SrgbEncoder {
 public:
  SrgbEncoder() : table_(65536) {
    for (size_t i = 0; i < table_.size(); ++i)
      table_[i] = static_cast<unsigned char>(std::lround(255 * linearToSrgb(static_cast<double>(i) / 65535)));
  }
  // std::lround without its library call: v + 0.5 is exact in double for a float v in
  // [0, 65535], and truncation rounds it as lround does (half away from zero).
  unsigned char operator()(float linear) const {
    const float v = std::clamp(linear, 0.0f, 1.0f) * 65535;
    return table_[static_cast<size_t>(static_cast<double>(v) + 0.5)];
  }

 private:
  std::vector<unsigned char> table_;
};

// The light each pixel sends back, composed in linear light. On paper, a layer
// with coverage a of an ink of linear reflectance r keeps 1 − a(1 − r) of the
// light, and layers multiply (inks on paper); on black paper the complement
// inks emit a·c and lights combine as 1 − Π(1 − a·c) (screen).
// The masks are k times the PNG's size each way: a PNG pixel is the mean light
// of its k x k subpixels, as a viewer's eye averages it.
// `rows` PNG rows into `out` (rows * w * channels bytes), from masks of rows * k subpixel rows.
void composeRows(const Scene& scene, const std::vector<std::unique_ptr<CoverageMask>>& masks, int w, int rows,
                 int channels, int k, unsigned char* out) {
  // factor[layer][channel][alpha]: the fraction of light (or darkness, inverted) the layer keeps
  std::vector<std::array<std::array<float, 256>, 3>> factor(scene.layers.size());
  for (size_t i = 0; i < scene.layers.size(); ++i) {
    const RGB ink = scene.inkOf(scene.layers[i]);
    const double inkRgb[3] = {ink.r, ink.g, ink.b};
    for (int c = 0; c < 3; ++c) {
      const double linear = srgbToLinear(static_cast<float>(inkRgb[c]));
      for (int a = 0; a < 256; ++a)
        factor[i][c][a] = static_cast<float>(keptFraction(a / 255.0, linear, scene.invert));
    }
  }
  static const SrgbEncoder encode;
  std::vector<const unsigned char*> maskRows(masks.size());
  std::vector<float> light(static_cast<size_t>(w) * channels);
  const float perSubpixel = 1.0f / static_cast<float>(k * k);
  for (int y = 0; y < rows; ++y) {
    std::fill(light.begin(), light.end(), 0.0f);
    for (int sy = 0; sy < k; ++sy) {
      for (size_t i = 0; i < masks.size(); ++i) maskRows[i] = masks[i]->row(y * k + sy);
      for (int x = 0; x < w * k; ++x)
        for (int c = 0; c < channels; ++c) {
          float kept = 1;
          for (size_t i = 0; i < masks.size(); ++i) kept *= factor[i][c][maskRows[i][x]];
          light[static_cast<size_t>(x / k) * channels + c] += kept * perSubpixel;
        }
    }
    for (const float kept : light) *out++ = encode(scene.invert ? 1 - kept : kept);
  }
}

// Marks smaller than a pixel lose ink to Cairo's antialiasing (flattened arcs,
// partly covered pixels of neighbouring fills combined as if independent):
// 10^6 dots on a 512^2 image drew linear 0.28 for 0.19. They are drawn with
// subpixels instead, as many as give the mean mark a radius of 1.8 subpixels
// (measured: within 0.002 of the target then), at most 8 x 8, within the pixel limit.
int subpixelsPerPixel(const Scene& scene, std::optional<double> meanRadius, double dpi, int w, int h,
                      double maxPixels, int maxSide) {
  if (!meanRadius) return 1;
  const double pixelsPerMapPixel = scene.page.mmPerPixel() / 25.4 * dpi;
  const double radius = (scene.plotter ? scene.penWidth / 2 : *meanRadius) * pixelsPerMapPixel;
  int k = std::clamp(static_cast<int>(std::ceil(1.8 / std::max(radius, 1e-9))), 1, 8);
  while (k > 1 && (static_cast<double>(w) * h * k * k > maxPixels || std::max(w, h) * k > maxSide)) --k;
  return k;
}

// "{:g} x {:g}" of a size too large to draw.
std::string sizeText(double wide, double high) {
  char text[64];
  std::snprintf(text, sizeof text, "%g x %g", wide, high);
  return text;
}

// Discs as the PNG draws them (drawDiscSamples), in strips of rows: the samples take 8
// bytes a pixel, the strip's alone.
cv::Mat discCoverageOf(const MarkLayer& layer, int width, int height) {
  constexpr int kRows = 512;
  cv::Mat alpha(height, width, CV_8UC1);
  for (int top = 0; top < height; top += kRows) {
    const int rows = std::min(kRows, height - top);
    DiscCoverage samples(width, rows);
    for (const Mark& m : layer.marks)
      if (m.center.y + m.radius >= top && m.center.y - m.radius <= top + rows)
        samples.add(m.center.x, m.center.y - top, m.radius);
    samples.toAlpha(alpha.ptr(top), static_cast<int>(alpha.step));
  }
  cv::Mat coverage;
  alpha.convertTo(coverage, CV_32F, 1.0 / 255);
  return coverage;
}

}  // namespace

cv::Mat coverageOf(const MarkLayer& layer, int width, int height) {
  if (layer.shape == MarkShape::Circle) return discCoverageOf(layer, width, height);
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_A8, width, height);
  cairo_t* cr = cairo_create(surface);
  drawMarkLayer(cr, layer, Surface::Raster);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  const cv::Mat alpha(height, width, CV_8UC1, cairo_image_surface_get_data(surface),
                      static_cast<size_t>(cairo_image_surface_get_stride(surface)));
  cv::Mat coverage;
  alpha.convertTo(coverage, CV_32F, 1.0 / 255);
  cairo_surface_destroy(surface);
  return coverage;
}

struct PdfPage::State {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  ~State() {
    if (cr) cairo_destroy(cr);
    if (surface) cairo_surface_destroy(surface);
  }
};

PdfPage::PdfPage(const Scene& page, const std::string& path) : state_(std::make_unique<State>()), path_(path) {
  // PDF 1.7 Annex C: page sides of at most 14400 units (200 in), beyond which readers clip or refuse.
  constexpr double kMaxPagePt = 14400;
  if (page.page.widthPt() > kMaxPagePt + 1e-6 || page.page.heightPt() > kMaxPagePt + 1e-6)
    throw UserError(path + ": a PDF page of " + std::to_string(std::lround(page.page.widthMm)) + " x " +
                    std::to_string(std::lround(page.page.heightMm)) +
                    " mm is too large (at most 5080 mm, 200 in, a side): lower the size, or write SVG");
  state_->surface = cairo_pdf_surface_create(path.c_str(), page.page.widthPt(), page.page.heightPt());
  // An empty creation date makes Cairo leave /CreationDate out, the only part of its PDF
  // that changes from run to run: the same drawing is then the same bytes, like SVG and PNG.
  cairo_pdf_surface_set_metadata(state_->surface, CAIRO_PDF_METADATA_CREATE_DATE, "");
  state_->cr = cairo_create(state_->surface);
  placeOnPage(state_->cr, page.page, 72 / 25.4);
  paintPaper(state_->cr, page);
}

PdfPage::~PdfPage() = default;

void PdfPage::draw(const Scene& marks) {
  drawLayers(state_->cr, marks, Surface::Vector);
  check(cairo_status(state_->cr), path_);  // Cairo's NO_MEMORY, say
}

void PdfPage::finish() {
  cairo_destroy(state_->cr);
  state_->cr = nullptr;
  cairo_surface_finish(state_->surface);
  check(cairo_surface_status(state_->surface), path_);
}

void writePdf(const Scene& scene, const std::string& path) {
  PdfPage page(scene, path);
  page.draw(scene);
  page.finish();
}

namespace {

// A strip holds at most this many pixels (a byte of mask and 8 of disc samples each, a
// layer: 4.5 MB), and as many rows as hold this many of the drawing's marks on average,
// which bounds the dots a streamed run keeps until their strip is drawn. (Chosen when
// Cairo filled the discs, whose path it held whole: 200 000 dots on camera.png, one
// strip 6.7-7.0 s and 430 MB, 1024 dots a strip 2.4-2.6 s and 49 MB, 65536 4.7 s.)
constexpr double kStripSubpixels = 524288;
constexpr double kStripMarks = 1024;

// The mean radius of the equal-area circle of every mark, in map pixels (none: no marks).
std::optional<double> meanMarkRadius(const Scene& scene) {
  double radiusSum = 0;
  size_t marks = 0;
  for (const MarkLayer& layer : scene.layers)
    for (const Mark& m : layer.marks) radiusSum += std::sqrt(markArea(layer, m) / kPi), ++marks;
  if (marks == 0) return std::nullopt;
  return radiusSum / static_cast<double>(marks);
}

}  // namespace

PngRaster pngRaster(const Scene& scene, double dpi, size_t marks, const std::string& path) {
  // Sides in double first: an int would overflow for --width 1e9mm and slip past the check.
  const double wide = std::max(1.0, std::round(scene.page.widthMm / 25.4 * dpi));
  const double high = std::max(1.0, std::round(scene.page.heightMm / 25.4 * dpi));
  constexpr double kCairoLimit = 32767;  // pixels per side of a Cairo image surface
  // 2^28 pixels: a byte of coverage per layer and pixel plus the pixels handed to the PNG writer.
  constexpr double kMaxPixels = 268435456;
  if (!(wide <= kCairoLimit && high <= kCairoLimit && wide * high <= kMaxPixels))
    throw UserError(path + ": a PNG of " + sizeText(wide, high) +
                    " pixels is too large (at most 32767 a side and 268 million in all): lower --dpi or the "
                    "size, or write PDF or SVG");
  PngRaster r;
  r.width = static_cast<int>(wide), r.height = static_cast<int>(high);
  r.inStrips = onlyDiscs(scene);
  r.subpixels = r.inStrips ? 1
                           : subpixelsPerPixel(scene, meanMarkRadius(scene), dpi, r.width, r.height, kMaxPixels,
                                               static_cast<int>(kCairoLimit));
  r.channels = isGrey(scene) ? 1 : 3;
  const double subpixelsPerRow = static_cast<double>(r.width) * r.subpixels * r.subpixels;
  const double rows = std::min(kStripSubpixels / subpixelsPerRow, high * kStripMarks / std::max<double>(1, marks));
  r.stripRows = r.inStrips ? static_cast<int>(std::clamp(std::floor(rows), 1.0, high)) : r.height;
  return r;
}

namespace {

// The whole PNG's masks at once, drawn by Cairo: pen paths and marks other than discs.
void composeWhole(const Scene& scene, const PngRaster& r, double dpi, const std::string& path, unsigned char* out) {
  const int k = r.subpixels;
  std::vector<std::unique_ptr<CoverageMask>> masks;
  for (size_t i = 0; i < scene.layers.size(); ++i) {
    masks.push_back(std::make_unique<CoverageMask>(r.width * k, r.height * k));
    drawLayerCoverage(*masks.back(), scene, i, dpi * k, path);
  }
  composeRows(scene, masks, r.width, r.height, r.channels, k, out);
}

// Discs, strip by strip: each strip from the marks that reach it.
void composeStrips(const Scene& scene, const PngRaster& r, double dpi, const std::string& path, unsigned char* out) {
  // reaching[layer][strip]: the marks (indices) that reach the strip
  std::vector<std::vector<std::vector<size_t>>> reaching(scene.layers.size(),
                                                         std::vector<std::vector<size_t>>(static_cast<size_t>(r.strips())));
  for (size_t i = 0; i < scene.layers.size(); ++i)
    for (size_t m = 0; m < scene.layers[i].marks.size(); ++m) {
      const auto [first, last] = stripsReached(r, scene, dpi, scene.layers[i].marks[m]);
      for (int j = first; j <= last; ++j) reaching[i][static_cast<size_t>(j)].push_back(m);
    }
  std::vector<MarkLayer> layers;
  for (const MarkLayer& layer : scene.layers) layers.push_back(withoutMarks(layer));
  for (int j = 0; j < r.strips(); ++j) {
    for (size_t i = 0; i < layers.size(); ++i) {
      std::vector<size_t>& marks = reaching[i][static_cast<size_t>(j)];
      layers[i].marks.clear();
      for (const size_t m : marks) layers[i].marks.push_back(scene.layers[i].marks[m]);
      std::vector<size_t>().swap(marks);
    }
    drawPngStrip(r, scene, dpi, j, layers, out + static_cast<size_t>(j) * r.stripRows * r.width * r.channels, path);
  }
}

}  // namespace

MarkLayer withoutMarks(const MarkLayer& layer) {
  MarkLayer empty;
  empty.name = layer.name;
  std::copy(std::begin(layer.ink), std::end(layer.ink), std::begin(empty.ink));
  empty.shape = layer.shape;
  empty.strokeWidth = layer.strokeWidth;
  empty.glyph = layer.glyph;
  return empty;
}

std::pair<int, int> stripsReachedByRows(const PngRaster& r, const Scene& scene, double dpi, double top, double bottom) {
  // In PNG rows, one row wider each way than the disc: Cairo's arcs are Bézier curves,
  // which bulge out of the circle by up to 0.03 % of its radius.
  const double perMm = dpi / 25.4, scale = scene.page.mmPerPixel() * perMm;
  const double offset = scene.page.offsetMm().y * perMm, slack = 1 + 1e-3 * (bottom - top) * scale;
  const double first = std::floor((offset + top * scale - slack) / r.stripRows);
  const double last = std::floor((offset + bottom * scale + slack) / r.stripRows);
  return {static_cast<int>(std::clamp(first, 0.0, static_cast<double>(r.strips()))),
          static_cast<int>(std::clamp(last, -1.0, static_cast<double>(r.strips() - 1)))};
}

std::pair<int, int> stripsReached(const PngRaster& r, const Scene& scene, double dpi, const Mark& mark) {
  return stripsReachedByRows(r, scene, dpi, mark.center.y - mark.radius, mark.center.y + mark.radius);
}

void drawPngStrip(const PngRaster& r, const Scene& scene, double dpi, int strip, const std::vector<MarkLayer>& layers,
                  unsigned char* out, const std::string& path) {
  const int k = r.subpixels, first = strip * r.stripRows, rows = std::min(r.height - first, r.stripRows);
  std::vector<std::unique_ptr<CoverageMask>> masks;
  for (const MarkLayer& layer : layers) {
    masks.push_back(std::make_unique<CoverageMask>(r.width * k, rows * k));
    drawDiscSamples(*masks.back(), scene, layer, dpi * k, first * k, path);
  }
  composeRows(scene, masks, r.width, rows, r.channels, k, out);
}

void writePng(const Scene& scene, const std::string& path, double dpi, const RasterWriter& writeRaster) {
  size_t marks = 0;
  for (const MarkLayer& layer : scene.layers) marks += layer.marks.size();
  const PngRaster r = pngRaster(scene, dpi, marks, path);
  std::vector<unsigned char> pixels(static_cast<size_t>(r.width) * r.height * r.channels);
  if (r.inStrips) composeStrips(scene, r, dpi, path, pixels.data());
  else composeWhole(scene, r, dpi, path, pixels.data());
  writeRaster(path, {r.width, r.height, r.channels, pixels.data()});
}

}  // namespace stipple
