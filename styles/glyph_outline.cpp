#include "styles/glyph_outline.hpp"

#include <cairo.h>
#include <fontconfig/fontconfig.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <pugixml.hpp>

#include "util/error.hpp"
#include "util/read_file.hpp"

namespace stipple {

namespace {

std::vector<Polyline> flatPathContours(cairo_t* cr) {
  cairo_path_t* path = cairo_copy_path_flat(cr);
  std::vector<Polyline> contours;
  for (int i = 0; i < path->num_data; i += path->data[i].header.length) {
    const cairo_path_data_t* d = &path->data[i];
    if (d->header.type == CAIRO_PATH_MOVE_TO) contours.emplace_back();
    if ((d->header.type == CAIRO_PATH_MOVE_TO || d->header.type == CAIRO_PATH_LINE_TO) && !contours.empty())
      contours.back().push_back({d[1].point.x, d[1].point.y});
  }
  cairo_path_destroy(path);
  std::erase_if(contours, [](const Polyline& c) { return c.size() < 3; });
  return contours;
}

// Filled area by rasterising at 100 pixels per unit: exact enough for tone, any winding.
double inkAreaOf(const std::vector<Polyline>& unitContours) {
  constexpr int kPixelsPerUnit = 100, kSize = 2 * kPixelsPerUnit;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_A8, kSize, kSize);
  cairo_t* cr = cairo_create(surface);
  cairo_translate(cr, kPixelsPerUnit, kPixelsPerUnit);
  cairo_scale(cr, kPixelsPerUnit, kPixelsPerUnit);
  for (const Polyline& c : unitContours) {
    cairo_move_to(cr, c[0].x, c[0].y);
    for (const Vec2& p : c) cairo_line_to(cr, p.x, p.y);
    cairo_close_path(cr);
  }
  cairo_fill(cr);
  cairo_surface_flush(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  double covered = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) covered += data[y * stride + x] / 255.0;
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  return covered / (kPixelsPerUnit * kPixelsPerUnit);
}

// SVG path data, the subset that needs no arc or transform maths.
class PathDataReader {
 public:
  explicit PathDataReader(const std::string& d) : d_(d) {}

  std::vector<Polyline> contours() {
    char command = 0;
    while (skipSeparators(), pos_ < d_.size()) {
      if (std::isalpha(static_cast<unsigned char>(d_[pos_]))) command = d_[pos_++];
      else if (command == 0) fail("path data must start with a command");
      apply(command);
      if (command == 'M') command = 'L';  // later pairs after a moveto are linetos
      if (command == 'm') command = 'l';
    }
    return std::move(contours_);
  }

 private:
  void apply(char command) {
    const bool relative = std::islower(static_cast<unsigned char>(command));
    const Vec2 base = relative ? current_ : Vec2{};
    switch (std::toupper(static_cast<unsigned char>(command))) {
      case 'M': moveTo(base + point()); break;
      case 'L': lineTo(base + point()); break;
      case 'H': lineTo({(relative ? current_.x : 0) + number(), current_.y}); break;
      case 'V': lineTo({current_.x, (relative ? current_.y : 0) + number()}); break;
      case 'C': { const Vec2 c1 = base + point(), c2 = base + point(); cubicTo(c1, c2, base + point()); break; }
      case 'S': { const Vec2 c2 = base + point(); cubicTo(reflected(), c2, base + point()); break; }
      case 'Q': { const Vec2 c = base + point(); quadTo(c, base + point()); break; }
      case 'T': quadTo(reflected(), base + point()); break;
      case 'Z': current_ = start_; lastControl_ = current_; break;
      case 'A': fail("arcs (A) are not supported: convert them to curves first");
      default: fail(std::string("unknown path command '") + command + "'");
    }
  }

