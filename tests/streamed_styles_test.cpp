// Styles other than dots in streamed runs (--band-rows): each band's marks are the
// in-memory run's, and an oriented style reads its band's map with the rows around it
// that its structure tensor reaches (StyleInfo::bandNeeds), bit for bit the whole map's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "model_cv/importance_mat.hpp"
#include "styles/orientation.hpp"
#include "test_support.hpp"

namespace stipple {
namespace {

using testing::quoted;
using testing::readFile;
using testing::runStipple;

// Noise over rings and a ramp: structure in every direction, and flat-free.
ImportanceMap structuredMap(int width, int height) {
  cv::Mat values = testing::randomMap(width, height, 7) * 0.3f;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      values.at<float>(y, x) += 0.5f + 0.4f * std::sin(std::hypot(x - 0.3 * width, y - 0.6 * height) / 9.0) +
                                0.1f * static_cast<float>(x) / static_cast<float>(width);
  ImportanceMap map;
  map.values = floatImageOf(values);
  return map;
}

// Points anywhere on the map, the edge rows and columns among them.
std::vector<Stipple> pointsOn(int width, int height, size_t count) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> x(0, width), y(0, height);
  std::vector<Stipple> points;
  for (size_t i = 0; i < count; ++i) points.push_back({{x(random), y(random)}, 0.5f});
  for (const Vec2 edge : {Vec2{0, 0}, Vec2{width - 1e-3, height - 1e-3}, Vec2{width * 0.5, 0.2},
                          Vec2{width * 0.5, height - 0.2}})
    points.push_back({edge, 0.5f});
  return points;
}

// markAngles of each band of `bandRows` rows, on a map of the band and `around` rows
// above and below it (those in the picture), as a streamed run gives its style.
std::vector<double> bandAngles(const ImportanceMap& whole, const std::vector<Stipple>& points,
                               const StyleOptions& options, int bandRows, int around) {
  const int height = whole.values.height(), width = whole.values.width();
  std::vector<double> angles(points.size());
  for (int y0 = 0; y0 < height; y0 += bandRows) {
    const int y1 = std::min(height, y0 + bandRows);
    const int top = std::max(0, y0 - around), bottom = std::min(height, y1 + around);
    ImportanceMap band;
    band.values = floatImageOf(matOf(whole).rowRange(top, bottom).clone());
    Layer layer;
    layer.map = &band;
    layer.mapTop = top;
    std::vector<size_t> mine;
    for (size_t i = 0; i < points.size(); ++i) {
      const int row = std::clamp(static_cast<int>(points[i].position.y), 0, height - 1);
      if (row >= y0 && row < y1) mine.push_back(i), layer.points.push_back(points[i]);
    }
    const std::vector<double> got = markAngles({layer, width, height}, options);
    for (size_t k = 0; k < mine.size(); ++k) angles[mine[k]] = got[k];
  }
  return angles;
}

// With orientationRows() around it a band's angles are the whole map's, bit for bit, for
// bands of 1, 7 and 64 rows; with half as many, some differ (the rows are needed).
TEST(StreamedStyles, OrientationOfABandWithItsRowsIsTheWholeMapsBitForBit) {
  const ImportanceMap whole = structuredMap(230, 301);
  const std::vector<Stipple> points = pointsOn(230, 301, 4000);
  Layer layer;
  layer.map = &whole;
  layer.points = points;
  const StyleInfo& ellipses = findStyle("ellipses");
  for (const std::string sigma : {"0.5", "3", "7.5"})
    for (const std::string orient : {"edge", "gradient"}) {
      const StyleOptions options("ellipses", ellipses.params, {"orient=" + orient, "sigma=" + sigma});
      const int rows = orientationRows(options);
      ASSERT_GE(rows, 3) << sigma;
      if (sigma == "3") {
        EXPECT_EQ(rows, 14) << "as kStyledRuns says";
      }
      const std::vector<double> expected = markAngles({layer, 230, 301}, options);
      const double fallback = options.number("angle") * kPi / 180;
      EXPECT_GT(std::count_if(expected.begin(), expected.end(), [&](double a) { return a != fallback; }), 3000)
          << "structure at most points";
      for (const int bandRows : {1, 7, 64}) {
        const std::vector<double> angles = bandAngles(whole, points, options, bandRows, rows);
        size_t differ = 0;
        for (size_t i = 0; i < points.size(); ++i) differ += angles[i] != expected[i];
        EXPECT_EQ(differ, 0u) << "sigma " << sigma << ", orient " << orient << ", bands of " << bandRows;
      }
      const std::vector<double> short_ = bandAngles(whole, points, options, 7, rows / 2);
      size_t differ = 0;
      for (size_t i = 0; i < points.size(); ++i) differ += short_[i] != expected[i];
      EXPECT_GT(differ, 0u) << "sigma " << sigma << ": half the rows read give other angles";
    }
}

// A line of a drawing cut into its numbers and the text between them.
struct Tokens {
  std::vector<std::string> text;  // text[i] before number i; the last after the last number
  std::vector<std::string> numbers;
};
Tokens tokensOf(const std::string& line) {
  static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?(e[-+]?[0-9]+)?)");
  Tokens t;
  size_t at = 0;
  for (auto it = std::sregex_iterator(line.begin(), line.end(), number); it != std::sregex_iterator(); ++it) {
    t.text.push_back(line.substr(at, static_cast<size_t>(it->position()) - at));
    t.numbers.push_back(it->str());
    at = static_cast<size_t>(it->position() + it->length());
  }
  t.text.push_back(line.substr(at));
  return t;
}

