// SVG written from the marks: valid XML, one mark element per point, paint set
// once per Inkscape layer, short numbers, the asked physical size; and,
// rendered back to a raster, the same picture as the PNG back end.
#include <cairo.h>
#include <gtest/gtest.h>

#include <pugixml.hpp>
#include <charconv>
#include <random>
#include <regex>
#include <sstream>

#include "render/scene.hpp"
#include "styles/style.hpp"
#include "tests/drawing_fixtures.hpp"
#include "tests/test_support.hpp"

namespace stipple {
namespace {

pugi::xml_document writeAndParse(const Drawing& drawing, const OutputOptions& options, const std::string& name) {
  const std::string path = testing::temporaryPath(name);
  writeDrawing(drawing, path, options);
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(path.c_str())) << path;
  return doc;
}

size_t count(const pugi::xml_node& node, const char* tag) {
  return node.select_nodes((std::string(".//") + tag).c_str()).size();
}

OutputOptions withStyle(const std::string& style) {
  OutputOptions o;
  o.style = style;
  return o;
}

class SvgOutput : public ::testing::Test {
 protected:
  ImportanceMap map = fixtures::photoLikeMap(300, 200);
  Drawing drawing = fixtures::drawingOf(map, 3000);
  size_t points() const { return drawing.layers[0].points.size(); }
};

TEST_F(SvgOutput, OneCircleperDotInOneInkscapeLayerWithItsFillSetOnce) {
  const pugi::xml_document doc = writeAndParse(drawing, {}, "dots.svg");
  const pugi::xml_node svg = doc.child("svg");
  const pugi::xpath_node_set layers = svg.select_nodes("g[@inkscape:groupmode='layer']");
  ASSERT_EQ(layers.size(), 1u);
  const pugi::xml_node layer = layers[0].node();
  EXPECT_STREQ(layer.attribute("inkscape:label").as_string(), "ink");
  EXPECT_STREQ(layer.attribute("fill").as_string(), "#000000");
  EXPECT_EQ(count(layer, "circle"), points());
  const std::regex shortNumber(R"(-?\d+(\.\d{1,2})?)");
  for (const pugi::xml_node& c : layer.children("circle")) {
    EXPECT_TRUE(c.attribute("fill").empty() && c.attribute("style").empty());
    for (const char* a : {"cx", "cy", "r"}) ASSERT_TRUE(std::regex_match(c.attribute(a).as_string(), shortNumber)) << a;
  }
}

TEST_F(SvgOutput, EachStyleWritesItsElements) {
  const std::pair<const char*, const char*> expected[] = {
      {"squares", "rect"}, {"ellipses", "ellipse"}, {"strokes", "line"}, {"glyph", "use"}};
  for (const auto& [style, tag] : expected) {
    const pugi::xml_document doc = writeAndParse(drawing, withStyle(style), std::string(style) + ".svg");
    EXPECT_EQ(count(doc.child("svg").child("g"), tag), points()) << style;
  }
  const pugi::xml_document glyph = writeAndParse(drawing, withStyle("glyph"), "glyph.svg");
  EXPECT_EQ(count(glyph, "symbol"), 1u);
  const pugi::xml_document strokes = writeAndParse(drawing, withStyle("strokes"), "strokes.svg");
  EXPECT_GT(strokes.child("svg").child("g").attribute("stroke-width").as_double(), 0);
}

TEST_F(SvgOutput, PhysicalSizeInMillimetresAndViewBoxInMapPixels) {
  OutputOptions o;
  o.widthMm = 200;
  const pugi::xml_document doc = writeAndParse(drawing, o, "size.svg");
  const pugi::xml_node svg = doc.child("svg");
  EXPECT_STREQ(svg.attribute("width").as_string(), "200mm");
  EXPECT_NEAR(std::stod(svg.attribute("height").as_string()), 200.0 * 200 / 300, 1e-3);
  EXPECT_STREQ(svg.attribute("viewBox").as_string(), "0 0 300 200");
}

// The view box maps user units (map pixels) onto the sheet: where the map's
// corners land on it, in mm.
struct Placement {
  double left, top, width, height;
};

Placement mapOnSheet(const pugi::xml_node& svg, int mapWidth, int mapHeight) {
  std::istringstream box(svg.attribute("viewBox").as_string());
  double x, y, w, h;
  box >> x >> y >> w >> h;
  const double sheetW = std::stod(svg.attribute("width").as_string());
  const double sheetH = std::stod(svg.attribute("height").as_string());
  EXPECT_NEAR(w / h, sheetW / sheetH, 1e-4) << "no letterboxing by preserveAspectRatio";
  const double mmPerUnit = sheetW / w;
  return {-x * mmPerUnit, -y * mmPerUnit, mapWidth * mmPerUnit, mapHeight * mmPerUnit};
}

TEST_F(SvgOutput, PageInMillimetresWithTheDrawingCentredInsideTheMargins) {
  OutputOptions o;
  o.page = parsePageSize("A4", 96);
  const pugi::xml_document doc = writeAndParse(drawing, o, "a4.svg");
  const pugi::xml_node svg = doc.child("svg");
  EXPECT_STREQ(svg.attribute("width").as_string(), "210mm");
  EXPECT_STREQ(svg.attribute("height").as_string(), "297mm");
  const Placement p = mapOnSheet(svg, 300, 200);
  EXPECT_NEAR(p.left, 10, 0.01);  // default margin
  EXPECT_NEAR(p.width, 190, 0.01);
  EXPECT_NEAR(p.top, (297 - 190.0 * 200 / 300) / 2, 0.01);
  o.page = parsePageSize("A4-landscape", 96);
  o.marginMm = 0;
  o.heightMm = 150;
  const Placement q = mapOnSheet(writeAndParse(drawing, o, "a4l.svg").child("svg"), 300, 200);
  EXPECT_NEAR(q.width, 225, 0.01);
  EXPECT_NEAR(q.left, (297 - 225) / 2.0, 0.01);
  EXPECT_NEAR(q.top, 30, 0.01);
}

TEST_F(SvgOutput, ColourLayersBlendAndInvertDrawsLightOnBlack) {
  ImportanceMap cyan = map, magenta = map;
  cyan.name = "cyan & co", cyan.inkRgb[0] = 0, cyan.inkRgb[1] = 1, cyan.inkRgb[2] = 1;
  magenta.name = "magenta", magenta.inkRgb[0] = 1, magenta.inkRgb[1] = 0, magenta.inkRgb[2] = 1;
  Drawing colour = drawing;
  colour.layers = {fixtures::sampledLayer(cyan, 500), fixtures::sampledLayer(magenta, 500)};
  const pugi::xml_document doc = writeAndParse(colour, {}, "cmy.svg");
  const pugi::xpath_node_set layers = doc.select_nodes("//g");
  ASSERT_EQ(layers.size(), 2u);
  EXPECT_STREQ(layers[0].node().attribute("inkscape:label").as_string(), "cyan & co");
  EXPECT_STREQ(layers[0].node().attribute("fill").as_string(), "#00ffff");
  EXPECT_STREQ(layers[1].node().attribute("style").as_string(), "mix-blend-mode:multiply");
  drawing.invert = true;
  const pugi::xml_document inverted = writeAndParse(drawing, {}, "invert.svg");
  EXPECT_STREQ(inverted.child("svg").child("rect").attribute("fill").as_string(), "#000000");
  EXPECT_STREQ(inverted.child("svg").child("g").attribute("fill").as_string(), "#ffffff");
}

TEST_F(SvgOutput, PlotterPathsAreStrokedOutlinesOnePerMark) {
  OutputOptions o;
  o.plotter = true;
  o.widthMm = 100;
  const std::string path = testing::temporaryPath("plot.svg");
  const DrawingReport report = writeDrawing(drawing, path, o);
  ASSERT_TRUE(report.plotter.has_value());
  EXPECT_EQ(report.plotter->marks, points());
  EXPECT_LT(report.plotter->travelAfterMm, report.plotter->travelBeforeMm);
  EXPECT_NE(describe(*report.plotter).find("pen-up travel"), std::string::npos);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(path.c_str()));
  const pugi::xml_node layer = doc.child("svg").child("g");
  EXPECT_STREQ(layer.attribute("fill").as_string(), "none");
  EXPECT_NEAR(layer.attribute("stroke-width").as_double(), 0.3 / (100.0 / 300), 1e-3);  // 0.3 mm pen in map px
  EXPECT_EQ(count(layer, "path"), points());
  o.styleOptions = {"pendots=tick"};
  writeDrawing(drawing, path, o);
  ASSERT_TRUE(doc.load_file(path.c_str()));
  for (const pugi::xpath_node& p : doc.select_nodes("//path"))  // two points, no closing
    ASSERT_TRUE(std::regex_match(p.node().attribute("d").as_string(), std::regex(R"(M[-0-9.]+,[-0-9.]+L[-0-9.]+,[-0-9.]+)")));
}

