// The style catalogue: every style renders, options are checked like pbrt's
// parameters (a misspelling is an error), presets load, and the marks carry
// the tone rule's ink whatever their shape.
#include <gtest/gtest.h>

#include <fstream>
#include <pugixml.hpp>

#include "render/mark_outlines.hpp"
#include "model_cv/importance_mat.hpp"
#include "styles/glyph_outline.hpp"
#include "styles/style.hpp"
#include "tests/drawing_fixtures.hpp"
#include "tests/test_support.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {

MarkLayer marksOf(const std::string& style, const Layer& layer, int w, int h, std::vector<std::string> options = {}) {
  const StyleInfo& info = findStyle(style);
  const StyleOptions parsed(style, info.params, options);
  return info.make(parsed)->marks({layer, w, h});
}

double totalArea(const MarkLayer& marks) {
  double area = 0;
  for (const Mark& m : marks.marks) area += markArea(marks, m);
  return area;
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(Styles, CatalogueHasTheDocumentedStylesWithValidDefaults) {
  std::vector<std::string> names;
  for (const StyleInfo& info : styleCatalogue()) {
    names.push_back(info.name);
    EXPECT_FALSE(info.summary.empty());
    std::vector<std::string> defaults;
    for (const ParamSpec& p : info.params) {
      EXPECT_FALSE(p.help.empty()) << info.name << "." << p.name;
      if (!p.defaultValue.empty()) defaults.push_back(p.name + "=" + p.defaultValue);
    }
    EXPECT_NO_THROW(StyleOptions(info.name, info.params, defaults)) << info.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"dots", "squares", "ellipses", "strokes", "glyph"}));
}

TEST(Styles, EveryStyleRendersOneMarkPerPointToEveryFormat) {
  const ImportanceMap map = fixtures::photoLikeMap(160, 120);
  const Drawing drawing = fixtures::drawingOf(map, 800);
  for (const StyleInfo& info : styleCatalogue()) {
    EXPECT_EQ(marksOf(info.name, drawing.layers[0], 160, 120).marks.size(), drawing.layers[0].points.size());
    for (const char* ext : {".svg", ".pdf", ".png", ".csv"}) {
      OutputOptions options;
      options.style = info.name;
      const std::string path = testing::temporaryPath("style-" + info.name + ext);
      EXPECT_EQ(writeDrawing(drawing, path, options).marks, drawing.layers[0].points.size()) << info.name << ext;
      EXPECT_GT(std::filesystem::file_size(path), 100u) << info.name << ext;
    }
  }
}

TEST(Styles, WithoutOverlapCompensationEveryShapeCarriesTheSameInk) {
  const ImportanceMap map = fixtures::photoLikeMap(200, 150);
  const Drawing drawing = fixtures::drawingOf(map, 2000);
  const double ink = cv::sum(cv::min(matOf(map), 1.0f))[0];  // ∫ min(I, 1) dA
  for (const StyleInfo& info : styleCatalogue())
    EXPECT_NEAR(totalArea(marksOf(info.name, drawing.layers[0], 200, 150, {"overlap=0", "border=0"})), ink, 0.02 * ink)
        << info.name;
}

// Importance above 1 (a filter's overshoot) is full darkness for the ink; the
// points are denser there, so their marks are smaller, and the total ink is
// ∫ min(I, 1): the tone elsewhere does not change (it was divided by the peak).
TEST(Styles, ImportanceAboveOneIsFullDarknessForTheInk) {
  ImportanceMap map = fixtures::photoLikeMap(200, 150);
  map.values = floatImageOf(cv::Mat(matOf(map) * 2.0));  // 0.2 .. 1.9: half the map above 1
  const Drawing drawing = fixtures::drawingOf(map, 3000);
  const double ink = cv::sum(cv::min(matOf(map), 1.0f))[0];
  EXPECT_NEAR(totalArea(marksOf("dots", drawing.layers[0], 200, 150, {"overlap=0", "border=0"})), ink, 0.02 * ink);
  const MarkLayer marks = marksOf("dots", drawing.layers[0], 200, 150, {"overlap=0", "border=0"});
  const double areaPerUnit = cv::sum(matOf(map))[0] / 3000;  // ∫I / N: the area at I <= 1
  for (size_t i = 0; i < marks.marks.size(); ++i) {
    const double importance = drawing.layers[0].points[i].importance;
    const double area = kPi * marks.marks[i].radius * marks.marks[i].radius;
    EXPECT_NEAR(area, areaPerUnit / std::max(importance, 1.0), 1e-6 * areaPerUnit) << "I = " << importance;
  }
}

