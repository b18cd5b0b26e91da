// `stipple compare` as a user meets it: files, tables and errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/correction_table.hpp"
#include "test_support.hpp"

namespace stipple::testing {
namespace {

// RFC 4180 fields: commas inside double quotes do not split, "" is a quote.
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') fields.back() += line[++i];
    else if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) fields.emplace_back();
    else fields.back() += c;
  }
  return fields;
}

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) rows.push_back(csvFields(line));
  return rows;
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// A 160 x 120 crop of the camera sample: small enough for quick runs.
std::string cameraCrop(const TempDir& dir) {
  auto in = OIIO::ImageInput::open(samplePath("camera.png"));
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> pixels(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
  std::vector<float> crop;
  for (int y = 100; y < 220; ++y)
    for (int x = 180; x < 340; ++x) crop.push_back(pixels[(static_cast<size_t>(y) * spec.width + x) * spec.nchannels]);
  writeImage(dir / "crop.png", 160, 120, 1, crop);
  return dir / "crop.png";
}

TEST(CompareCommand, WritesTablesPlotAndRenderings) {
  TempDir dir;
  const std::string input = cameraCrop(dir);
  const RunResult r = runStipple("compare " + quoted(input) + " -o " + quoted(dir / "report") +
                                 " --methods floyd-steinberg,white-noise-dither,penrose --runs 3 -q");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* file : {"results.csv", "results.json", "error-vs-time.png", "side-by-side.png",
                           "floyd-steinberg.png", "white-noise-dither.png", "penrose.png"})
    EXPECT_GT(fs::file_size(fs::path(dir / "report") / file), 100u) << file;
  const auto rows = csvRows(readFile(dir / "report/results.csv"));
  ASSERT_EQ(rows.size(), 4u);
  const size_t psnr = column(rows[0], "psnr_best_shift_db"), method = column(rows[0], "method");
  EXPECT_EQ(rows[1][method], "floyd-steinberg");
  EXPECT_GT(std::stod(rows[1][psnr]), std::stod(rows[2][psnr]) + 5) << "Floyd-Steinberg beats white noise";
  const auto json = nlohmann::json::parse(readFile(dir / "report/results.json"));
  ASSERT_EQ(json["methods"].size(), 3u);
  EXPECT_EQ(json["width"], 160);
  EXPECT_EQ(json["methods"][2]["method"], "penrose");
  EXPECT_EQ(json["methods"][2]["seconds"].size(), 3u);
  EXPECT_EQ(lineCount(r.out), 4) << r.out;  // header and one line per method
}

// A colour image also gets the colour methods, measured in colour; a grey one does not.
TEST(CompareCommand, ColourImagesGetTheColourMethods) {
  TempDir dir;
  std::vector<float> pixels;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x) pixels.insert(pixels.end(), {x / 80.0f, y / 60.0f, 0.3f});
  writeImage(dir / "colour.png", 80, 60, 3, pixels);
  const RunResult r = runStipple("compare " + quoted(dir / "colour.png") + " -o " + quoted(dir / "report") +
                                 " --methods floyd-steinberg --runs 1 --no-tone-curve -n 800 -q");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto rows = csvRows(readFile(dir / "report/colour-results.csv"));
  ASSERT_EQ(rows.size(), 5u);
  const size_t method = column(rows[0], "method"), marks = column(rows[0], "marks");
  const size_t deltaE = column(rows[0], "mean_delta_e2000");
  EXPECT_EQ(rows[1][method], "fs-rgb");
  EXPECT_EQ(rows[4][method], "stipple-cmyk");
  EXPECT_EQ(rows[4][marks], "800");
  for (size_t i = 1; i < rows.size(); ++i) EXPECT_LT(std::stod(rows[i][deltaE]), 15) << rows[i][method];
  EXPECT_NE(r.out.find("colour method"), std::string::npos) << r.out;
  const RunResult grey = runStipple("compare " + quoted(cameraCrop(dir)) + " -o " + quoted(dir / "grey") +
                                    " --methods floyd-steinberg --runs 1 --no-tone-curve -q");
  ASSERT_EQ(grey.exitCode, 0) << grey.err;
  EXPECT_FALSE(fs::exists(dir / "grey/colour-results.csv"));
}

