// CSV: one row per mark, map pixels by default, millimetres when a size is asked for.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "render/scene.hpp"
#include "tests/drawing_fixtures.hpp"
#include "tests/test_support.hpp"

namespace stipple {
namespace {

std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(CsvOutput, RowPerMarkInPixelsOrMillimetresOnTheSheet) {
  const ImportanceMap map = fixtures::photoLikeMap(100, 50);
  const Drawing drawing = fixtures::drawingOf(map, 300);
  const std::string path = testing::temporaryPath("marks.csv");
  writeDrawing(drawing, path, {});
  std::vector<std::string> rows = lines(path);
  ASSERT_EQ(rows.size(), drawing.layers[0].points.size() + 1);
  EXPECT_EQ(rows[0], "x,y,radius");
  const double x = std::stod(rows[1]);
  OutputOptions o;
  o.widthMm = 200;  // 2 mm per map pixel
  writeDrawing(drawing, path, o);
  rows = lines(path);
  EXPECT_EQ(rows[0], "x_mm,y_mm,radius_mm");
  EXPECT_NEAR(std::stod(rows[1]), 2 * x, 1e-3);
  o.page = PageSizeMm{300, 300};  // the drawing 200 x 100 mm, 50 mm from the sheet's left edge
  writeDrawing(drawing, path, o);
  rows = lines(path);
  EXPECT_NEAR(std::stod(rows[1]), 50 + 2 * x, 1e-3);
}

// The format before the streamed writer, as it wrote it: snprintf's %.4f per number.
std::string csvAsBefore(const Scene& scene) {
  const bool mm = scene.page.physical;
  const bool layered = scene.layers.size() > 1;
  const double scale = mm ? scene.page.mmPerPixel() : 1;
  const Vec2 offset = mm ? scene.page.offsetMm() : Vec2{};
  std::string out = mm ? "x_mm,y_mm,radius_mm" : "x,y,radius";
  out += layered ? ",layer\n" : "\n";
  char line[128];
  for (const MarkLayer& layer : scene.layers)
    for (const Mark& m : layer.marks) {
      std::snprintf(line, sizeof line, "%.4f,%.4f,%.4f", offset.x + scale * m.center.x, offset.y + scale * m.center.y,
                    scale * m.radius);
      out += line;
      if (layered) out += "," + layer.name;
      out += '\n';
    }
  return out;
}

TEST(CsvOutput, ByteForByteTheFormatItHadBefore) {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> coordinate(-5, 4000);
  Scene scene;
  scene.page.scaleMm = 0.2645833333;
  scene.page.originMm = {12.5, -3.125};
  for (const char* name : {"cyan", "magenta"}) {
    MarkLayer& layer = scene.layers.emplace_back();
    layer.name = name;
    for (int i = 0; i < 20000; ++i) layer.marks.push_back({{coordinate(random), coordinate(random)}, coordinate(random) / 1000});
    // Exact halves at the fourth decimal (printf rounds them to even), tiny negatives, zeros.
    for (double v : {1.03125, 2.00005, -0.00001, -0.0, 0.0, 0.00005, 1e-12, 12345.67895})
      layer.marks.push_back({{v, -v}, std::fabs(v)});
  }
  for (bool physical : {false, true}) {
    scene.page.physical = physical;
    EXPECT_EQ(csvText(scene), csvAsBefore(scene));
    scene.layers.resize(1);  // one layer: no layer column
    EXPECT_EQ(csvText(scene), csvAsBefore(scene));
  }
}

}  // namespace
}  // namespace stipple