// A point of a relaxed layer that kept only a share of the table's move is
// enlarged for overlap between a raw point and a relaxed one, in proportion;
// dark points (t = 0.85), where the two coverage measurements differ most.
TEST(Styles, PointsThatKeptPartOfTheTablesMoveOverlapBetweenRawAndRelaxed) {
  const ImportanceMap map = fixtures::constantMap(200, 150, 0.85f);
  Layer layer = fixtures::sampledLayer(map, 1500, true);
  ASSERT_GT(layer.points.size(), 1000u);
  auto radiiWith = [&](bool relaxed, float share) {
    Layer copy = layer;
    copy.relaxed = relaxed;
    for (Stipple& s : copy.points) s.tableShare = share;
    return marksOf("dots", copy, 200, 150, {"border=0"});
  };
  const MarkLayer raw = radiiWith(false, 1), relaxed = radiiWith(true, 1), none = radiiWith(true, 0),
                  half = radiiWith(true, 0.5f);
  for (size_t i = 0; i < layer.points.size(); ++i) {
    const double a = raw.marks[i].radius * raw.marks[i].radius, b = relaxed.marks[i].radius * relaxed.marks[i].radius;
    ASSERT_GT(a, 1.02 * b) << "raw points overlap more: larger marks";
    EXPECT_NEAR(none.marks[i].radius, raw.marks[i].radius, 1e-9);
    EXPECT_NEAR(half.marks[i].radius * half.marks[i].radius, 0.5 * (a + b), 1e-9 * a);
  }
}

TEST(Styles, MinMaxRadiiFollowImportance) {
  Layer layer;
  layer.points = {{{1, 1}, 0.0f}, {{2, 2}, 1.0f}, {{3, 3}, 0.5f}};
  const MarkLayer marks = marksOf("dots", layer, 4, 4, {"min=1", "max=3"});
  EXPECT_NEAR(marks.marks[0].radius, 1, 1e-9);
  EXPECT_NEAR(marks.marks[1].radius, 3, 1e-9);
  EXPECT_NEAR(marks.marks[2].radius, std::sqrt(0.5 * (1 + 9)), 1e-9);  // area halfway
  EXPECT_NEAR(marksOf("dots", layer, 4, 4, {"radius=2.5"}).marks[2].radius, 2.5, 1e-12);
}

TEST(Styles, OrientedMarksFollowTheStructureTensor) {
  ImportanceMap stripes = fixtures::constantMap(64, 64, 0);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) stripes.values.at(x, y) = 0.5f + 0.4f * std::sin(x * 0.4f);  // varies along x
  Layer layer;
  layer.map = &stripes;
  for (int i = 8; i < 56; i += 8) layer.points.push_back({{static_cast<double>(i), 32.0}, 0.5f});
  for (const Mark& m : marksOf("ellipses", layer, 64, 64, {"orient=edge"}).marks)
    EXPECT_NEAR(std::abs(std::cos(m.angle)), 0, 0.05);  // along the stripes: vertical
  for (const Mark& m : marksOf("strokes", layer, 64, 64, {"orient=gradient"}).marks)
    EXPECT_NEAR(std::abs(std::cos(m.angle)), 1, 0.05);  // across them: horizontal
  for (const Mark& m : marksOf("squares", layer, 64, 64, {"orient=fixed", "angle=30"}).marks)
    EXPECT_NEAR(m.angle, kPi / 6, 1e-12);
}

TEST(Styles, OptionsAreCheckedStrictly) {
  const ImportanceMap map = fixtures::constantMap(32, 32, 0.5f);
  const Drawing drawing = fixtures::drawingOf(map, 50);
  const std::string path = testing::temporaryPath("strict.svg");
  const auto fails = [&](const std::string& style, std::vector<std::string> opts, const std::string& needle) {
    OutputOptions o;
    o.style = style;
    o.styleOptions = std::move(opts);
    try {
      writeDrawing(drawing, path, o);
      ADD_FAILURE() << style << ": no error, wanted one mentioning '" << needle << "'";
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
    }
  };
  fails("dot", {}, "unknown style 'dot'");
  fails("dots", {"radus=2"}, "unknown option 'radus'");
  fails("dots", {"radius"}, "KEY=VALUE");
  fails("dots", {"radius=big"}, "not a number");
  fails("dots", {"size=0"}, "outside");
  fails("ellipses", {"orient=sideways"}, "not one of");
  fails("dots", {"ink=#12345"}, "ink");
  fails("glyph", {"svg=/nonexistent.svg"}, "nonexistent");
}

