// PDF pages have the asked physical size: MediaBox in points = mm / 25.4 · 72.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "tests/drawing_fixtures.hpp"

namespace stipple {
namespace {

struct MediaBox {
  double width = 0, height = 0;
};

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Cairo writes the page dictionary uncompressed: /MediaBox [ 0 0 w h ].
MediaBox mediaBoxOf(const std::string& pdf) {
  std::smatch m;
  const std::regex box(R"(/MediaBox\s*\[\s*0\s+0\s+([0-9.]+)\s+([0-9.]+)\s*\])");
  if (!std::regex_search(pdf, m, box)) return {};
  return {std::stod(m[1]), std::stod(m[2])};
}

MediaBox pageOf(const Drawing& drawing, const OutputOptions& options) {
  const std::string path = fixtures::temporaryPath("page.pdf");
  writeDrawing(drawing, path, options);
  const std::string pdf = fileText(path);
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  return mediaBoxOf(pdf);
}

constexpr double kPointsPerMm = 72 / 25.4;

TEST(PdfOutput, PageHasTheAskedWidthAndTheImageAspect) {
  const ImportanceMap map = fixtures::photoLikeMap(400, 300);
  const Drawing drawing = fixtures::drawingOf(map, 1000);
  OutputOptions o;
  o.widthMm = 200;
  const MediaBox box = pageOf(drawing, o);
  EXPECT_NEAR(box.width, 200 * kPointsPerMm, 0.01);
  EXPECT_NEAR(box.height, 150 * kPointsPerMm, 0.01);
}

TEST(PdfOutput, PageSizeFromHeightOrBothOrTheDpi) {
  const ImportanceMap map = fixtures::photoLikeMap(400, 300);
  const Drawing drawing = fixtures::drawingOf(map, 1000);
  OutputOptions a4;
  a4.widthMm = 210, a4.heightMm = 297;
  MediaBox box = pageOf(drawing, a4);
  EXPECT_NEAR(box.width, 595.28, 0.01);
  EXPECT_NEAR(box.height, 841.89, 0.01);
  OutputOptions height;
  height.heightMm = 100;
  box = pageOf(drawing, height);
  EXPECT_NEAR(box.width, 400.0 / 3 * kPointsPerMm, 0.01);
  OutputOptions dpi;
  dpi.dpi = 72;  // one map pixel per point
  box = pageOf(drawing, dpi);
  EXPECT_NEAR(box.width, 400, 0.01);
  EXPECT_NEAR(box.height, 300, 0.01);
}

}  // namespace
}  // namespace stipple
