// Streamed runs (--band-rows, --tile, stipple merge): the same points as the in-memory
// run, tiles that merge into the single run's bytes, memory bounded by the band.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "io/image_input.hpp"
#include "pipeline/streamed_job.hpp"
#include "render/scene.hpp"
#include "render/streamed_drawing.hpp"
#include "styles/style.hpp"
#include "large_tiff.hpp"
#include "test_support.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {

using testing::readFile;
using testing::runStipple;
using testing::samplePath;
using testing::TempDir;

struct CsvPoint {
  std::string x, y;  // as printed: compared exactly
  double radius;
  bool operator<(const CsvPoint& o) const { return std::tie(x, y) < std::tie(o.x, o.y); }
};

std::vector<CsvPoint> sortedPoints(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<CsvPoint> points;
  while (std::getline(in, line)) {
    const size_t a = line.find(','), b = line.find(',', a + 1);
    points.push_back({line.substr(0, a), line.substr(a + 1, b - a - 1), std::stod(line.substr(b + 1))});
  }
  std::sort(points.begin(), points.end());
  return points;
}

// The streamed run and the in-memory run of the same request: every point at the same
// printed position; radii from the same tone rule (∫I summed in another order: 1e-4).
void expectSamePoints(const std::string& request) {
  TempDir dir;
  const std::string image = testing::quoted(samplePath("camera.png"));
  ASSERT_EQ(runStipple(image + " " + request + " --relax 0 -o " + testing::quoted(dir / "memory.csv")).exitCode, 0);
  const auto r = runStipple(image + " " + request + " --relax 0 --band-rows 37 -o " + testing::quoted(dir / "streamed.csv"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto memory = sortedPoints(readFile(dir / "memory.csv"));
  const auto streamed = sortedPoints(readFile(dir / "streamed.csv"));
  ASSERT_GT(memory.size(), 1000u);
  ASSERT_EQ(streamed.size(), memory.size()) << request;
  size_t differ = 0;
  for (size_t i = 0; i < memory.size(); ++i) {
    differ += streamed[i].x != memory[i].x || streamed[i].y != memory[i].y;
    EXPECT_NEAR(streamed[i].radius, memory[i].radius, 1e-4);
  }
  EXPECT_EQ(differ, 0u) << request;
}

TEST(StreamedJob, MagnitudeWithTheTableEqualsTheInMemoryRun) { expectSamePoints("-m 1.2e5"); }
TEST(StreamedJob, CountWithTheTableEqualsTheInMemoryRun) { expectSamePoints("-n 6000"); }
TEST(StreamedJob, RawCountEqualsTheInMemoryRun) { expectSamePoints("-n 6000 --no-lut"); }

// A PNG's pixels, decoded (8-bit, any channels).
std::vector<unsigned char> pngPixels(const std::string& path, OIIO::ImageSpec& spec) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return {};
  spec = in->spec();
  std::vector<unsigned char> pixels(spec.image_bytes());
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data())) return {};
  return pixels;
}

// Dots of the streamed CSV whose disc crosses a band edge (rows multiple of `bandRows`).
size_t dotsAcrossBandEdges(const std::string& csv, int bandRows) {
  size_t across = 0;
  for (const CsvPoint& p : sortedPoints(csv)) {
    const double y = std::stod(p.y);
    across += std::floor((y - p.radius) / bandRows) != std::floor((y + p.radius) / bandRows);
  }
  return across;
}