TEST(Styles, PresetsSetTheStyleAndCommandLineOptionsWin) {
  const std::string preset = testing::temporaryPath("mine.txt");
  writeText(preset, "# my look\nstyle=ellipses\naspect = 4\nink=#ff0000\n");
  const ResolvedStyle resolved = resolveStyle(preset, {"aspect=2"});
  EXPECT_EQ(resolved.info->name, "ellipses");
  const StyleOptions options(resolved.info->name, resolved.info->params, resolved.keyValues);
  EXPECT_EQ(options.number("aspect"), 2);
  EXPECT_EQ(options.text("ink"), "#ff0000");
  writeText(preset, "aspect=4\n");
  EXPECT_THROW(resolveStyle(preset, {}), UserError);
}

TEST(Styles, ShippedPresetsAllLoad) {
  size_t presets = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(STIPPLE_SOURCE_DIR) + "/styles/presets")) {
    const ResolvedStyle r = resolveStyle(entry.path().string(), {});
    EXPECT_NO_THROW(StyleOptions(r.info->name, r.info->params, r.keyValues)) << entry.path();
    ++presets;
  }
  EXPECT_GE(presets, 3u);
}

TEST(Styles, GlyphsFromACharacterAndFromAnSvgFile) {
  const Glyph star = characterGlyph("\u2605", "DejaVu Sans");
  EXPECT_GT(star.inkArea, 0.5);
  EXPECT_LT(star.inkArea, 4);
  const std::string svg = testing::temporaryPath("glyph.svg");
  // A square with a square hole, drawn in opposite windings: the ink is 4 · (1 − 1/4).
  writeText(svg, R"(<svg xmlns="http://www.w3.org/2000/svg"><path d="M0 0 H10 V10 H0 Z m2.5 2.5 v5 h5 v-5 z"/></svg>)");
  EXPECT_NEAR(svgGlyph(svg).inkArea, 3, 0.05);
  writeText(svg, R"(<svg xmlns="http://www.w3.org/2000/svg"><path d="M0 0 A 5 5 0 0 1 10 0 Z"/></svg>)");
  EXPECT_THROW(svgGlyph(svg), UserError);
  writeText(svg, R"(<svg xmlns="http://www.w3.org/2000/svg"><circle cx="5" cy="5" r="5"/></svg>)");
  EXPECT_NEAR(svgGlyph(svg).inkArea, kPi, 0.05);
}

TEST(Styles, ADitheredRasterIsDrawnAsDotsWithItsTone) {
  const ImportanceMap map = fixtures::constantMap(64, 64, 0.5f);
  cv::Mat checker(64, 64, CV_8UC1);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) checker.at<uint8_t>(y, x) = (x + y) % 2 ? 255 : 0;
  Drawing drawing;
  drawing.width = drawing.height = 64;
  drawing.layers.push_back(rasterLayer(checker, &map));
  EXPECT_EQ(drawing.layers[0].points.size(), 64u * 32u);
  const std::string path = testing::temporaryPath("dither.png");
  OutputOptions options;
  options.dpi = 4 * 96.0;  // 4 output pixels per map pixel: the dots are resolved
  writeDrawing(drawing, path, options);
  EXPECT_NEAR(cv::mean(fixtures::readDarkness(path))[0], 0.5, 0.03);
}

}  // namespace
}  // namespace stipple

namespace stipple {
namespace {

}  // namespace
}  // namespace stipple

namespace stipple {
namespace {

using testing::runStipple;

// Through the command line: style options reach the style, and a misspelt one is a one-line error.
TEST(Styles, CommandLineSelectsAndChecksStyles) {
  const std::string input = std::string(STIPPLE_SOURCE_DIR) + "/samples/camera.png";
  const std::string output = testing::temporaryPath("cli.svg");
  ASSERT_EQ(runStipple(input + " -n 500 -o " + output + " --style ellipses --style-opt aspect=3").exitCode, 0);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(output.c_str()));
  EXPECT_EQ(doc.select_nodes("//ellipse").size(), 500u);
  const testing::RunResult misspelt = runStipple(input + " -n 500 -o " + output + " --style-opt radios=2");
  const std::string& errors = misspelt.err;
  EXPECT_NE(misspelt.exitCode, 0);
  EXPECT_NE(errors.find("unknown option 'radios'"), std::string::npos) << errors;
  EXPECT_EQ(std::count(errors.begin(), errors.end(), '\n'), 1) << errors;
}

TEST(Styles, AnEmptyLayerDrawsAnEmptyPage) {
  Drawing drawing;
  drawing.width = 40, drawing.height = 30;
  drawing.layers.emplace_back();
  for (const StyleInfo& info : styleCatalogue())
    for (bool plotter : {false, true}) {
      OutputOptions o;
      o.style = info.name;
      o.plotter = plotter;
      EXPECT_EQ(writeDrawing(drawing, testing::temporaryPath("empty.svg"), o).marks, 0u);
      EXPECT_NO_THROW(writeDrawing(drawing, testing::temporaryPath("empty.png"), o));
    }
}

}  // namespace
}  // namespace stipple