// Whether two printed numbers are the same up to one unit of their last printed digit
// (a mark's size from ∫I summed in another order: its last bits may differ).
bool samePrinted(const std::string& a, const std::string& b) {
  if (a == b) return true;
  const size_t dot = a.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(a.size() - dot - 1);
  return a.find('e') == std::string::npos && std::abs(std::stod(a) - std::stod(b)) <= 1.01 * std::pow(10, -decimals);
}

// The marks' lines of an SVG or CSV (the body: lines after the header that draw a
// mark), sorted: the in-memory run writes them in the sampler's order, a streamed run
// band after band.
std::vector<std::string> sortedMarks(const std::string& text, bool svg) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> marks;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {
      header = svg ? line.find("inkscape:groupmode=\"layer\"") == std::string::npos : false;
      if (!svg) marks.push_back("header " + line);
      continue;
    }
    if (svg && line.rfind("</", 0) == 0) continue;
    marks.push_back(line);
  }
  std::sort(marks.begin(), marks.end());
  return marks;
}

// The streamed drawing's marks are the in-memory one's: each line's text exactly, its
// numbers (positions, sizes, angles) to their last printed digit; and the header too.
void expectSameMarks(const std::string& memory, const std::string& streamed, bool svg, const std::string& what) {
  const std::vector<std::string> a = sortedMarks(memory, svg), b = sortedMarks(streamed, svg);
  ASSERT_GT(a.size(), 1000u) << what;
  ASSERT_EQ(b.size(), a.size()) << what;
  size_t differ = 0, exact = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    exact += a[i] == b[i];
    const Tokens x = tokensOf(a[i]), y = tokensOf(b[i]);
    bool same = x.text == y.text && x.numbers.size() == y.numbers.size();
    for (size_t k = 0; same && k < x.numbers.size(); ++k) same = samePrinted(x.numbers[k], y.numbers[k]);
    if (!same && differ++ < 3) ADD_FAILURE() << what << ":\n  " << a[i] << "\n  " << b[i];
  }
  EXPECT_EQ(differ, 0u) << what;
  EXPECT_GT(exact, a.size() * 9 / 10) << what << ": most lines are the same bytes";
  if (svg) {  // the document's header: the page, the layer, a stroke's width, a glyph's symbol
    EXPECT_EQ(memory.substr(0, memory.find("inkscape:groupmode")), streamed.substr(0, streamed.find("inkscape:groupmode")))
        << what;
  }
}

// --style and its --style-opt: every style that streams, the oriented ones reading 14
// rows around a point (sigma 3, the default), 10 (sigma 2) and 34 (sigma 8).
const std::string kStyledRuns[] = {
    "--style squares",
    "--style squares --style-opt orient=edge",
    "--style glyph --style-opt modulate=0 --style-opt calibrate=0 --style-opt orient=gradient --style-opt sigma=2",
    "--style ellipses --style-opt calibrate=0",
    "--style ellipses --style-opt calibrate=0 --style-opt sigma=8",
    "--style strokes --style-opt calibrate=0",  // its automatic width: a first pass sums the areas
};

// camera.png's 256 x 256 rows and columns 128..383 (the man, the tripod, the grass),
// 8-bit grey as read: a quarter of the pixels keeps the test's 66 runs cheap, and the
// map of a band in its middle rows is not the whole picture.
std::string cameraCrop(const testing::TempDir& dir) {
  auto in = OIIO::ImageInput::open(testing::samplePath("camera.png"));
  const OIIO::ImageSpec spec = in->spec();
  std::vector<float> pixels(spec.image_pixels() * static_cast<size_t>(spec.nchannels));
  EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()));
  std::vector<float> crop;
  for (int y = 128; y < 384; ++y)
    for (int x = 128; x < 384; ++x) crop.push_back(pixels[static_cast<size_t>(y * spec.width + x) * spec.nchannels]);
  const std::string path = dir / "crop.png";
  testing::writeImage(path, 256, 256, 1, crop);
  return path;
}

