// Never lose a user's file, never crash, never hang (docs/robustness.md): every path a
// run writes against every input, failed runs that leave nothing, full disks, signals.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include "test_support.hpp"

namespace stipple::testing {
namespace {

void expectRefusedUntouched(const RunResult& r, const std::string& path, const std::string& before) {
  EXPECT_NE(r.exitCode, 0) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("overwrite its input"), std::string::npos) << r.err;
  EXPECT_EQ(readFile(path), before) << path << " was changed";
}

void writeGrey(const std::string& path, int w = 32, int h = 32, float value = 0.5f) {
  writeImage(path, w, h, 1, std::vector<float>(static_cast<size_t>(w) * h, value));
}

std::vector<std::string> sortedFiles(const TempDir& dir) {
  std::vector<std::string> names = dir.files();
  std::sort(names.begin(), names.end());
  return names;
}

TEST(OutputSafety, SaveImportanceOntoTheInputIsRefused) {
  TempDir dir;
  writeGrey(dir / "x.png");
  const std::string before = readFile(dir / "x.png");
  expectRefusedUntouched(runStipple(quoted(dir / "x.png") + " --save-importance " + quoted(dir / "x.png") + " -o " +
                                    quoted(dir / "out.svg")),
                         dir / "x.png", before);
  fs::create_symlink(dir / "x.png", dir / "link.png");  // through a link too
  expectRefusedUntouched(runStipple(quoted(dir / "x.png") + " --save-importance " + quoted(dir / "link.png") +
                                    " -o " + quoted(dir / "out.svg")),
                         dir / "x.png", before);
  EXPECT_FALSE(fs::exists(dir / "out.svg"));
}

TEST(OutputSafety, PerInkImportanceFilesOntoTheInputAreRefused) {
  TempDir dir;
  writeImage(dir / "x-cyan.png", 16, 16, 3, std::vector<float>(16 * 16 * 3, 0.3f));
  const std::string before = readFile(dir / "x-cyan.png");
  for (const std::string mode : {"rgb", "cmyk"})
    expectRefusedUntouched(runStipple(quoted(dir / "x-cyan.png") + " --color " + mode + " --save-importance " +
                                      quoted(dir / "x.png") + " -o " + quoted(dir / "out.svg")),
                           dir / "x-cyan.png", before);
  EXPECT_EQ(sortedFiles(dir), std::vector<std::string>{"x-cyan.png"});
}

TEST(OutputSafety, BatchOutputOntoAnInputIsRefusedAndCreatesNoFolder) {
  TempDir dir;
  fs::create_directories(dir.path() / "in");
  writeGrey(dir / "in/a.png");
  writeGrey(dir / "in/b.png");
  const std::string before = readFile(dir / "in/a.png");
  expectRefusedUntouched(runStipple(quoted(dir / "in") + " --format png -n 20 -o " + quoted(dir / "in/")),
                         dir / "in/a.png", before);
  // A refused batch makes no output folder.
  const RunResult twice = runStipple(quoted(dir / "in/a.png") + " " + quoted(dir / "in/a.png") + " -n 20 -o " +
                                     quoted(dir / "new/deeper/"));
  EXPECT_NE(twice.exitCode, 0);
  EXPECT_FALSE(fs::exists(dir / "new")) << twice.err;
}

TEST(OutputSafety, LightsPreviewAndOutputOntoTheInputAreRefused) {
  TempDir dir;
  writeImage(dir / "sky.exr", 32, 16, 3, std::vector<float>(32 * 16 * 3, 2.0f), OIIO::TypeDesc::FLOAT);
  const std::string before = readFile(dir / "sky.exr");
  expectRefusedUntouched(runStipple("lights " + quoted(dir / "sky.exr") + " -n 4 --preview " + quoted(dir / "sky.exr") +
                                    " -o " + quoted(dir / "l.json")),
                         dir / "sky.exr", before);
  fs::create_symlink(dir / "sky.exr", dir / "sky.json");
  expectRefusedUntouched(runStipple("lights " + quoted(dir / "sky.exr") + " -n 4 -o " + quoted(dir / "sky.json")),
                         dir / "sky.exr", before);
  EXPECT_FALSE(fs::exists(dir / "l.json"));
}

TEST(OutputSafety, CompareReportOntoTheInputIsRefused) {
  TempDir dir;
  fs::create_directories(dir.path() / "rep");
  writeGrey(dir / "rep/penrose.png", 24, 24);
  writeGrey(dir / "rep/side-by-side.png", 24, 24);
  for (const std::string name : {"penrose.png", "side-by-side.png"}) {
    const std::string before = readFile(dir / ("rep/" + name));
    expectRefusedUntouched(runStipple("compare " + quoted(dir / ("rep/" + name)) +
                                      " --methods penrose --runs 1 --no-tone-curve -q -o " + quoted(dir / "rep")),
                           dir / ("rep/" + name), before);
  }
}

}  // namespace
}  // namespace stipple::testing