// Marks carry no paint of their own: it is set once on their layer.
void expectBareMarks(const pugi::xml_node& layer, const std::string& what) {
  for (const pugi::xml_node& mark : layer.children())
    for (const char* paint : {"fill", "stroke", "stroke-width", "style", "class"})
      ASSERT_TRUE(mark.attribute(paint).empty()) << what << ": " << mark.name() << " has " << paint;
}

// What vpype, Inkscape and an AxiDraw need: every style as stroked paths with
// no fill, one Inkscape layer per ink, one path per mark.
TEST_F(SvgOutput, EveryStyleAndInkPlotsAsStrokedPathsInItsLayer) {
  ImportanceMap cyan = map, magenta = map;
  cyan.name = "cyan", magenta.name = "magenta";
  Drawing colour = drawing;
  colour.layers = {fixtures::sampledLayer(cyan, 400), fixtures::sampledLayer(magenta, 300)};
  for (const StyleInfo& info : styleCatalogue()) {
    OutputOptions o = withStyle(info.name);
    expectBareMarks(writeAndParse(drawing, o, "bare.svg").child("svg").child("g"), info.name);
    o.plotter = true;
    const pugi::xml_document doc = writeAndParse(colour, o, "plot-" + info.name + ".svg");
    const pugi::xpath_node_set layers = doc.select_nodes("/svg/g[@inkscape:groupmode='layer']");
    ASSERT_EQ(layers.size(), 2u) << info.name;
    for (size_t i = 0; i < 2; ++i) {
      const pugi::xml_node layer = layers[i].node();
      EXPECT_STREQ(layer.attribute("inkscape:label").as_string(), i == 0 ? "cyan" : "magenta");
      EXPECT_STREQ(layer.attribute("fill").as_string(), "none") << info.name;
      EXPECT_GT(layer.attribute("stroke-width").as_double(), 0) << info.name;
      size_t paths = 0;
      for (const pugi::xml_node& mark : layer.children()) paths += std::string(mark.name()) == "path";
      EXPECT_EQ(paths, colour.layers[i].points.size()) << info.name;
      EXPECT_EQ(count(layer, "*"), paths) << info.name << ": only paths";
      expectBareMarks(layer, info.name + " plotter");
    }
  }
}