  void moveTo(Vec2 p) {
    contours_.emplace_back().push_back(p);
    current_ = start_ = lastControl_ = p;
  }
  void lineTo(Vec2 p) {
    if (contours_.empty()) contours_.emplace_back().push_back(current_);
    contours_.back().push_back(p);
    current_ = lastControl_ = p;
  }
  void cubicTo(Vec2 c1, Vec2 c2, Vec2 end) {
    const Vec2 p0 = current_;
    for (int i = 1; i <= kCurveSegments; ++i) {
      const double t = static_cast<double>(i) / kCurveSegments, u = 1 - t;
      lineTo(u * u * u * p0 + 3 * u * u * t * c1 + 3 * u * t * t * c2 + t * t * t * end);
    }
    lastControl_ = c2;
  }
  void quadTo(Vec2 c, Vec2 end) {
    const Vec2 p0 = current_;
    for (int i = 1; i <= kCurveSegments; ++i) {
      const double t = static_cast<double>(i) / kCurveSegments, u = 1 - t;
      lineTo(u * u * p0 + 2 * u * t * c + t * t * end);
    }
    lastControl_ = c;
  }
  // The smooth curve commands mirror the previous control point about the current point.
  Vec2 reflected() const { return 2 * current_ - lastControl_; }

  void skipSeparators() {
    while (pos_ < d_.size() && (std::isspace(static_cast<unsigned char>(d_[pos_])) || d_[pos_] == ',')) ++pos_;
  }
  double number() {
    skipSeparators();
    const char* begin = d_.c_str() + pos_;
    char* end = nullptr;
    const double x = std::strtod(begin, &end);
    if (end == begin) fail("expected a number at offset " + std::to_string(pos_));
    pos_ += static_cast<size_t>(end - begin);
    return x;
  }
  Vec2 point() {
    const double x = number();
    return {x, number()};
  }
  [[noreturn]] static void fail(const std::string& why) { throw UserError("glyph SVG: " + why); }

  static constexpr int kCurveSegments = 12;
  const std::string& d_;
  size_t pos_ = 0;
  Vec2 current_, start_, lastControl_;
  std::vector<Polyline> contours_;
};

Polyline pointsAttribute(const char* text) {
  Polyline out;
  const std::string s = std::string("M ") + text;
  for (Polyline& c : PathDataReader(s).contours()) out.insert(out.end(), c.begin(), c.end());
  return out;
}

Polyline ellipsePolygon(double cx, double cy, double rx, double ry) {
  constexpr int kSegments = 48;
  Polyline out;
  for (int i = 0; i < kSegments; ++i)
    out.push_back({cx + rx * std::cos(2 * kPi * i / kSegments), cy + ry * std::sin(2 * kPi * i / kSegments)});
  return out;
}

void addShape(const pugi::xml_node& node, std::vector<Polyline>& contours) {
  const std::string tag = node.name();
  const auto num = [&](const char* name) { return node.attribute(name).as_double(); };
  if (tag == "path") {
    for (Polyline& c : PathDataReader(node.attribute("d").as_string()).contours()) contours.push_back(std::move(c));
  } else if (tag == "polygon") {
    contours.push_back(pointsAttribute(node.attribute("points").as_string()));
  } else if (tag == "rect") {
    const double x = num("x"), y = num("y"), w = num("width"), h = num("height");
    contours.push_back({{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}});
  } else if (tag == "circle") {
    contours.push_back(ellipsePolygon(num("cx"), num("cy"), num("r"), num("r")));
  } else if (tag == "ellipse") {
    contours.push_back(ellipsePolygon(num("cx"), num("cy"), num("rx"), num("ry")));
  } else {
    return;
  }
  if (!node.attribute("transform").empty())
    throw UserError("glyph SVG: transform attributes are not supported (apply them to the paths first)");
}

size_t pointCount(const std::vector<Polyline>& contours) {
  size_t total = 0;
  for (const Polyline& c : contours) total += c.size();
  return total;
}

// Outlines past kMaxGlyphPoints: Douglas-Peucker (OpenCV's) at kGlyphTolerance of the
// half side, far below a pixel at mark size, so that a 200 000-point outline no longer
// costs 200 000 segments a mark; refused if that is not enough.
void simplify(std::vector<Polyline>& unitContours) {
  if (pointCount(unitContours) <= kMaxGlyphPoints) return;
  for (Polyline& c : unitContours) {
    std::vector<cv::Point2f> in, out;
    for (const Vec2& p : c) in.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    cv::approxPolyDP(in, out, kGlyphTolerance, true);
    if (out.size() < 3) continue;  // a contour smaller than the tolerance keeps its points
    c.clear();
    for (const cv::Point2f& p : out) c.push_back({p.x, p.y});
  }
  if (const size_t total = pointCount(unitContours); total > kMaxGlyphPoints)
    throw UserError("glyph outline has " + std::to_string(total) + " points after simplification (at most " +
                    std::to_string(kMaxGlyphPoints) + "): simplify it");
}

}  // namespace

