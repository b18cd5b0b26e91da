// SVG written as text from the marks: one <g> per ink layer carrying the
// Inkscape layer attributes and the paint, then bare elements with
// coordinates at two decimals (1/100 map pixel is far below what any print
// or plotter resolves). Cairo's SVG surface would repeat a style per path.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string_view>

#include "render/scene.hpp"
#include "util/text_sink.hpp"

namespace stipple {

namespace {

// Copies a literal without its terminating zero; the length is known at compile time.
template <size_t N>
char* put(char* at, const char (&literal)[N]) {
  std::memcpy(at, literal, N - 1);
  return at + N - 1;
}

// A number with at most `decimals` decimals, trailing zeros dropped, at `start`
// (kMaxFixedChars of room); returns the end.
char* numberAt(char* start, double x, int decimals) {
  char* end = writeFixed(start, x, decimals);
  if (end - start > 64) {  // beyond 10^60: no coordinate of a drawing (what a 64-character buffer refused)
    *start = '0';
    return start + 1;
  }
  if (decimals > 0) {
    while (end[-1] == '0') --end;
    if (end[-1] == '.') --end;
  }
  if (end - start == 2 && start[0] == '-' && start[1] == '0') {  // "-0" is "0"
    *start = '0';
    end = start + 1;
  }
  return end;
}

class SvgText {
 public:
  explicit SvgText(TextSink& out) : out_(out) {}

  SvgText& operator<<(const char* s) {
    out_ << std::string_view(s);
    return *this;
  }
  SvgText& operator<<(const std::string& s) {
    out_ << std::string_view(s);
    return *this;
  }
  SvgText& num(double x, int decimals = 2) {
    out_.advance(numberAt(out_.room(kMaxFixedChars), x, decimals));
    return *this;
  }
  SvgText& attr(const char* name, double x, int decimals = 2) {
    const size_t length = std::strlen(name);
    char* at = out_.room(length + kMaxFixedChars + 4);
    *at++ = ' ';
    std::memcpy(at, name, length);
    at = put(at + length, "=\"");
    at = put(numberAt(at, x, decimals), "\"");
    out_.advance(at);
    return *this;
  }
  // The most common mark, in one reservation: a million of them is most of a large SVG.
  void circle(const Mark& m) {
    char* at = put(out_.room(3 * kMaxFixedChars + 32), "<circle cx=\"");
    at = put(numberAt(at, m.center.x, 2), "\" cy=\"");
    at = put(numberAt(at, m.center.y, 2), "\" r=\"");
    out_.advance(put(numberAt(at, m.radius, 2), "\"/>\n"));
  }