// The streamed PNG is the in-memory run's, byte for byte (and so pixel for pixel), for
// band heights whose edges dots straddle; at 600 dpi the 3200 x 3200 PNG is drawn in
// strips of 1310 rows, which dots straddle too.
void expectSamePng(const std::string& request, const std::vector<int>& bandHeights,
                   const std::string& image = samplePath("camera.png")) {
  TempDir dir;
  const std::string run = testing::quoted(image) + " " + request + " --relax 0 ";
  ASSERT_EQ(runStipple(run + "-o " + testing::quoted(dir / "memory.png")).exitCode, 0);
  OIIO::ImageSpec memorySpec;
  const std::vector<unsigned char> memory = pngPixels(dir / "memory.png", memorySpec);
  ASSERT_FALSE(memory.empty());
  const size_t inked = static_cast<size_t>(std::count_if(memory.begin(), memory.end(), [](unsigned char v) { return v < 128; }));
  EXPECT_GT(inked, memory.size() / 50) << "a drawing with dots";
  for (const int rows : bandHeights) {
    const std::string streamed = dir / ("streamed" + std::to_string(rows) + ".png");
    const auto r = runStipple(run + "--band-rows " + std::to_string(rows) + " -o " + testing::quoted(streamed));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    OIIO::ImageSpec spec;
    const std::vector<unsigned char> pixels = pngPixels(streamed, spec);
    ASSERT_EQ(spec.width, memorySpec.width);
    ASSERT_EQ(spec.height, memorySpec.height);
    ASSERT_EQ(spec.nchannels, memorySpec.nchannels);
    size_t differ = 0;
    for (size_t i = 0; i < memory.size(); ++i) differ += pixels[i] != memory[i];
    EXPECT_EQ(differ, 0u) << request << ", bands of " << rows << " rows";
    EXPECT_TRUE(readFile(streamed) == readFile(dir / "memory.png")) << request << ", bands of " << rows << " rows";
    if (rows < 512) {
      ASSERT_EQ(runStipple(run + "--band-rows " + std::to_string(rows) + " -o " + testing::quoted(dir / "dots.csv")).exitCode, 0);
      EXPECT_GT(dotsAcrossBandEdges(readFile(dir / "dots.csv"), rows), 10u) << "dots straddle the band edges";
    }
  }
}

TEST(StreamedJob, PngWithTheTableEqualsTheInMemoryRun) { expectSamePng("-n 6000", {37, 100, 512}); }
TEST(StreamedJob, PngByMagnitudeEqualsTheInMemoryRun) { expectSamePng("-m 1.2e5", {64}); }
TEST(StreamedJob, PngInStripsEqualsTheInMemoryRun) { expectSamePng("-n 20000 --dpi 500", {29}); }
TEST(StreamedJob, PngOnAPageEqualsTheInMemoryRun) { expectSamePng("-n 5000 --no-lut --page A6 --dpi 200", {50}); }
// A coloured ink: an RGB PNG.
TEST(StreamedJob, PngInAColouredInkEqualsTheInMemoryRun) { expectSamePng("-n 4000 --style-opt ink=navy", {45}); }
TEST(StreamedJob, PngInBandsOfOneRowEqualsTheInMemoryRun) {
  TempDir dir;
  std::vector<float> pixels(160 * 120);
  for (size_t i = 0; i < pixels.size(); ++i)
    pixels[i] = static_cast<float>(0.5 + 0.45 * std::sin(static_cast<double>(i % 160) / 9 + static_cast<double>(i / 160) / 7));
  testing::writeImage(dir / "waves.png", 160, 120, 1, pixels);
  expectSamePng("-n 2500 --dpi 300", {1}, dir / "waves.png");
}

// What the streamed PNG rests on: a strip of discs is the same bytes whatever the order
// of its discs and however the PNG is cut into strips (the union of the discs at fixed
// samples, discs clipped at the strip's edges).
Scene sceneWith(const Page& page, const MarkLayer& layer) {
  Scene scene;
  scene.page = page;
  scene.layers = {layer};
  return scene;
}