// Every style that streams, -n with the table and -m without it (a band's map then
// holds the band and the rows its style reads, no more), in bands of 1 row, 7 rows and
// more rows than the style reads (45): the streamed CSV and SVG have the in-memory
// run's marks.
TEST(StreamedStyles, EveryStyleEqualsTheInMemoryRun) {
  testing::TempDir dir;
  const std::string image = quoted(cameraCrop(dir)) + " --relax 0 ";
  struct Bands {
    std::string request;
    std::vector<int> csv, svg;
  };
  for (const std::string& style : kStyledRuns)
    for (const Bands& bands : {Bands{"-n 1500", {1, 7}, {7, 45}}, Bands{"-m 1.2e5 --no-lut", {1, 45}, {7}}})
      for (const std::string ext : {".csv", ".svg"}) {
        const std::string run = image + bands.request + " " + style + " -o ";
        const std::string memoryPath = dir / ("memory" + ext), streamedPath = dir / ("streamed" + ext);
        ASSERT_EQ(runStipple(run + quoted(memoryPath)).exitCode, 0) << style;
        const std::string memory = readFile(memoryPath);
        for (const int rows : ext == ".csv" ? bands.csv : bands.svg) {
          const auto r = runStipple(run + quoted(streamedPath) + " --band-rows " + std::to_string(rows));
          ASSERT_EQ(r.exitCode, 0) << style << ": " << r.err;
          expectSameMarks(memory, readFile(streamedPath), ext == ".svg",
                          style + " " + bands.request + ", bands of " + std::to_string(rows) + ext);
        }
      }
}

// Tiles of an oriented style (each reads its bands' maps with the style's rows) merge
// into the bytes of the one streamed run, SVG and CSV; so do strokes of the automatic
// width (each tile sums the areas of every band).
TEST(StreamedStyles, TilesOfAnOrientedStyleMergeIntoTheSingleRun) {
  testing::TempDir dir;
  const std::string image = quoted(cameraCrop(dir)) + " --relax 0 -n 1500 --band-rows 7 ";
  for (const std::string& style : {kStyledRuns[4], kStyledRuns[5]})
    for (const std::string ext : {".svg", ".csv"}) {
      const std::string run = image + style + " -o ";
      const std::string one = dir / ("one" + ext), plan = dir / "plan.txt";
      ASSERT_EQ(runStipple(run + quoted(one)).exitCode, 0);
      std::string tiles;
      for (int k = 1; k <= 3; ++k) {
        const std::string tile = dir / ("tile" + std::to_string(k) + ext);
        const auto r = runStipple(run + quoted(tile) + " --tile " + std::to_string(k) + "/3 --stream-plan " + quoted(plan));
        ASSERT_EQ(r.exitCode, 0) << r.err;
        tiles += " " + quoted(tile);
      }
      const auto merged = runStipple("merge" + tiles + " -o " + quoted(dir / ("merged" + ext)));
      ASSERT_EQ(merged.exitCode, 0) << merged.err;
      EXPECT_TRUE(readFile(dir / ("merged" + ext)) == readFile(one)) << style << ext;
      EXPECT_GT(testing::lineCount(readFile(one)), 1500) << ext;
    }
}

// What needs every mark is refused in one line that names the style and the option, and
// nothing is written: the tone calibration (ellipses, strokes and glyph calibrate by
// default), modulate (glyph's default), and a PNG or PDF of marks that are not round
// dots (a PDF fills them in batches in the marks' order).
TEST(StreamedStyles, RefusesWhatNeedsEveryMarkNamingTheStyle) {
  testing::TempDir dir;
  const std::string camera = quoted(testing::samplePath("camera.png")) + " --relax 0 --band-rows 64 -o ";
  const std::string svg = camera + quoted(dir / "a.svg") + " ";
  struct Refused {
    std::string args, says;
  };
  for (const Refused& refused : std::vector<Refused>{
           {svg + "--style ellipses", "--style ellipses with --band-rows: calibrate=2 (the style's default)"},
           {svg + "--style strokes", "--style strokes with --band-rows: calibrate=2"},
           {svg + "--style glyph --style-opt calibrate=0", "--style glyph with --band-rows: modulate=0.7"},
           {svg + "--style squares --style-opt modulate=0.5", "--style squares with --band-rows: modulate=0.5 needs"},
           {camera + quoted(dir / "a.png") + " --style squares", "a streamed PNG draws --style dots only, not squares"},
           {camera + quoted(dir / "a.pdf") + " --style strokes --style-opt calibrate=0 --style-opt width=1",
            "a streamed PDF draws --style dots only, not strokes"},
       }) {
    const auto r = runStipple(refused.args);
    EXPECT_NE(r.exitCode, 0) << refused.args;
    EXPECT_NE(r.err.find(refused.says), std::string::npos) << refused.args << ": " << r.err;
    EXPECT_EQ(testing::lineCount(r.err), 1) << r.err;
  }
  EXPECT_TRUE(dir.files().empty());
}

}  // namespace
}  // namespace stipple
