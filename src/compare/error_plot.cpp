#include "compare/error_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <array>

#include "compare/cairo_png.hpp"
#include "compare/compare_methods.hpp"
#include "core/geometry.hpp"

namespace stipple {

namespace {

struct Frame {
  double left = 80, right = 0, top = 50, bottom = 0;  // plot area in pixels
  double logMin = 0, logMax = 0, yMin = 0, yMax = 0;   // data ranges (log10 seconds, dB)
  double px(double seconds) const { return left + (std::log10(seconds) - logMin) / (logMax - logMin) * (right - left); }
  double py(double db) const { return bottom - (db - yMin) / (yMax - yMin) * (bottom - top); }
};

struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

double niceStep(double range) {
  for (double step : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0})
    if (range / step <= 10) return step;
  return 50;
}

Frame frameFor(const std::vector<MethodRow>& rows, const PlotOptions& o) {
  Frame f;
  f.right = o.width - 40.0;
  f.bottom = o.height - 70.0;
  double tMin = 1e300, tMax = 0, dbMin = 1e300, dbMax = -1e300;
  for (const MethodRow& r : rows) {
    const double t = std::max(r.seconds.median, 1e-7);
    tMin = std::min(tMin, t), tMax = std::max(tMax, t);
    const double db = finiteOr(r.error.shiftedPsnr, 100);
    dbMin = std::min(dbMin, db), dbMax = std::max(dbMax, db);
  }
  f.logMin = std::floor(std::log10(tMin));
  // A marker right at a decade line gets that decade's room for its label.
  f.logMax = std::max(f.logMin + 1, std::ceil(std::log10(tMax) + 0.1));
  const double step = niceStep(std::max(dbMax - dbMin, 1.0));
  f.yMin = std::floor(dbMin / step) * step - step / 2;
  f.yMax = std::ceil(dbMax / step) * step + step / 2;
  return f;
}

std::string timeLabel(double seconds) {
  char text[32];
  if (seconds < 1e-3) std::snprintf(text, sizeof text, "%g µs", seconds * 1e6);
  else if (seconds < 1) std::snprintf(text, sizeof text, "%g ms", seconds * 1e3);
  else std::snprintf(text, sizeof text, "%g s", seconds);
  return text;
}

void centredText(cairo_t* cr, const std::string& text, double x, double y) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_move_to(cr, x - e.width / 2 - e.x_bearing, y);
  cairo_show_text(cr, text.c_str());
}

void drawTimeAxis(cairo_t* cr, const Frame& f) {
  for (double d = f.logMin; d <= f.logMax; ++d)
    for (int m = 1; m < 10 && d + std::log10(m) <= f.logMax + 1e-9; ++m) {
      const double x = f.px(m * std::pow(10.0, d));
      cairo_set_source_rgb(cr, m == 1 ? 0.8 : 0.93, m == 1 ? 0.8 : 0.93, m == 1 ? 0.8 : 0.93);
      cairo_move_to(cr, x, f.top);
      cairo_line_to(cr, x, f.bottom);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_move_to(cr, x, f.bottom);
      cairo_line_to(cr, x, f.bottom + (m == 1 ? 8 : 4));
      cairo_stroke(cr);
      if (m == 1) centredText(cr, timeLabel(std::pow(10.0, d)), x, f.bottom + 22);
    }
  centredText(cr, "median wall time per run (log scale)", (f.left + f.right) / 2, f.bottom + 48);
}