TEST(StreamedJob, PngStripsDoNotDependOnTheCutNorOnTheOrder) {
  Scene scene;
  scene.page = pageFor(300, 200, {});
  MarkLayer layer;
  uint64_t seed = 12345;
  const auto next = [&seed] { return static_cast<double>((seed = seed * 6364136223846793005u + 1442695040888963407u) >> 11) / 9007199254740992.0; };
  for (int i = 0; i < 4000; ++i) layer.marks.push_back({{300 * next(), 200 * next()}, 0.2 + 0.6 * next()});
  scene.layers = {withoutMarks(layer)};
  const auto draw = [&](int stripRows, bool reversed) {
    PngRaster r = pngRaster(sceneWith(scene.page, layer), 150, layer.marks.size(), "t.png");
    EXPECT_EQ(r.subpixels, 1) << "discs smaller than a pixel are sampled at the PNG's size";
    r.stripRows = stripRows;
    std::vector<unsigned char> pixels(static_cast<size_t>(r.width) * r.height);
    for (int j = 0; j < r.strips(); ++j) {
      MarkLayer strip = withoutMarks(layer);
      for (const Mark& m : layer.marks) {
        const auto [first, last] = stripsReached(r, scene, 150, m);
        if (first <= j && j <= last) strip.marks.push_back(m);
      }
      if (reversed) std::reverse(strip.marks.begin(), strip.marks.end());
      drawPngStrip(r, scene, 150, j, {strip}, pixels.data() + static_cast<size_t>(j) * r.stripRows * r.width, "t.png");
    }
    return pixels;
  };
  const std::vector<unsigned char> whole = draw(1000, false);
  ASSERT_EQ(whole.size(), 469u * 313u);
  EXPECT_GT(std::count_if(whole.begin(), whole.end(), [](unsigned char v) { return v > 0 && v < 255; }), 10000);
  EXPECT_TRUE(draw(1000, true) == whole) << "the order of the discs";
  for (int rows : {1, 7, 64}) EXPECT_TRUE(draw(rows, rows == 7) == whole) << "strips of " << rows << " rows";
}

// A write that fails (here a file size limit, its signal ignored: the write returns
// EFBIG) is named in one line, and no file is left.
TEST(StreamedJob, AFailedPngWriteLeavesNoFile) {
  TempDir dir;
  const auto r = testing::runCommand("trap '' XFSZ; ulimit -f 64; " + testing::quoted(STIPPLE_EXE) + " " +
                                     testing::quoted(samplePath("camera.png")) +
                                     " -n 20000 --dpi 600 --relax 0 --band-rows 64 -o " + testing::quoted(dir / "a.png"));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("a.png: cannot write"), std::string::npos) << r.err;
  EXPECT_EQ(testing::lineCount(r.err), 1) << r.err;
  EXPECT_TRUE(dir.files().empty());
}

TEST(StreamedJob, OutputDoesNotDependOnThreads) {
  TempDir dir;
  const std::string run = testing::quoted(samplePath("camera.png")) + " -n 5000 --relax 0 --band-rows 50 ";
  ASSERT_EQ(runStipple(run + "-j 1 -o " + testing::quoted(dir / "a.svg")).exitCode, 0);
  ASSERT_EQ(runStipple(run + "-j 3 -o " + testing::quoted(dir / "b.svg")).exitCode, 0);
  EXPECT_EQ(readFile(dir / "a.svg"), readFile(dir / "b.svg"));
}

