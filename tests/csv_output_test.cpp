// CSV: one row per mark, map pixels by default, millimetres when a size is asked for.
#include <gtest/gtest.h>

#include <fstream>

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

}  // namespace
}  // namespace stipple