// The pen starts and ends at the sheet's top-left corner, margins included.
TEST_F(SvgOutput, PlotterTravelIsFromTheSheetsCornerInMillimetres) {
  const ImportanceMap square = fixtures::constantMap(100, 100, 0.5f);
  Drawing one;
  one.width = one.height = 100;
  one.layers.push_back({&square, {{{50, 50}, 1}}, false, std::nullopt});
  OutputOptions o;
  o.plotter = true;
  o.page = PageSizeMm{200, 300};  // the 180 mm drawing's centre is the sheet's: (100, 150) mm
  o.styleOptions = {"pendots=tick"};
  const DrawingReport report = writeDrawing(one, testing::temporaryPath("one.svg"), o);
  ASSERT_TRUE(report.plotter);
  EXPECT_NEAR(report.plotter->travelAfterMm, 2 * std::hypot(100, 150), 1);
}

// Draws the SVG's circles with Cairo, independently of the back ends.
cv::Mat rasteriseCircles(const pugi::xml_document& doc, int w, int h) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_A8, w, h);
  cairo_t* cr = cairo_create(surface);
  for (const pugi::xpath_node& c : doc.select_nodes("//circle")) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, c.node().attribute("cx").as_double(), c.node().attribute("cy").as_double(),
              c.node().attribute("r").as_double(), 0, 2 * kPi);
  }
  cairo_fill(cr);
  cairo_surface_flush(surface);
  cv::Mat coverage(h, w, CV_32FC1);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) coverage.at<float>(y, x) = data[y * cairo_image_surface_get_stride(surface) + x] / 255.0f;
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  return coverage;
}

TEST_F(SvgOutput, RenderedBackItMatchesThePng) {
  const cv::Mat fromSvg = rasteriseCircles(writeAndParse(drawing, {}, "back.svg"), 300, 200);
  const std::string png = testing::temporaryPath("back.png");
  writeDrawing(drawing, png, {});
  const cv::Mat fromPng = fixtures::readDarkness(png);
  ASSERT_EQ(fromPng.size(), fromSvg.size());
  cv::Mat difference;
  cv::absdiff(fromSvg, fromPng, difference);
  EXPECT_LT(cv::mean(difference)[0], 0.02);  // antialiasing and 2-decimal rounding only
  EXPECT_NEAR(cv::mean(fromSvg)[0], cv::mean(fromPng)[0], 0.005);
}

// A number as the writer formatted it before it streamed (std::to_chars into a
// 64-character buffer, trailing zeros dropped, "-0" as "0").
std::string numberAsBefore(double x, int decimals) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::fixed, decimals);
  if (result.ec != std::errc()) return "0";
  char* end = result.ptr;
  if (decimals > 0) {
    while (end[-1] == '0') --end;
    if (end[-1] == '.') --end;
  }
  std::string text(buffer, end);
  return text == "-0" ? "0" : text;
}

TEST(SvgNumbers, MarksByteForByteAsBeforeTheStreamedWriter) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> coordinate(-2, 3000);
  Scene scene;
  scene.page = {3000, 2000, 793.75, 529.1666, 0.2645833333, {0, 0}, false};
  MarkLayer& layer = scene.layers.emplace_back();
  for (int i = 0; i < 20000; ++i) layer.marks.push_back({{coordinate(random), coordinate(random)}, coordinate(random) / 500});
  for (double v : {0.125, 0.005, -0.004, -0.0, 1.995, 2.675, 1e70, -1e70})  // halves, "-0", beyond 10^60
    layer.marks.push_back({{v, v}, v});
  std::string expected;
  for (const Mark& m : layer.marks)
    expected += "<circle cx=\"" + numberAsBefore(m.center.x, 2) + "\" cy=\"" + numberAsBefore(m.center.y, 2) + "\" r=\"" +
                numberAsBefore(m.radius, 2) + "\"/>\n";
  const std::string svg = svgText(scene);
  const size_t first = svg.find("<circle"), last = svg.find("</g>");
  ASSERT_NE(first, std::string::npos);
  EXPECT_EQ(svg.substr(first, last - first), expected);
}

}  // namespace
}  // namespace stipple