// The tiles, merged, are the single streamed run byte for byte, in SVG (tiles given in
// any order) and CSV (tiles in order); with a shared plan file or each computing its own.
TEST(StreamedJob, MergedTilesEqualTheSingleRunByteForByte) {
  TempDir dir;
  const std::string run = testing::quoted(samplePath("camera.png")) + " -n 7000 --relax 0 --band-rows 40 ";
  for (const std::string ext : {"svg", "csv"}) {
    ASSERT_EQ(runStipple(run + "-o " + testing::quoted(dir / ("single." + ext))).exitCode, 0);
    std::vector<std::string> tiles;
    for (int k = 1; k <= 4; ++k) {
      tiles.push_back(dir / ("tile" + std::to_string(k) + "." + ext));
      const std::string plan = k % 2 ? "--stream-plan " + testing::quoted(dir / "plan.txt") + " " : "";
      const auto r = runStipple(run + plan + "--tile " + std::to_string(k) + "/4 -o " + testing::quoted(tiles.back()));
      ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    std::string args;
    const std::vector<int> order = ext == "svg" ? std::vector{3, 1, 0, 2} : std::vector{0, 1, 2, 3};
    for (int i : order) args += testing::quoted(tiles[static_cast<size_t>(i)]) + " ";
    const auto merged = runStipple("merge " + args + "-o " + testing::quoted(dir / ("merged." + ext)));
    ASSERT_EQ(merged.exitCode, 0) << merged.err;
    const std::string single = readFile(dir / ("single." + ext));
    EXPECT_GT(testing::lineCount(single), 7000);
    EXPECT_EQ(readFile(dir / ("merged." + ext)), single) << ext;
    EXPECT_NE(readFile(tiles[0]), single);
  }
  // A missing SVG tile is named, and nothing is written.
  const auto r = runStipple("merge " + testing::quoted(dir / "tile1.svg") + " " + testing::quoted(dir / "tile3.svg") + " -o " +
                            testing::quoted(dir / "partial.svg"));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("tile 2/4 is missing"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "partial.svg"));
}

TEST(StreamedJob, APlanForAnotherRequestIsRefused) {
  TempDir dir;
  const std::string run = testing::quoted(samplePath("camera.png")) + " --relax 0 --band-rows 64 --stream-plan " +
                          testing::quoted(dir / "plan.txt");
  ASSERT_EQ(runStipple(run + " -n 3000 -o " + testing::quoted(dir / "a.csv")).exitCode, 0);
  const auto r = runStipple(run + " -n 4000 -o " + testing::quoted(dir / "b.csv"));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("plan for another image or request"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "b.csv"));
}

TEST(StreamedJob, RefusesWhatItCannotStreamInOneLine) {
  TempDir dir;
  const std::string image = testing::quoted(samplePath("camera.png")) + " --band-rows 64 ";
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {"-o " + testing::quoted(dir / "a.svg"), "--relax 0"},
           {"--relax 0 -o -", "writes .svg, .csv, .pdf or .png files"},
           {"--relax 0 --tile 1/2 -o " + testing::quoted(dir / "a.png"), "--tile writes .svg or .csv tiles"},
           {"--relax 0 --filter resize=0.5 -o " + testing::quoted(dir / "a.svg"), "cannot run --filter resize=0.5"},
           {"--relax 0 --color cmyk --tile 1/2 -o " + testing::quoted(dir / "a.svg"), "--tile draws one ink"},
           {"--relax 0 --tile 3/2 -o " + testing::quoted(dir / "a.svg"), "bad --tile '3/2'"}}) {
    const auto r = runStipple(image + args);
    EXPECT_NE(r.exitCode, 0) << args;
    EXPECT_NE(r.err.find(says), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(testing::lineCount(r.err), 1) << r.err;
  }
  EXPECT_TRUE(dir.files().empty());
}

// What a streamed run may draw is what each style and style option declares
// (StyleInfo::bandNeeds, Param::wholeDrawing): every style streams once the options
// that need every mark are 0, and each of them at 1 is refused in one line naming it.
TEST(StreamedJob, RefusesStylesAndOptionsByWhatTheyDeclare) {
  TempDir dir;
  const std::string run = testing::quoted(samplePath("camera.png")) + " --band-rows 64 --relax 0 -o " +
                          testing::quoted(dir / "a.svg");
  size_t refused = 0;
  for (const StyleInfo& style : styleCatalogue())
    for (const Param& one : style.params) {
      if (!one.wholeDrawing) continue;
      std::string options;
      for (const Param& p : style.params)
        if (p.wholeDrawing) options += " --style-opt " + p.name + (p.name == one.name ? "=1" : "=0");
      const auto r = runStipple(run + " --style " + style.name + options);
      EXPECT_NE(r.exitCode, 0) << style.name << options;
      EXPECT_NE(r.err.find("--style " + style.name + " with --band-rows: " + one.name + "=1 needs every mark of the drawing"),
                std::string::npos)
          << style.name << options << ": " << r.err;
      EXPECT_EQ(testing::lineCount(r.err), 1) << r.err;
      ++refused;
    }
  EXPECT_GE(refused, 2 * styleCatalogue().size()) << "calibrate and modulate, for each style";
  EXPECT_TRUE(dir.files().empty());
}

