// Colour modes streamed (--color rgb / cmyk with --band-rows): each ink a layer, sampled
// with the whole image's domain moved by the ink's shift and its own share of -n, the
// same layers and marks as the in-memory run; PNG and PDF the same bytes.
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace stipple {
namespace {

using testing::quoted;
using testing::runStipple;
using testing::TempDir;

// A colour picture made here: each channel its own gradient and shapes, so that every
// ink of rgb and cmyk has a map of its own (and black, grey, where they meet).
std::string syntheticImage(const std::string& folder) {
  const int w = 150, h = 120;
  std::vector<float> pixels(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = &pixels[(static_cast<size_t>(y) * w + x) * 3];
      const double disc = std::hypot(x - 50.0, y - 60.0) < 30 ? 0.0 : 1.0;
      p[0] = static_cast<float>(0.15 + 0.85 * x / (w - 1.0));
      p[1] = static_cast<float>(disc * (0.2 + 0.8 * y / (h - 1.0)));
      p[2] = static_cast<float>((x / 25 + y / 20) % 2 ? 0.9 : 0.3);
    }
  const std::string path = folder + "/synthetic.tif";
  testing::writeImage(path, w, h, 3, pixels);
  return path;
}

// The top left 200 x 160 of scikit-image's astronaut (a photo: a flag, the suit, the dark
// background): each of the four inks of cmyk gets hundreds of its 3000 dots.
std::string astronautCrop(const std::string& folder) {
  const OIIO::ImageBuf photo("/usr/lib/python3/dist-packages/skimage/data/astronaut.png");
  const OIIO::ImageBuf crop = OIIO::ImageBufAlgo::cut(photo, OIIO::ROI(0, 200, 0, 160));
  const std::string path = folder + "/astronaut.tif";
  EXPECT_TRUE(crop.write(path)) << crop.geterror();
  return path;
}

// One mark line of a layer, as printed, and its radius where the tone rule's ∑I (summed
// in another order in memory: cv::sum) may move the last printed digit.
struct MarkLine {
  std::string place;  // the line without its radius
  double radius = 0;
  bool operator<(const MarkLine& o) const { return place < o.place; }
};

// A drawing's layers in file order: each layer's name (CSV) or opening tag (SVG) and its
// marks sorted; `frame` collects the rest (header, footer), which must match exactly.
struct Layers {
  std::vector<std::string> names;
  std::vector<std::vector<MarkLine>> marks;
  std::string frame;
};

// "x,y,radius,layer" lines: a new layer each time the name changes.
Layers csvLayers(const std::string& text) {
  Layers layers;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  layers.frame = line;
  while (std::getline(in, line)) {
    const size_t a = line.find(','), b = line.find(',', a + 1), c = line.find(',', b + 1);
    const std::string name = line.substr(c + 1);
    if (layers.names.empty() || layers.names.back() != name) layers.names.push_back(name), layers.marks.emplace_back();
    layers.marks.back().push_back({line.substr(0, b) + line.substr(c), std::stod(line.substr(b + 1, c - b - 1))});
  }
  for (auto& marks : layers.marks) std::sort(marks.begin(), marks.end());
  return layers;
}

// Circles `<circle cx=".." cy=".." r=".."/>` inside `<g inkscape:groupmode="layer" ...>`.
Layers svgLayers(const std::string& text) {
  Layers layers;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("<g inkscape:groupmode=\"layer\"", 0) == 0) {
      layers.names.push_back(line), layers.marks.emplace_back();
    } else if (const size_t r = line.find(" r=\""); r != std::string::npos && !layers.marks.empty()) {
      const size_t end = line.find('"', r + 4);
      layers.marks.back().push_back({line.substr(0, r) + line.substr(end), std::stod(line.substr(r + 4, end - r - 4))});
    } else {
      layers.frame += line + "\n";
    }
  }
  for (auto& marks : layers.marks) std::sort(marks.begin(), marks.end());
  return layers;
}

// The same layers in the same order, each with the same marks: places exactly as printed,
// radii to the last printed digit's unit.
void expectSameLayers(const Layers& streamed, const Layers& memory, size_t inks, const std::string& what) {
  ASSERT_EQ(memory.names.size(), inks) << what;
  EXPECT_EQ(streamed.names, memory.names) << what;
  EXPECT_EQ(streamed.frame, memory.frame) << what;
  ASSERT_EQ(streamed.marks.size(), memory.marks.size()) << what;
  for (size_t k = 0; k < memory.marks.size(); ++k) {
    ASSERT_EQ(streamed.marks[k].size(), memory.marks[k].size()) << what << ", layer " << k + 1;
    size_t moved = 0, resized = 0;
    for (size_t i = 0; i < memory.marks[k].size(); ++i) {
      moved += streamed.marks[k][i].place != memory.marks[k][i].place;
      resized += std::abs(streamed.marks[k][i].radius - memory.marks[k][i].radius) > 1.01e-3;
    }
    EXPECT_EQ(moved, 0u) << what << ", layer " << k + 1 << " of " << memory.marks[k].size() << " marks";
    EXPECT_EQ(resized, 0u) << what << ", layer " << k + 1;
  }
}

size_t inksOfMode(const std::string& mode) { return mode == "cmyk" ? 4 : 3; }