void drawErrorAxis(cairo_t* cr, const Frame& f) {
  const double step = niceStep(f.yMax - f.yMin - 1e-9);
  for (double db = std::ceil(f.yMin / step) * step; db <= f.yMax; db += step) {
    const double y = f.py(db);
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_move_to(cr, f.left, y);
    cairo_line_to(cr, f.right, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    char text[16];
    std::snprintf(text, sizeof text, "%g", db);
    cairo_text_extents_t e;
    cairo_text_extents(cr, text, &e);
    cairo_move_to(cr, f.left - 8 - e.width, y + e.height / 2);
    cairo_show_text(cr, text);
  }
  cairo_save(cr);
  cairo_translate(cr, 22, (f.top + f.bottom) / 2);
  cairo_rotate(cr, -std::numbers::pi / 2);
  centredText(cr, "PSNR at best sub-pixel shift (dB, higher is better)", 0, 0);
  cairo_restore(cr);
}

void setFamilyColour(cairo_t* cr, const std::string& family) {
  static const std::map<std::string, std::array<double, 3>> colours = {
      {"error diffusion", {0.85, 0.33, 0.10}}, {"ordered dither", {0.13, 0.47, 0.71}},
      {"stippling", {0.17, 0.63, 0.17}},        {"CDF sampling", {0.58, 0.40, 0.74}},
      {"noise", {0.5, 0.5, 0.5}}};
  const auto found = colours.find(family);
  const std::array<double, 3> c = found == colours.end() ? std::array<double, 3>{0, 0, 0} : found->second;
  cairo_set_source_rgb(cr, c[0], c[1], c[2]);
}

// Where a label may go: right of its marker, then left, then centred above
// and below, at growing vertical distances (a crowd of markers pushes it out).
std::vector<Vec2> labelOffsets(double width) {
  std::vector<Vec2> offsets;
  for (double dy : {4.0, -8.0, 16.0, -20.0, 28.0, -32.0, 40.0, -44.0, 52.0, -56.0, 64.0})
    for (double dx : {7.0, -width - 7})
      offsets.push_back({dx, dy});
  offsets.insert(offsets.begin() + 6, {{-width / 2, -9}, {-width / 2, 19}});
  return offsets;
}

// The label beside its marker, at the first offset that stays in the frame and
// keeps clear of the markers and of the labels already placed; a label pushed
// away from its marker gets a thin leader line.
void drawLabel(cairo_t* cr, const std::string& text, Vec2 marker, const Frame& f, std::vector<Box>& placed) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  const double w = e.x_advance, h = e.height;
  auto boxAt = [&](Vec2 o) { return Box{marker.x + o.x, marker.y + o.y - h, marker.x + o.x + w, marker.y + o.y + 2}; };
  auto fits = [&](const Box& b) {
    return b.x0 >= f.left && b.x1 <= f.right && b.y0 >= f.top && b.y1 <= f.bottom &&
           std::none_of(placed.begin(), placed.end(), [&](const Box& p) { return p.overlaps(b); });
  };
  const std::vector<Vec2> offsets = labelOffsets(w);
  Vec2 chosen = offsets.front();
  for (const Vec2& o : offsets)
    if (fits(boxAt(o))) {
      chosen = o;
      break;
    }
  const Box box = boxAt(chosen);
  placed.push_back(box);
  if (std::abs(chosen.y) > 20) {
    const double x = chosen.x > 0 ? box.x0 - 2 : chosen.x < -w ? box.x1 + 2 : (box.x0 + box.x1) / 2;
    cairo_move_to(cr, marker.x, marker.y);
    cairo_line_to(cr, x, (box.y0 + box.y1) / 2);
    cairo_stroke(cr);
  }
  cairo_move_to(cr, box.x0, box.y1 - 2);
  cairo_show_text(cr, text.c_str());
}

void drawLegend(cairo_t* cr, const std::vector<MethodRow>& rows, const Frame& f) {
  std::vector<std::string> families;
  for (const MethodRow& r : rows)
    if (std::find(families.begin(), families.end(), r.family) == families.end()) families.push_back(r.family);
  double x = f.left;
  for (const std::string& family : families) {
    setFamilyColour(cr, family);
    cairo_arc(cr, x + 5, f.top - 14, 4.5, 0, 2 * std::numbers::pi);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, x + 14, f.top - 10);
    cairo_show_text(cr, family.c_str());
    cairo_text_extents_t e;
    cairo_text_extents(cr, family.c_str(), &e);
    x += e.x_advance + 34;
  }
}

// The fast front: raw Penrose, the table, then relax-K for growing K, joined
// in that order (those of them that ran), so the plot shows what each stage buys.
void drawRelaxationFront(cairo_t* cr, const std::vector<MethodRow>& rows, const std::vector<Vec2>& markers) {
  std::vector<std::string> order{"penrose", "penrose-table"};
  for (int k : kRelaxIterations) order.push_back("relax-" + std::to_string(k));
  std::vector<Vec2> path;
  for (const std::string& name : order)
    for (size_t i = 0; i < rows.size(); ++i)
      if (rows[i].name == name) path.push_back(markers[i]);
  if (path.size() < 2) return;
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
  cairo_set_line_width(cr, 1.2);
  cairo_move_to(cr, path[0].x, path[0].y);
  for (size_t i = 1; i < path.size(); ++i) cairo_line_to(cr, path[i].x, path[i].y);
  cairo_stroke(cr);
}

}  // namespace

void writeErrorPlot(const std::vector<MethodRow>& rows, const PlotOptions& options, const std::string& path) {
  SurfacePtr surface = whiteSurface(options.width, options.height);
  ContextPtr owner = contextFor(surface.get());
  cairo_t* cr = owner.get();
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 12);
  cairo_set_line_width(cr, 1);
  if (!rows.empty()) {
    const Frame f = frameFor(rows, options);
    drawTimeAxis(cr, f);
    drawErrorAxis(cr, f);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, f.left, f.top, f.right - f.left, f.bottom - f.top);
    cairo_stroke(cr);
    drawLegend(cr, rows, f);
    std::vector<Vec2> markers;
    std::vector<Box> placed;
    for (const MethodRow& r : rows) {
      markers.push_back({f.px(std::max(r.seconds.median, 1e-7)), f.py(finiteOr(r.error.shiftedPsnr, 100))});
      placed.push_back({markers.back().x - 5, markers.back().y - 5, markers.back().x + 5, markers.back().y + 5});
    }
    drawRelaxationFront(cr, rows, markers);
    for (size_t i = 0; i < rows.size(); ++i) {
      setFamilyColour(cr, rows[i].family);
      cairo_arc(cr, markers[i].x, markers[i].y, 4.5, 0, 2 * std::numbers::pi);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      cairo_set_line_width(cr, 0.5);
      drawLabel(cr, rows[i].name, markers[i], f, placed);
    }
  }
  cairo_set_font_size(cr, 14);
  cairo_set_source_rgb(cr, 0, 0, 0);
  centredText(cr, options.title, options.width / 2.0, 18);
  writeSurfacePng(surface.get(), path);
}

}  // namespace stipple
