// PDF pages have the asked physical size: MediaBox in points = mm / 25.4 · 72;
// on a --page the drawing sits centred inside the margins, as poppler shows it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "tests/drawing_fixtures.hpp"
#include "tests/test_support.hpp"
#include "util/error.hpp"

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
  const std::string path = testing::temporaryPath("page.pdf");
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

TEST(PdfOutput, PageSizeFromHeightOrBothOrTheImagesPixelsAt96Dpi) {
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
  dpi.dpi = 72;  // the PNG's resolution only: unsized, a map pixel is 1/96 in, 0.75 pt
  box = pageOf(drawing, dpi);
  EXPECT_NEAR(box.width, 300, 0.01);
  EXPECT_NEAR(box.height, 225, 0.01);
}

TEST(PdfOutput, PagesBeyondThePdfLimitAreRefused) {
  const ImportanceMap map = fixtures::photoLikeMap(400, 300);
  OutputOptions o;
  o.widthMm = 5080;  // 200 in: the largest page PDF readers must accept
  EXPECT_NEAR(pageOf(fixtures::drawingOf(map, 100), o).width, 14400, 0.01);
  o.widthMm = 5100;
  const std::string path = testing::temporaryPath("huge.pdf");
  EXPECT_THROW(writeDrawing(fixtures::drawingOf(map, 100), path, o), UserError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(PdfOutput, TheSameDrawingIsTheSameBytesWithNoCreationDate) {
  const ImportanceMap map = fixtures::photoLikeMap(200, 150);
  const Drawing drawing = fixtures::drawingOf(map, 800);
  const std::string first = testing::temporaryPath("first.pdf"), second = testing::temporaryPath("second.pdf");
  writeDrawing(drawing, first, OutputOptions{});
  writeDrawing(drawing, second, OutputOptions{});
  const std::string a = fileText(first), b = fileText(second);
  EXPECT_EQ(a.find("/CreationDate"), std::string::npos);
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "two writes of one drawing differ";
}

// The first page as poppler's pdftoppm rasterises it at `dpi`, as darkness:
// a reader other than the Cairo code that wrote it.
cv::Mat popplerPage(const std::string& pdf, int dpi) {
  const std::string prefix = testing::temporaryPath("poppler");
  const std::string command = "pdftoppm -r " + std::to_string(dpi) + " -gray -png -singlefile '" + pdf + "' '" +
                              prefix + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return fixtures::readDarkness(prefix + ".png");
}

TEST(PdfOutput, A4PageWithTheDrawingFittedInsideTheMarginsAndCentred) {
  const ImportanceMap map = fixtures::constantMap(400, 300, 0.5f);
  OutputOptions a4;
  a4.page = PageSizeMm{210, 297};  // default margin 10 mm: a 190 x 142.5 mm drawing
  a4.styleOptions = {"radius=10"};
  const std::string path = testing::temporaryPath("a4.pdf");
  writeDrawing(fixtures::cornerDots(map), path, a4);
  const MediaBox box = mediaBoxOf(fileText(path));
  EXPECT_NEAR(box.width, 595.276, 0.001);
  EXPECT_NEAR(box.height, 841.89, 0.001);
  constexpr int kDpi = 100;
  const cv::Mat page = popplerPage(path, kDpi);
  EXPECT_NEAR(page.cols, 826.8, 1);  // 210 x 297 mm at 100 dpi (poppler rounds up)
  EXPECT_NEAR(page.rows, 1169.3, 1);
  const cv::Rect ink = fixtures::inkBox(page);
  const double pxPerMm = kDpi / 25.4;
  EXPECT_NEAR(ink.x, 10 * pxPerMm, 1.5);
  EXPECT_NEAR(ink.width, 190 * pxPerMm, 2);
  EXPECT_NEAR(ink.y, (297 - 142.5) / 2 * pxPerMm, 1.5);
  EXPECT_NEAR(ink.height, 142.5 * pxPerMm, 2);
}

TEST(PdfOutput, WidthSizesTheDrawingOnThePageAndMustFit) {
  const ImportanceMap map = fixtures::constantMap(400, 300, 0.5f);
  OutputOptions o;
  o.page = PageSizeMm{297, 210};  // A4 landscape
  o.marginMm = 20;
  o.widthMm = 100;
  o.styleOptions = {"radius=10"};
  const std::string path = testing::temporaryPath("width-on-page.pdf");
  writeDrawing(fixtures::cornerDots(map), path, o);
  EXPECT_NEAR(mediaBoxOf(fileText(path)).width, 297 * kPointsPerMm, 0.001);
  const cv::Rect ink = fixtures::inkBox(popplerPage(path, 100));
  const double pxPerMm = 100 / 25.4;
  EXPECT_NEAR(ink.x, (297 - 100) / 2.0 * pxPerMm, 1.5);
  EXPECT_NEAR(ink.width, 100 * pxPerMm, 2);
  EXPECT_NEAR(ink.y, (210 - 75) / 2.0 * pxPerMm, 1.5);
  // Inside the margins: 257 x 170 mm.
  const std::string tooLarge = testing::temporaryPath("too-large.pdf");
  o.widthMm = 258;
  EXPECT_THROW(writeDrawing(fixtures::cornerDots(map), tooLarge, o), UserError);
  o.widthMm.reset();
  o.heightMm = 170.1;
  EXPECT_THROW(writeDrawing(fixtures::cornerDots(map), tooLarge, o), UserError);
  EXPECT_FALSE(std::filesystem::exists(tooLarge));
  o.heightMm = 170;  // fits exactly
  EXPECT_NO_THROW(writeDrawing(fixtures::cornerDots(map), tooLarge, o));
}

}  // namespace
}  // namespace stipple