struct Picture {
  std::string path;
  int height;
};

// Every colour mode, -n and -m, SVG and CSV, in bands of 1 row, 37 rows and the whole
// height: the streamed layers are the in-memory layers.
void expectStreamedLayersEqualTheInMemoryRun(const Picture& picture) {
  TempDir dir;
  for (const std::string mode : {"rgb", "cmyk"})
    for (const std::string request : {"-n 3000", "-m 4e4"})
      for (const std::string ext : {"csv", "svg"}) {
        const std::string run = quoted(picture.path) + " --color " + mode + " " + request + " --relax 0 -o ";
        const auto memory = runStipple(run + quoted(dir / ("memory." + ext)));
        ASSERT_EQ(memory.exitCode, 0) << memory.err;
        const std::string memoryText = testing::readFile(dir / ("memory." + ext));
        const Layers memoryLayers = ext == "csv" ? csvLayers(memoryText) : svgLayers(memoryText);
        size_t marks = 0;
        for (const auto& layer : memoryLayers.marks) {
          marks += layer.size();
          EXPECT_GT(layer.size(), 20u) << mode << " " << request;
        }
        if (request[1] == 'n') {
          EXPECT_EQ(marks, 3000u) << mode;
        }
        for (const int rows : {1, 37, picture.height}) {
          const std::string what = mode + " " + request + " ." + ext + ", bands of " + std::to_string(rows);
          const auto r = runStipple(run + quoted(dir / ("streamed." + ext)) + " --band-rows " + std::to_string(rows));
          ASSERT_EQ(r.exitCode, 0) << what << ": " << r.err;
          const std::string text = testing::readFile(dir / ("streamed." + ext));
          expectSameLayers(ext == "csv" ? csvLayers(text) : svgLayers(text), memoryLayers, inksOfMode(mode), what);
        }
      }
  EXPECT_EQ(dir.files().size(), 4u) << "no layer's temporary is left";
}

TEST(StreamedColour, LayersOfASyntheticImageEqualTheInMemoryRun) {
  TempDir dir;
  expectStreamedLayersEqualTheInMemoryRun({syntheticImage(dir.path().string()), 120});
}

TEST(StreamedColour, LayersOfAPhotoEqualTheInMemoryRun) {
  TempDir dir;
  expectStreamedLayersEqualTheInMemoryRun({astronautCrop(dir.path().string()), 160});
}

// Inks combine per pixel: the streamed PNG composes each strip from every layer's dots
// that reach it; a PDF's layers are drawn at the end. Both the in-memory bytes.
TEST(StreamedColour, PngAndPdfEqualTheInMemoryRunByteForByte) {
  TempDir dir;
  const std::string photo = astronautCrop(dir.path().string());
  for (const auto& [mode, request] : {std::pair{"rgb", "-n 3000"}, {"cmyk", "-m 4e4 --dpi 300"}})
    for (const std::string ext : {"png", "pdf"}) {
      const std::string run = quoted(photo) + " --color " + mode + " " + request + " --relax 0 -o ";
      ASSERT_EQ(runStipple(run + quoted(dir / ("memory." + ext))).exitCode, 0);
      const std::string memory = testing::readFile(dir / ("memory." + ext));
      for (const int rows : {1, 37}) {
        const auto r = runStipple(run + quoted(dir / ("streamed." + ext)) + " --band-rows " + std::to_string(rows));
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_TRUE(testing::readFile(dir / ("streamed." + ext)) == memory) << mode << " " << request << " ." << ext
                                                                  << ", bands of " << rows;
      }
    }
}

// What a colour run cannot stream is refused in one line naming the option, and nothing
// is written; a failed write leaves neither the file nor a layer's temporary.
TEST(StreamedColour, RefusesWhatItCannotStreamAndAFailedWriteLeavesNothing) {
  TempDir dir;
  const std::string camera = quoted(testing::samplePath("camera.png")) + " --relax 0 --band-rows 64 ";
  const std::string run = camera + "--color rgb ";
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {"--tile 1/2 -o " + quoted(dir / "a.svg"), "--tile draws one ink"},
           {"--stream-plan " + quoted(dir / "plan.txt") + " -o " + quoted(dir / "a.svg"), "--stream-plan holds one ink"},
           {"--style strokes --style-opt calibrate=0 -o " + quoted(dir / "a.svg"), "--style-opt width=W"}}) {
    const auto r = runStipple(run + args);
    EXPECT_EQ(r.exitCode, 1) << args;
    EXPECT_NE(r.err.find(says), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(testing::lineCount(r.err), 1) << r.err;
  }
  // camera.png is grey: its cmyk dots are all black, the last layer's, so the limit is met
  // in that layer's temporary, before anything is appended.
  const auto full = testing::runStippleUnderFileLimit(camera + "--color cmyk -n 40000 -o " + quoted(dir / "big.svg"), 64);
  EXPECT_TRUE(full.exitCode == 1 && testing::lineCount(full.err) == 1) << full.err;
  EXPECT_NE(full.err.find("big.svg: cannot write"), std::string::npos) << full.err;
  EXPECT_TRUE(dir.files().empty()) << "neither the SVG nor a layer's temporary";
}

}  // namespace
}  // namespace stipple
