// The command line as a user meets it: the main job, its errors, its promises.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace stipple::testing {
namespace {

std::vector<std::array<double, 3>> parseCsv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,radius");
  std::vector<std::array<double, 3>> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::array<double, 3> r{};
    char comma;
    std::istringstream fields(line);
    fields >> r[0] >> comma >> r[1] >> comma >> r[2];
    rows.push_back(r);
  }
  return rows;
}

inline void expectOneLineErrorNaming(const RunResult& r, const std::string& name) {
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
}

TEST(Cli, MissingInputIsAOneLineErrorAndWritesNothing) {
  TempDir dir;
  // As a user sees it: the process's exit status and stderr.
  const RunResult r = runStippleProcess(quoted(dir / "nope.png") + " -o " + quoted(dir / "out.svg"));
  expectOneLineErrorNaming(r, "nope.png");
  EXPECT_TRUE(dir.files().empty());
}

TEST(Cli, NotAnImageIsAOneLineErrorAndTheInputIsUntouched) {
  TempDir dir;
  {
    std::ofstream(dir / "notes.png") << "this is not a picture\n";
  }
  const RunResult r = runStipple(quoted(dir / "notes.png") + " -o " + quoted(dir / "out.pdf"));
  expectOneLineErrorNaming(r, "notes.png");
  EXPECT_EQ(dir.files(), std::vector<std::string>{"notes.png"});
  EXPECT_EQ(readFile(dir / "notes.png"), "this is not a picture\n");
}

TEST(Cli, UnknownOutputExtensionIsRefusedBeforeAnyWork) {
  TempDir dir;
  const RunResult r = runStipple(quoted(samplePath("camera.png")) + " -o " + quoted(dir / "out.xyz"));
  expectOneLineErrorNaming(r, "out.xyz");
  EXPECT_TRUE(dir.files().empty());
}