Glyph normalisedGlyph(std::vector<Polyline> contours) {
  std::erase_if(contours, [](const Polyline& c) { return c.size() < 3; });
  if (contours.empty()) throw UserError("glyph has no filled outline");
  for (const Polyline& c : contours)
    for (const Vec2& p : c)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw UserError("glyph outline has a coordinate that is not a finite number");
  Rect box{1e300, 1e300, -1e300, -1e300};
  for (const Polyline& c : contours)
    for (const Vec2& p : c) box = {std::min(box.x0, p.x), std::min(box.y0, p.y), std::max(box.x1, p.x), std::max(box.y1, p.y)};
  const double halfSide = std::max(box.width(), box.height()) / 2;
  if (!(halfSide > 0)) throw UserError("glyph outline has no extent");
  const Vec2 centre{(box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2};
  for (Polyline& c : contours)
    for (Vec2& p : c) p = (1 / halfSide) * (p - centre);
  simplify(contours);
  Glyph glyph;
  glyph.inkArea = inkAreaOf(contours);
  glyph.contours = std::move(contours);
  if (glyph.inkArea <= 0) throw UserError("glyph outline covers no area");
  return glyph;
}

namespace {

// Cairo's font selection falls back to another font for a family that is not
// installed; a user who named one should hear that instead. The generic names
// fontconfig resolves (sans-serif, serif, monospace, ...) are accepted as such.
void checkFontInstalled(const std::string& family) {
  static const char* const kGeneric[] = {"sans-serif", "sans", "serif", "monospace", "mono", "cursive", "fantasy",
                                         "system-ui", "emoji", "math"};
  for (const char* generic : kGeneric)
    if (FcStrCmpIgnoreCase(reinterpret_cast<const FcChar8*>(generic), reinterpret_cast<const FcChar8*>(family.c_str())) == 0)
      return;
  FcPattern* pattern = FcPatternCreate();
  FcPatternAddString(pattern, FC_FAMILY, reinterpret_cast<const FcChar8*>(family.c_str()));
  FcObjectSet* properties = FcObjectSetBuild(FC_FAMILY, nullptr);
  FcFontSet* fonts = FcFontList(nullptr, pattern, properties);
  const bool found = fonts && fonts->nfont > 0;
  if (fonts) FcFontSetDestroy(fonts);
  FcObjectSetDestroy(properties);
  FcPatternDestroy(pattern);
  if (!found)
    throw UserError("style glyph: font '" + family + "' is not installed ('fc-list : family' lists the fonts)");
}

}  // namespace

Glyph characterGlyph(const std::string& utf8, const std::string& fontFamily) {
  if (utf8.empty()) throw UserError("style glyph: char= is empty");
  checkFontInstalled(fontFamily);
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
  cairo_t* cr = cairo_create(surface);
  cairo_select_font_face(cr, fontFamily.c_str(), CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 100);  // large, so that hinting does not bend the outline
  cairo_set_tolerance(cr, 0.05);
  cairo_text_path(cr, utf8.c_str());
  std::vector<Polyline> contours = flatPathContours(cr);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  if (contours.empty()) throw UserError("style glyph: font '" + fontFamily + "' has no outline for '" + utf8 + "'");
  return normalisedGlyph(std::move(contours));
}

Glyph svgGlyph(const std::string& path) {
  pugi::xml_document doc;
  const std::string text = readSmallFile(path, "glyph SVG", 16 << 20);
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
  if (!parsed) throw UserError(path + ": not a readable SVG file (" + parsed.description() + ")");
  std::vector<Polyline> contours;
  for (const pugi::xpath_node& x : doc.select_nodes("//*")) {
    const pugi::xml_node node = x.node();
    if (std::string(node.name()) == "g" && !node.attribute("transform").empty())
      throw UserError(path + ": group transforms are not supported (apply them to the paths first)");
    addShape(node, contours);
  }
  if (contours.empty()) throw UserError(path + ": no path, polygon, rect, circle or ellipse found");
  return normalisedGlyph(std::move(contours));
}

}  // namespace stipple
