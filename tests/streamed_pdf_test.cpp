// A streamed PDF (--band-rows R -o x.pdf): each band's dots kept (not its map) as
// the bands finish, drawn at the end as the in-memory run draws them (render/streamed_drawing.hpp).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cstdlib>
#include <sstream>
#include <utility>
#include <vector>

#include "test_support.hpp"

namespace stipple {
namespace {

using testing::quoted;
using testing::readFile;
using testing::runStipple;
using testing::samplePath;
using testing::TempDir;

// The page as poppler (a reader other than the Cairo that wrote it) shows it, grey, at
// `dpi`: pdftoppm's PGM on its standard output.
cv::Mat pageOf(const std::string& pdf, int dpi) {
  const auto r = testing::runCommand("pdftoppm -r " + std::to_string(dpi) + " -gray " + quoted(pdf));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  std::istringstream in(r.out);
  std::string magic;
  int width = 0, height = 0, maxValue = 0;
  in >> magic >> width >> height >> maxValue;
  in.get();  // the one white space before the samples
  EXPECT_EQ(magic, "P5");
  EXPECT_EQ(maxValue, 255);
  cv::Mat page(height, width, CV_8UC1);
  in.read(reinterpret_cast<char*>(page.data), static_cast<std::streamsize>(page.total()));
  EXPECT_EQ(in.gcount(), static_cast<std::streamsize>(page.total())) << pdf;
  return page;
}

// Bands of 1, 37 and 45 rows (dots straddle every edge) and one of the whole height,
// -n and -m, a page with margins: the streamed PDF is the in-memory one byte for byte
// (the same dots, stroked a radius at a time in one order), and poppler shows its dots.
TEST(StreamedPdf, EqualsTheInMemoryRunByteForByte) {
  TempDir dir;
  const std::string camera = quoted(samplePath("camera.png")) + " --relax 0 ";
  for (const auto& [request, bands] : {std::pair{"-n 4000", std::vector{1, 37, 100000}}, {"-m 1e6 --page A5", {45}}}) {
    const std::string run = camera + request + " -o ";
    ASSERT_EQ(runStipple(run + quoted(dir / "memory.pdf")).exitCode, 0);
    const std::string memory = readFile(dir / "memory.pdf");
    for (const int rows : bands) {
      const auto r = runStipple(run + quoted(dir / "streamed.pdf") + " --band-rows " + std::to_string(rows));
      ASSERT_EQ(r.exitCode, 0) << r.err;
      EXPECT_TRUE(readFile(dir / "streamed.pdf") == memory) << request << ", bands of " << rows;
    }
    EXPECT_GT(cv::countNonZero(pageOf(dir / "streamed.pdf", 100) < 128), 1000) << "the page has dots";
  }
}

// A PDF is one run's (tiles are joined by stipple merge, as SVG or CSV); a failed write
// leaves no file and no temporary.
TEST(StreamedPdf, TilesAreRefusedAndAFailedWriteLeavesNothing) {
  TempDir dir;
  const std::string run = quoted(samplePath("camera.png")) + " -n 3000 --relax 0 --band-rows 64 ";
  const auto tile = runStipple(run + "--tile 1/2 -o " + quoted(dir / "t.pdf"));
  EXPECT_EQ(tile.exitCode, 1);
  EXPECT_NE(tile.err.find("t.pdf: --tile writes .svg or .csv tiles"), std::string::npos) << tile.err;
  const auto full = testing::runStippleUnderFileLimit(run + "-o " + quoted(dir / "a.pdf"), 8);
  EXPECT_EQ(full.exitCode, 1);
  EXPECT_NE(full.err.find("a.pdf: "), std::string::npos) << full.err;
  EXPECT_EQ(testing::lineCount(full.err), 1) << full.err;
  EXPECT_TRUE(dir.files().empty());
}

}  // namespace
}  // namespace stipple