TEST(CompareCommand, UserKernelJoinsTheRun) {
  TempDir dir;
  const std::string input = cameraCrop(dir);
  {
    std::ofstream(dir / "k.json") << R"({"name": "two-tap", "origin": 0, "weights": [[0, 1], [1, 0]], "divisor": 2})";
  }
  const RunResult r = runStipple("compare " + quoted(input) + " -o " + quoted(dir / "out") + " --methods bayer-4 --kernel " +
                                 quoted(dir / "k.json") + " --runs 1 --no-tone-curve -q");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto rows = csvRows(readFile(dir / "out/results.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2][0], "two-tap");
  EXPECT_TRUE(fs::exists(fs::path(dir / "out") / "two-tap.png"));
}

// --style draws each method's output as marks: a raster halftone one per ink pixel.
TEST(CompareCommand, StyleDrawsEveryMethodsOutputAsMarks) {
  TempDir dir;
  const std::string input = cameraCrop(dir);
  const std::string common = "compare " + quoted(input) + " -o " + quoted(dir / "report") +
                             " --methods floyd-steinberg,bayer-8,penrose --runs 1 --no-tone-curve -q --style ellipses";
  const RunResult r = runStipple(common + " --style-opt aspect=3 --style-format svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto rows = csvRows(readFile(dir / "report/results.csv"));
  ASSERT_EQ(rows.size(), 4u);
  for (size_t i = 1; i < rows.size(); ++i) {
    const std::string svg = readFile(dir / ("report/ellipses/" + rows[i][0] + ".svg"));
    size_t ellipses = 0;
    for (size_t at = svg.find("<ellipse"); at != std::string::npos; at = svg.find("<ellipse", at + 1)) ++ellipses;
    EXPECT_EQ(std::to_string(ellipses), rows[i][column(rows[0], "marks")]) << rows[i][0];
    EXPECT_GT(ellipses, 1000u) << rows[i][0];
  }
  const RunResult png = runStipple(common + " --style-zoom 3");
  ASSERT_EQ(png.exitCode, 0) << png.err;
  auto in = OIIO::ImageInput::open(dir / "report/ellipses/floyd-steinberg.png");
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().width, 3 * 160);
  EXPECT_EQ(in->spec().height, 3 * 120);
}

TEST(CompareCommand, BadRequestsAreOneLineErrors) {
  TempDir dir;
  const std::string input = cameraCrop(dir);
  for (const std::string& args : {std::string(" --methods nonsense"), std::string(" --methods penrose,penrose"),
                                  std::string(" --runs 0"), std::string(" --lut no-such-table.txt"),
                                  std::string(" --style crayons"), std::string(" --style dots --style-opt radios=1"),
                                  std::string(" --style dots --style-format gif"),
                                  std::string(" --style glyph --style-opt svg=missing.svg")}) {
    const RunResult r = runStipple("compare " + quoted(input) + " -o " + quoted(dir / "out") + args);
    EXPECT_NE(r.exitCode, 0) << args;
    EXPECT_EQ(lineCount(r.err), 1) << args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out/results.csv"));
}

TEST(CompareCommand, TinyImageIsAOneLineError) {
  TempDir dir;
  writeImage(dir / "tiny.png", 8, 8, 1, std::vector<float>(64, 0.5f));
  const RunResult r = runStipple("compare " + quoted(dir / "tiny.png") + " -o " + quoted(dir / "out"));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("tiny.png"), std::string::npos) << r.err;
}

TEST(CompareCommand, WhiteImageNeedsNoInk) {
  TempDir dir;
  writeImage(dir / "white.png", 40, 30, 1, std::vector<float>(40 * 30, 1.0f));
  const RunResult r = runStipple("compare " + quoted(dir / "white.png") + " -o " + quoted(dir / "out") +
                                 " --methods floyd-steinberg,penrose,cdf-halton,lloyd-2 --runs 1 -q");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto rows = csvRows(readFile(dir / "out/results.csv"));
  ASSERT_EQ(rows.size(), 5u);
  for (size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), rows[0].size()) << rows[i][0];
    EXPECT_EQ(rows[i][column(rows[0], "marks")], "0") << rows[i][0];
    EXPECT_EQ(rows[i][column(rows[0], "psnr_db")], "inf") << rows[i][0];
  }
  EXPECT_TRUE(nlohmann::json::parse(readFile(dir / "out/results.json"))["methods"][0]["psnr_db"].is_null());
}

TEST(CompareCommand, PenroseTableRunsWithAGivenTable) {
  TempDir dir;
  const std::string input = cameraCrop(dir);
  CorrectionTable zero;  // every offset 0: the corrected points are the plain ones
  zero.importanceBins = 4;
  zero.offsets.assign(4 * kStructuralIndices, Vec2{0, 0});
  zero.provenance = "test: no correction";
  {
    std::ofstream(dir / "zero.lut") << formatCorrectionTable(zero);
  }
  const RunResult r = runStipple("compare " + quoted(input) + " -o " + quoted(dir / "out") +
                                 " --methods penrose,penrose-table --lut " + quoted(dir / "zero.lut") +
                                 " --runs 1 --no-tone-curve -q");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto rows = csvRows(readFile(dir / "out/results.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2][0], "penrose-table");
  const size_t marks = column(rows[0], "marks"), psnr = column(rows[0], "psnr_db");
  EXPECT_EQ(rows[1][marks], rows[2][marks]);
  EXPECT_FALSE(rows[2][psnr].empty());
  // A zero table changes no point (the drawings differ: relaxed layers get
  // their own tone rule), as the main job's CSV shows.
  auto positions = [](const std::string& csv) {
    std::string xy;
    std::istringstream in(csv);
    for (std::string line; std::getline(in, line);) xy += line.substr(0, line.rfind(',')) + "\n";
    return xy;
  };
  ASSERT_EQ(runStipple(quoted(input) + " -n 500 --lut " + quoted(dir / "zero.lut") + " -o " + quoted(dir / "a.csv")).exitCode, 0);
  ASSERT_EQ(runStipple(quoted(input) + " -n 500 --no-lut -o " + quoted(dir / "b.csv")).exitCode, 0);
  EXPECT_EQ(positions(readFile(dir / "a.csv")), positions(readFile(dir / "b.csv")));
}

}  // namespace
}  // namespace stipple::testing