TEST(Cli, MainJobWritesSvgPdfPngAndCsv) {
  TempDir dir;
  for (const std::string ext : {"svg", "pdf", "png", "csv"}) {
    const RunResult r = runStipple(quoted(samplePath("camera.png")) + " -n 3000 -o " + quoted(dir / ("out." + ext)));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_GT(fs::file_size(dir / ("out." + ext)), 1000u) << ext;
  }
  EXPECT_EQ(dir.files().size(), 4u) << "no temporary files left behind";
  const std::string svg = readFile(dir / "out.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_EQ(readFile(dir / "out.pdf").rfind("%PDF", 0), 0u);
}

TEST(Cli, ExactPointCountOnARealPhoto) {
  TempDir dir;
  for (int n : {1, 17, 1000, 25000}) {
    const RunResult r = runStipple(quoted(samplePath("camera.png")) + " -n " + std::to_string(n) + " -o " +
                                   quoted(dir / "points.csv"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto rows = parseCsv(readFile(dir / "points.csv"));
    EXPECT_EQ(rows.size(), static_cast<size_t>(n));
    for (const auto& row : rows) {
      EXPECT_GE(row[0], 0);
      EXPECT_LT(row[0], 512);
      EXPECT_GE(row[1], 0);
      EXPECT_LT(row[1], 512);
    }
  }
}

TEST(Cli, OutputsAreByteIdenticalAcrossRuns) {
  TempDir dir;
  for (const std::string ext : {"svg", "png", "csv", "pdf"}) {
    const std::string args = quoted(samplePath("camera.png")) + " -n 4000 -o " + quoted(dir / ("a." + ext));
    ASSERT_EQ(runStipple(args).exitCode, 0);
    ASSERT_EQ(runStipple(quoted(samplePath("camera.png")) + " -n 4000 -o " + quoted(dir / ("b." + ext))).exitCode, 0);
    const std::string a = readFile(dir / ("a." + ext)), b = readFile(dir / ("b." + ext));
    if (ext == "pdf") {
      // PDFs carry a creation date; everything else must match.
      EXPECT_EQ(a.size(), b.size());
    } else {
      EXPECT_EQ(a, b) << ext;
    }
  }
}

TEST(Cli, OneDarkPixelOnALargeWhiteImageGetsTheOnlyPoint) {
  TempDir dir;
  const int w = 3000, h = 2000, px = 2222, py = 1111;
  std::vector<float> pixels(static_cast<size_t>(w) * h, 1.0f);
  pixels[static_cast<size_t>(py) * w + px] = 0.0f;
  writeImage(dir / "white.png", w, h, 1, pixels);
  const RunResult r = runStipple(quoted(dir / "white.png") + " -n 1 --no-lut -o " + quoted(dir / "p.csv"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto rows = parseCsv(readFile(dir / "p.csv"));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(static_cast<int>(rows[0][0]), px);
  EXPECT_EQ(static_cast<int>(rows[0][1]), py);
}

TEST(Cli, StdoutTakesSvg) {
  const RunResult r = runStipple(quoted(samplePath("camera.png")) + " -n 500 -o -");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("<svg"), std::string::npos);
}

TEST(Cli, FolderOutputForSeveralInputs) {
  TempDir dir;
  const RunResult r = runStipple(quoted(samplePath("camera.png")) + " " + quoted(samplePath("camera.png")) + " -o " +
                                 quoted(dir / "prints/"));
  EXPECT_NE(r.exitCode, 0) << "two inputs with one name would write the same output";
  std::vector<float> grey(64 * 64, 0.5f);
  writeImage(dir / "grey.png", 64, 64, 1, grey);
  const RunResult ok = runStipple(quoted(samplePath("camera.png")) + " " + quoted(dir / "grey.png") +
                                  " -n 200 --format csv -j 2 -o " + quoted(dir / "prints/"));
  ASSERT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_EQ(parseCsv(readFile(dir / "prints/camera.csv")).size(), 200u);
  EXPECT_EQ(parseCsv(readFile(dir / "prints/grey.csv")).size(), 200u);
}

TEST(Cli, BadOptionValuesAreOneLineErrors) {
  TempDir dir;
  const std::string in = quoted(samplePath("camera.png")) + " -o " + quoted(dir / "o.svg") + " ";
  expectOneLineErrorNaming(runStipple(in + "--width 20parsecs"), "parsecs");
  expectOneLineErrorNaming(runStipple(in + "-n -5"), "points");
  expectOneLineErrorNaming(runStipple(in + "--frobnicate"), "frobnicate");
  expectOneLineErrorNaming(runStipple(in + "--input-transfer rec709"), "rec709");
  EXPECT_TRUE(dir.files().empty());
}

TEST(Cli, BadDrawingOptionsAreOneLineErrorsAndWriteNothing) {
  TempDir dir;
  for (const std::string ext : {"svg", "pdf", "png"}) {
    const std::string in = quoted(samplePath("camera.png")) + " -n 300 -o " + quoted(dir / ("o." + ext)) + " ";
    expectOneLineErrorNaming(runStipple(in + "--style crayons"), "crayons");
    expectOneLineErrorNaming(runStipple(in + "--style ellipses --style-opt aspect=0.2"), "aspect");
    expectOneLineErrorNaming(runStipple(in + "--style dots --style-opt radius=big"), "radius");
    expectOneLineErrorNaming(runStipple(in + "--style glyph --style-opt svg=" + quoted(dir / "missing.svg")),
                             "missing.svg");
    expectOneLineErrorNaming(runStipple(in + "--width 0mm"), "0mm");
    expectOneLineErrorNaming(runStipple(in + "--height -3cm"), "-3cm");
    expectOneLineErrorNaming(runStipple(in + "--page A9"), "A9");
    expectOneLineErrorNaming(runStipple(in + "--page 210x297yards"), "yards");
    expectOneLineErrorNaming(runStipple(in + "--margin -1mm"), "-1mm");
    expectOneLineErrorNaming(runStipple(in + "--page A5 --margin 80mm"), "margin");
    expectOneLineErrorNaming(runStipple(in + "--page A4 --width 200mm"), "does not fit");
  }
  const std::string big = quoted(samplePath("camera.png")) + " -n 300 -o " + quoted(dir / "big.png");
  expectOneLineErrorNaming(runStipple(big + " --page 841x1189mm --dpi 2400"), "too large");  // A0 at 2400 dpi
  expectOneLineErrorNaming(runStipple(big + " --width 1000mm --dpi 1200"), "too large");
  EXPECT_TRUE(dir.files().empty());
}

TEST(Cli, PageSizeAsPopplerReadsIt) {
  TempDir dir;
  const RunResult r = runStipple(quoted(samplePath("camera.png")) + " -n 1000 --page A4-landscape --margin 15mm -o " +
                                 quoted(dir / "print.pdf"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const RunResult info = runCommand("pdfinfo " + quoted(dir / "print.pdf"));
  EXPECT_NE(info.out.find("841.89 x 595.276 pts (A4)"), std::string::npos) << info.out;
}


TEST(CliBatch, FoldersShardsAndSkipExisting) {
  TempDir dir;
  fs::create_directories(dir.path() / "photos/more");
  std::vector<float> grey(32 * 32, 0.5f);
  for (const std::string name : {"a.png", "b.png", "c.tif", "more/d.png"}) writeImage(dir / ("photos/" + name), 32, 32, 1, grey);
  {
    std::ofstream(dir / "photos/notes.txt") << "not an image\n";
  }
  // Two shards of the recursive listing a, b, c, more/d: 1/2 takes a and c, 2/2 takes b and more/d.
  const std::string common = quoted(dir / "photos") + " -r -n 50 --format csv -o " + quoted(dir / "out/");
  const RunResult first = runStipple(common + " --shard 1/2");
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_TRUE(fs::exists(dir / "out/a.csv"));
  EXPECT_TRUE(fs::exists(dir / "out/c.csv"));
  EXPECT_FALSE(fs::exists(dir / "out/b.csv"));
  const RunResult second = runStipple(common + " --shard 2/2");
  ASSERT_EQ(second.exitCode, 0) << second.err;
  EXPECT_TRUE(fs::exists(dir / "out/b.csv"));
  EXPECT_TRUE(fs::exists(dir / "out/more/d.csv"));
  const auto before = fs::last_write_time(dir / "out/a.csv");
  const RunResult again = runStipple(common + " --skip-existing -v");
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_NE(again.err.find("4 skipped"), std::string::npos) << again.err;
  EXPECT_EQ(fs::last_write_time(dir / "out/a.csv"), before);
  expectOneLineErrorNaming(runStipple(common + " --shard 3/2"), "shard");
}

TEST(CliBatch, OneBadImageDoesNotStopTheOthers) {
  TempDir dir;
  std::vector<float> grey(32 * 32, 0.5f);
  writeImage(dir / "good.png", 32, 32, 1, grey);
  {
    std::ofstream(dir / "bad.png") << "garbage";
  }
  const RunResult r = runStipple(quoted(dir / "bad.png") + " " + quoted(dir / "good.png") + " -n 40 --format csv -o " +
                                 quoted(dir / "out/"));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("bad.png"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "out/good.csv"));
  EXPECT_FALSE(fs::exists(dir / "out/bad.csv"));
}


TEST(CliExtremes, OnePixelImageAndAllWhiteImage) {
  TempDir dir;
  writeImage(dir / "dot.png", 1, 1, 1, {0.2f});
  const RunResult tiny = runStipple(quoted(dir / "dot.png") + " -n 5 -o " + quoted(dir / "dot.csv"));
  ASSERT_EQ(tiny.exitCode, 0) << tiny.err;
  EXPECT_EQ(lineCount(readFile(dir / "dot.csv")), 6);
  writeImage(dir / "white.png", 40, 30, 1, std::vector<float>(1200, 1.0f));
  const RunResult white = runStipple(quoted(dir / "white.png") + " -o " + quoted(dir / "white.svg"));
  EXPECT_EQ(white.exitCode, 0) << white.err;
  EXPECT_NE(white.err.find("zero everywhere"), std::string::npos) << white.err;
  EXPECT_EQ(lineCount(white.err), 1);
}


TEST(CliImportance, SaveImportanceWritesOneFilePerInk) {
  TempDir dir;
  std::vector<float> rgb(16 * 16 * 3, 0.3f);
  writeImage(dir / "colour.png", 16, 16, 3, rgb);
  const RunResult r = runStipple(quoted(dir / "colour.png") + " --color rgb -n 100 --save-importance " +
                                 quoted(dir / "map.exr") + " -o " + quoted(dir / "out.svg"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const std::string ink : {"cyan", "magenta", "yellow"}) EXPECT_TRUE(fs::exists(dir / ("map-" + ink + ".exr"))) << ink;
  const RunResult one = runStipple(quoted(dir / "colour.png") + " -n 100 --save-importance " + quoted(dir / "grey.png") +
                                   " -o " + quoted(dir / "out.svg"));
  ASSERT_EQ(one.exitCode, 0) << one.err;
  EXPECT_TRUE(fs::exists(dir / "grey.png"));
}


TEST(CliImportance, SaveImportanceWithAnotherExtensionIsRefusedBeforeAnyWork) {
  TempDir dir;
  writeImage(dir / "grey.png", 8, 8, 1, std::vector<float>(64, 0.5f));
  const RunResult r = runStipple(quoted(dir / "grey.png") + " -n 10 --save-importance " + quoted(dir / "map.tif") +
                                 " -o " + quoted(dir / "out.svg"));
  expectOneLineErrorNaming(r, "map.tif");
  EXPECT_EQ(dir.files(), std::vector<std::string>{"grey.png"});
  const RunResult batch = runStipple(quoted(dir / "grey.png") + " " + quoted(dir / "grey.png") +
                                     " --save-importance " + quoted(dir / "map.exr") + " -o " + quoted(dir / "out/"));
  expectOneLineErrorNaming(batch, "--save-importance");
}

// Broken files of every kind: one line naming the file, a non-zero exit, no output,
// the input untouched.
TEST(CliImportance, BrokenInputsAreOneLineErrors) {
  TempDir dir;
  std::vector<float> noise(128 * 128);
  for (size_t i = 0; i < noise.size(); ++i) noise[i] = static_cast<float>((i * 2654435761u) % 1000) / 1000;
  writeImage(dir / "noise.png", 128, 128, 1, noise);
  const std::string whole = readFile(dir / "noise.png");
  {
    std::ofstream(dir / "cut.png", std::ios::binary) << whole.substr(0, whole.size() * 3 / 4);
    std::ofstream(dir / "header.png", std::ios::binary) << whole.substr(0, 40);
    std::ofstream(dir / "empty.jpg").flush();
  }
  for (const std::string name : {"cut.png", "header.png", "empty.jpg"}) {
    const std::string before = readFile(dir / name);
    // In a process: libpng's own "libpng error:" lines are not passed on to its stderr.
    const RunResult r = runStippleProcess(quoted(dir / name) + " -o " + quoted(dir / "out.svg"));
    expectOneLineErrorNaming(r, name);
    EXPECT_FALSE(fs::exists(dir / "out.svg")) << name;
    EXPECT_EQ(readFile(dir / name), before) << name;
  }
  EXPECT_EQ(dir.files().size(), 4u) << "no temporary files left behind";
}

// Zero points is a result, not a failure: exit 0, one warning, a valid empty drawing.
TEST(CliImportance, ZeroImportanceGivesAnEmptyDrawingAndExitZero) {
  TempDir dir;
  writeImage(dir / "white.png", 20, 10, 1, std::vector<float>(200, 1.0f));
  const RunResult csv = runStipple(quoted(dir / "white.png") + " -o " + quoted(dir / "white.csv"));
  EXPECT_EQ(csv.exitCode, 0);
  EXPECT_EQ(csv.err, "stipple: warning: " + (dir / "white.png") + ": importance is zero everywhere: no points\n");
  EXPECT_TRUE(parseCsv(readFile(dir / "white.csv")).empty());
  const RunResult magnitude = runStipple(quoted(dir / "white.png") + " -m 5 --color cmyk -o " + quoted(dir / "white.svg"));
  EXPECT_EQ(magnitude.exitCode, 0) << magnitude.err;
  EXPECT_EQ(lineCount(magnitude.err), 1) << magnitude.err;
  EXPECT_NE(readFile(dir / "white.svg").find("</svg>"), std::string::npos);
}

TEST(CliRelaxation, DefaultTableMovesPointsAndKeepsTheCount) {
  TempDir dir;
  const std::string in = quoted(samplePath("camera.png")) + " -n 3000 -o ";
  ASSERT_EQ(runStipple(in + quoted(dir / "relaxed.csv")).exitCode, 0);
  ASSERT_EQ(runStipple(in + quoted(dir / "raw.csv") + " --no-lut").exitCode, 0);
  ASSERT_EQ(runStipple(in + quoted(dir / "eight.csv") + " --lut builtin:8").exitCode, 0);
  const std::string relaxed = readFile(dir / "relaxed.csv"), raw = readFile(dir / "raw.csv");
  EXPECT_EQ(lineCount(relaxed), 3001);
  EXPECT_EQ(lineCount(raw), 3001);
  EXPECT_EQ(lineCount(readFile(dir / "eight.csv")), 3001);
  EXPECT_NE(relaxed, raw);
  EXPECT_NE(relaxed, readFile(dir / "eight.csv"));
  const RunResult missing = runStipple(in + quoted(dir / "x.csv") + " --lut " + quoted(dir / "none.txt"));
  EXPECT_NE(missing.exitCode, 0);
  EXPECT_EQ(lineCount(missing.err), 1) << missing.err;
  EXPECT_NE(missing.err.find("none.txt"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "x.csv"));
}

// The default's extra iteration where fine texture still moves is the default's: a given
// --relax 3 runs 3 (-v counts them). The texture: per-pixel noise of darkness 0.15-1 as
// float (linear light 1 - darkness), where the default runs 4 at 3000 points.
TEST(CliRelaxation, GivenRelaxRunsExactlyThatMany) {
  TempDir dir;
  constexpr int kSide = 192;
  std::vector<float> light(static_cast<size_t>(kSide) * kSide);
  uint32_t state = 12345;
  for (float& v : light) {
    state = state * 1664525u + 1013904223u;
    v = 0.85f * (1.0f - static_cast<float>(state >> 8) / 16777216.0f);
  }
  writeImage(dir / "texture.exr", kSide, kSide, 1, light, OIIO::TypeDesc::FLOAT);
  const std::string in = quoted(dir / "texture.exr") + " -n 3000 -v -o " + quoted(dir / "out.csv");
  const RunResult byDefault = runStipple(in), given = runStipple(in + " --relax 3");
  const RunResult four = runStipple(in + " --relax 4");
  ASSERT_EQ(byDefault.exitCode, 0) << byDefault.err;
  ASSERT_EQ(given.exitCode, 0) << given.err;
  EXPECT_NE(byDefault.err.find(", 4 iterations)"), std::string::npos) << byDefault.err;
  EXPECT_NE(given.err.find(", 3 iterations)"), std::string::npos) << given.err;
  EXPECT_NE(four.err.find(", 4 iterations)"), std::string::npos) << four.err;  // no fifth either
}

// -v says what the importance went through, so a user can see that nothing else ran.
TEST(Cli, VerboseListsTheImportanceStepsThatRan) {
  TempDir dir;
  const std::string in = quoted(samplePath("camera.png")) + " -n 500 -o " + quoted(dir / "o.svg");
  const RunResult plain = runStipple(in + " -v --filter blur=1");
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  EXPECT_NE(plain.err.find("importance: read 8-bit integer, decoded sRGB, then blur=1\n"), std::string::npos)
      << plain.err;
  const RunResult linear = runStipple(in + " -v --input-transfer linear --invert");
  EXPECT_NE(linear.err.find("importance: read 8-bit integer, decoded linear, then invert\n"), std::string::npos)
      << linear.err;
  EXPECT_EQ(runStipple(in + " --filter blur=1").err, "");  // quiet unless asked
}

// The rough edges a new user met (issue 10): each a clear one-line answer.
TEST(CliRoughEdges, OneOutputFileForSeveralInputsIsAnError) {
  TempDir dir;
  std::vector<float> grey(32 * 32, 0.5f);
  writeImage(dir / "a.png", 32, 32, 1, grey);
  writeImage(dir / "b.png", 32, 32, 1, grey);
  const RunResult r = runStipple(quoted(dir / "a.png") + " " + quoted(dir / "b.png") + " -n 50 -o " + quoted(dir / "one.pdf"));
  expectOneLineErrorNaming(r, "one.pdf");
  EXPECT_NE(r.err.find("--format pdf"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "one.pdf"));
}

TEST(CliRoughEdges, PlotterWithCsvIsAnError) {
  TempDir dir;
  const RunResult r = runStipple(quoted(samplePath("camera.png")) + " -n 100 --plotter -o " + quoted(dir / "x.csv"));
  expectOneLineErrorNaming(r, "--plotter");
  EXPECT_TRUE(dir.files().empty());
}

TEST(CliRoughEdges, FontThatIsNotInstalledIsAnError) {
  TempDir dir;
  const std::string in = quoted(samplePath("camera.png")) + " -n 100 --style glyph -o " + quoted(dir / "g.svg");
  expectOneLineErrorNaming(runStipple(in + " --style-opt font=NoSuchFontFamily"), "NoSuchFontFamily");
  EXPECT_TRUE(dir.files().empty());
  EXPECT_EQ(runStipple(in + " --style-opt 'font=DejaVu Sans'").exitCode, 0);  // fonts-dejavu-core
  EXPECT_EQ(runStipple(in + " --style-opt font=serif").exitCode, 0);           // a generic family
}

TEST(CliRoughEdges, NumbersInMessagesArePrintedShort) {
  TempDir dir;
  const std::string in = quoted(samplePath("camera.png")) + " -n 100 -o " + quoted(dir / "o.svg");
  const RunResult style = runStipple(in + " --style ellipses --style-opt aspect=0.2");
  EXPECT_NE(style.err.find("outside [1, "), std::string::npos) << style.err;
  EXPECT_EQ(style.err.find(".000000"), std::string::npos) << style.err;
  const RunResult filter = runStipple(in + " --filter blur=sigma:0");
  EXPECT_NE(filter.err.find("[0.1, 500]"), std::string::npos) << filter.err;
  const RunResult verbose = runStipple(in + " -v --gamma 1.8");
  EXPECT_NE(verbose.err.find("then gamma=1.8\n"), std::string::npos) << verbose.err;
}

TEST(CliRoughEdges, VerboseSaysWhatRelaxationDidAtTheBorder) {
  TempDir dir;
  const RunResult r = runStipple(quoted(samplePath("camera.png")) + " -n 3000 -v -o " + quoted(dir / "o.csv"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err.find("dropped"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("3000 points"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("stay where they were sampled"), std::string::npos) << r.err;
  EXPECT_EQ(parseCsv(readFile(dir / "o.csv")).size(), 3000u);
}

TEST(CliRoughEdges, ZeroPointsAskedForIsNoWarning) {
  TempDir dir;
  const RunResult r = runStipple(quoted(samplePath("camera.png")) + " -n 0 -o " + quoted(dir / "o.csv"));
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(parseCsv(readFile(dir / "o.csv")).empty());
}

TEST(CliRoughEdges, ListSaysPenroseTableUsesTheBuiltInTable) {
  const RunResult r = runStipple("list");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const size_t row = r.out.find("penrose-table");
  ASSERT_NE(row, std::string::npos) << r.out;
  const std::string line = r.out.substr(row, r.out.find('\n', row) - row);
  EXPECT_EQ(line.find("needs"), std::string::npos) << line;
  EXPECT_NE(line.find("built-in"), std::string::npos) << line;
}

TEST(CliRoughEdges, VersionNamesTheLibraries) {
  const RunResult r = runStipple("--version");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  for (const char* name : {"stipple 0.", "OpenCV 4.", "OpenImageIO 2.", "Cairo 1."})
    EXPECT_NE(r.out.find(name), std::string::npos) << name << " in " << r.out;
}

// The README's first picture is what its caption says: the caption's dot count, given to
// the command its script runs, redraws the picture byte for byte. (Its caption once said
// 20 000 dots for a 7000-dot picture; a stale gallery after a change of the method fails
// here too: rerun scripts/make-gallery-styles.sh.)
TEST(CliRoughEdges, ReadmePictureIsTheDotCountItsCaptionStates) {
  const std::string readme = readFile(std::string(STIPPLE_SOURCE_DIR) + "/README.md");
  const std::string picture = "](samples/gallery/styles-dots.png)";
  const size_t end = readme.find(picture);
  ASSERT_NE(end, std::string::npos) << "the README shows samples/gallery/styles-dots.png";
  const std::string caption = readme.substr(readme.rfind("![", end), end - readme.rfind("![", end));
  const size_t as = caption.find(" as ");
  ASSERT_NE(as, std::string::npos) << caption;
  const std::string dots = caption.substr(as + 4, caption.find(" dots") - as - 4);
  ASSERT_FALSE(dots.empty()) << caption;
  const std::string script = readFile(std::string(STIPPLE_SOURCE_DIR) + "/scripts/make-gallery-styles.sh");
  EXPECT_NE(script.find("\npoints=" + dots + "\n"), std::string::npos) << "the gallery script draws " << dots << " dots";
  TempDir dir;
  const RunResult r = runStipple(quoted(samplePath("camera.png")) + " -q -n " + dots + " -o " + quoted(dir / "dots.png"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(readFile(dir / "dots.png") == readFile(std::string(STIPPLE_SOURCE_DIR) + "/samples/gallery/styles-dots.png"))
      << "samples/gallery/styles-dots.png is not what -n " << dots << " draws now";
}

}  // namespace
}  // namespace stipple::testing