// A grey gradient with circles, `w` x `h`, 8-bit, written as a tiled TIFF a row of
// tiles at a time: the test never holds the picture either.
// 12000 x 9000 (108 megapixels): the in-memory run's float map alone is 432 MB. Under an
// address-space limit (ulimit -v) of 850 MB, of which the process takes about 480 MB before
// it reads a pixel (the image module's ~200 libraries mapped, OpenImageIO's threads), the
// in-memory run fails and the streamed run succeeds, with every point asked for. On the
// 2-core VM (a 12000 x 9000 tiled grey TIFF, 18 December 2026) the streamed 512-row run
// passes from 560 MB and the in-memory run fails below 1200 MB; 850 MB leaves about 300 MB
// each way. (Under 750 MB, 190 MB above the streamed run's need, the streamed run ran out
// of address space once in a pristine Debian 12 root; 8000 x 6000 under 600 MB left 110 MB
// each way and died of SIGSEGV there.)
TEST(StreamedJob, StipplesAnImageLargerThanTheMemoryItIsAllowed) {
  TempDir dir;
  const std::string image = dir / "large.tif";
  testing::writeLargeTiff(image, 12000, 9000);
  const std::string limit = "ulimit -v 850000; ";
  const std::string run = testing::quoted(image) + " -n 200000 --relax 0 -j 1 -o ";
  const auto memory = testing::runCommand(limit + testing::quoted(STIPPLE_EXE) + " " + run + testing::quoted(dir / "memory.csv"));
  EXPECT_NE(memory.exitCode, 0) << "the limit does not bind: the in-memory run succeeded";
  const auto streamed = testing::runCommand(limit + testing::quoted(STIPPLE_EXE) + " " + run + testing::quoted(dir / "streamed.csv") +
                                            " --band-rows 512 -v");
  ASSERT_EQ(streamed.exitCode, 0) << streamed.err;
  EXPECT_EQ(testing::lineCount(readFile(dir / "streamed.csv")), 200001);
  std::cerr << streamed.err;
}

TEST(StreamedJob, TilesCoverEveryBandOnce) {
  for (int bands : {1, 7, 100})
    for (int n : {1, 3, 8}) {
      int next = 0;
      for (int k = 1; k <= n; ++k) {
        const auto [first, last] = tileBands(bands, {k, n});
        EXPECT_EQ(first, next);
        EXPECT_LE(first, last);
        next = last;
      }
      EXPECT_EQ(next, bands);
    }
  EXPECT_THROW(parseTile("0/3"), UserError);
  EXPECT_THROW(parseTile("2/x"), UserError);
  EXPECT_EQ(parseTile("2/3").index, 2);
}

TEST(StreamedJob, PlanRoundTripsExactly) {
  StreamPlan p;
  p.width = 40000, p.height = 30000, p.bandRows = 512, p.request = "n=1000000";
  p.integral = 1.0 / 3 * 1e9, p.magnitude = 1e300 / 7, p.cut = true, p.cutRatio = 2.0 / 3, p.cutValue = 1234567890123;
  p.points = 1000000;
  const StreamPlan q = parseStreamPlan(formatStreamPlan(p), "plan");
  EXPECT_EQ(formatStreamPlan(q), formatStreamPlan(p));
  EXPECT_EQ(q.integral, p.integral);
  EXPECT_EQ(q.cutRatio, p.cutRatio);
  EXPECT_THROW(parseStreamPlan("stipple stream plan 1\nwidth 3\n", "plan"), UserError);
}

}  // namespace
}  // namespace stipple