 private:
  TextSink& out_;
};

std::string escapedXml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

double degrees(double radians) { return radians * 180 / kPi; }

std::string hexColour(const RGB& c) {
  char buffer[8];
  const auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buffer;
}

void rotation(SvgText& svg, const Mark& m) {
  if (std::abs(m.angle) < 1e-9) return;
  svg << " transform=\"rotate(";
  svg.num(degrees(m.angle), 1) << " ";
  svg.num(m.center.x) << " ";
  svg.num(m.center.y) << ")\"";
}

void writeMark(SvgText& svg, const MarkLayer& layer, const Mark& m) {
  switch (layer.shape) {
    case MarkShape::Circle:
      svg.circle(m);
      return;
    case MarkShape::Square:
      svg << "<rect";
      svg.attr("x", m.center.x - m.radius).attr("y", m.center.y - m.radius);
      svg.attr("width", 2 * m.radius).attr("height", 2 * m.radius);
      rotation(svg, m);
      svg << "/>\n";
      return;
    case MarkShape::Ellipse:
      svg << "<ellipse";
      svg.attr("cx", m.center.x).attr("cy", m.center.y).attr("rx", m.radius).attr("ry", m.radius / m.aspect);
      rotation(svg, m);
      svg << "/>\n";
      return;
    case MarkShape::Stroke: {
      const Vec2 half = m.radius * Vec2{std::cos(m.angle), std::sin(m.angle)};
      svg << "<line";
      svg.attr("x1", m.center.x - half.x).attr("y1", m.center.y - half.y);
      svg.attr("x2", m.center.x + half.x).attr("y2", m.center.y + half.y) << "/>\n";
      return;
    }
    case MarkShape::Glyph:
      svg << "<use xlink:href=\"#glyph\" transform=\"translate(";
      svg.num(m.center.x) << " ";
      svg.num(m.center.y) << ")";
      if (std::abs(m.angle) >= 1e-9) {
        svg << " rotate(";
        svg.num(degrees(m.angle), 1) << ")";
      }
      svg << " scale(";
      svg.num(m.radius, 3) << ")\"/>\n";
      return;
  }
}

void pathData(SvgText& svg, const Polyline& line, bool closed, int decimals) {
  svg << "M";
  for (size_t i = 0; i < line.size(); ++i) {
    if (i == 1) svg << "L";
    else if (i > 1) svg << " ";
    svg.num(line[i].x, decimals) << ",";
    svg.num(line[i].y, decimals);
  }
  if (closed) svg << "Z";
}

void glyphSymbol(SvgText& svg, const Glyph& glyph) {
  svg << "<defs><symbol id=\"glyph\" overflow=\"visible\"><path d=\"";
  for (const Polyline& contour : glyph.contours) pathData(svg, contour, true, 4);
  svg << "\"/></symbol></defs>\n";
}

void openLayer(SvgText& svg, const Scene& scene, const MarkLayer& layer, size_t index) {
  svg << "<g inkscape:groupmode=\"layer\" id=\"layer" << std::to_string(index + 1) << "\" inkscape:label=\""
      << escapedXml(layer.name) << "\"";
  const std::string ink = hexColour(scene.inkOf(layer));
  if (scene.plotter) {
    svg << " fill=\"none\" stroke=\"" << ink << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
    svg.attr("stroke-width", scene.penWidth, 3);
  } else if (layer.shape == MarkShape::Stroke) {
    svg << " fill=\"none\" stroke=\"" << ink << "\"";
    svg.attr("stroke-width", layer.strokeWidth, 3);
  } else {
    svg << " fill=\"" << ink << "\"";
  }
  if (scene.blendsLayers()) svg << " style=\"mix-blend-mode:" << (scene.invert ? "screen" : "multiply") << "\"";
  svg << ">\n";
}

}  // namespace

void writeSvg(const Scene& scene, TextSink& out) {
  SvgText svg(out);
  const Page& page = scene.page;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
      << "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\"";
  svg << " width=\"";
  svg.num(page.widthMm, 3) << "mm\" height=\"";
  svg.num(page.heightMm, 3) << "mm\"";
  // User units stay map pixels; the view box spans the whole sheet, margins included.
  const Vec2 corner = page.homePixels();
  const double sheetWidth = page.widthMm / page.mmPerPixel(), sheetHeight = page.heightMm / page.mmPerPixel();
  svg << " viewBox=\"";
  svg.num(corner.x, 3) << " ";
  svg.num(corner.y, 3) << " ";
  svg.num(sheetWidth, 3) << " ";
  svg.num(sheetHeight, 3) << "\">\n";
  if (scene.invert && !scene.plotter) {  // a pen cannot paint the paper: plot on black paper
    svg << "<rect";
    svg.attr("x", corner.x, 3).attr("y", corner.y, 3).attr("width", sheetWidth, 3).attr("height", sheetHeight, 3);
    svg << " fill=\"#000000\"/>\n";
  }
  for (const MarkLayer& layer : scene.layers)
    if (!scene.plotter && layer.shape == MarkShape::Glyph && layer.glyph) {
      glyphSymbol(svg, *layer.glyph);
      break;
    }
  for (size_t i = 0; i < scene.layers.size(); ++i) {
    openLayer(svg, scene, scene.layers[i], i);
    if (scene.plotter) {
      const PenLayer& pen = scene.pen[i];
      for (size_t k = 0; k < pen.paths.size(); ++k) {
        svg << "<path d=\"";
        pathData(svg, pen.paths[k], pen.closed[k], 2);
        svg << "\"/>\n";
      }
    } else {
      forEachMark(scene, i, [&](const Mark& m) { writeMark(svg, scene.layers[i], m); });
    }
    svg << "</g>\n";
  }
  svg << "</svg>\n";
}

std::string svgText(const Scene& scene) {
  return textOf([&](TextSink& out) { writeSvg(scene, out); });
}

}  // namespace stipple
