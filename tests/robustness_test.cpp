// Never lose a user's file, never crash, never hang (docs/robustness.md): every path a
// run writes against every input, failed runs that leave nothing, full disks, signals.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>

#include <csignal>
#include <chrono>
#include <thread>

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


// A tmpfs of 256 KiB mounted by the test (CI runs as root), filled but for `free` bytes,
// or mounted read-only. Tests skip, saying why, where mounting is not allowed.
class SmallDisk {
 public:
  explicit SmallDisk(size_t free, bool readOnly = false) {
    mounted_ = mount("tmpfs", mount_.path().c_str(), "tmpfs", readOnly ? MS_RDONLY : 0, "size=256k") == 0;
    if (!mounted_ || readOnly) return;
    std::ofstream(path("filler"), std::ios::binary) << std::string(256 * 1024 - free, 'x');
  }
  ~SmallDisk() {
    if (mounted_) umount(mount_.path().c_str());
  }
  bool mounted() const { return mounted_; }
  // Takes what is left (after the test wrote its old files), but for `free` bytes.
  void fillUp(size_t free) {
    struct statvfs s {};
    if (statvfs(mount_.path().c_str(), &s) != 0) return;
    const size_t left = static_cast<size_t>(s.f_bavail) * s.f_frsize;
    if (left > free) std::ofstream(path("filler"), std::ios::binary | std::ios::app) << std::string(left - free, 'x');
  }
  std::string path(const std::string& name) const { return mount_ / name; }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(mount_.path()))
      if (e.path().filename() != "filler") names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  TempDir mount_;
  bool mounted_ = false;
};

#define REQUIRE_SMALL_DISK(disk) \
  if (!(disk).mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root / CAP_SYS_ADMIN)"

void expectOneLineFailure(const RunResult& r, const std::string& words) {
  EXPECT_NE(r.exitCode, 0) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(".tmp"), std::string::npos) << "names a temporary: " << r.err;
}

TEST(FullDisk, PngDrawingFailsAndKeepsTheOldFile) {
  SmallDisk disk(8 * 1024);
  REQUIRE_SMALL_DISK(disk);
  std::ofstream(disk.path("out.png")) << "the old file\n";
  const RunResult r = runStipple(quoted(samplePath("camera.png")) + " -n 20000 --dpi 300 -o " + quoted(disk.path("out.png")));
  expectOneLineFailure(r, "No space left on device");
  EXPECT_EQ(readFile(disk.path("out.png")), "the old file\n");
  EXPECT_EQ(disk.files(), std::vector<std::string>{"out.png"});
}

TEST(FullDisk, SaveImportancePngLightsPreviewAndCompareLeaveNothing) {
  SmallDisk disk(8 * 1024);
  REQUIRE_SMALL_DISK(disk);
  expectOneLineFailure(runStipple(quoted(samplePath("camera.png")) + " -n 200 --save-importance " +
                                  quoted(disk.path("map.png")) + " -o " + quoted(disk.path("out.csv"))),
                       "No space left on device");
  expectOneLineFailure(runStipple("lights " + quoted(samplePath("camera.png")) + " -n 4 -o " + quoted(disk.path("l.json")) +
                                  " --preview " + quoted(disk.path("p.png"))),
                       "No space left on device");
  expectOneLineFailure(runStipple("compare " + quoted(samplePath("camera.png")) +
                                  " --methods penrose,floyd-steinberg --runs 1 --no-tone-curve -q -o " +
                                  quoted(disk.path("rep"))),
                       "No space left on device");
  EXPECT_EQ(disk.files(), std::vector<std::string>{}) << "a failed run leaves nothing it made";
}

TEST(FullDisk, ReadOnlyFolderGivesTheReason) {
  SmallDisk disk(0, true);
  REQUIRE_SMALL_DISK(disk);
  expectOneLineFailure(runStipple(quoted(samplePath("camera.png")) + " -n 100 -o " + quoted(disk.path("out.svg"))),
                       "Read-only file system");
}

// In a subshell: runCommand's own redirections come after and would win.
RunResult runWithStdout(const std::string& args, const std::string& redirect) {
  return runCommand("( '" + std::string(STIPPLE_EXE) + "' " + args + " " + redirect + " )");
}

TEST(FullDisk, StandardOutputErrorsAreErrors) {
  const std::string camera = quoted(samplePath("camera.png"));
  expectOneLineFailure(runWithStdout(camera + " -n 100 -o -", ">/dev/full"), "No space left on device");
  const RunResult build = runWithStdout("lut build --iv-bins 1 --outer-rounds 1 --inner-rounds 1 --patches 1 "
                                        "--patch-points 200 --lloyd-iterations 1 -o -", ">/dev/full");
  EXPECT_NE(build.exitCode, 0);
  EXPECT_NE(build.err.find("stipple: cannot write standard output: No space left on device"), std::string::npos)
      << build.err;
  expectOneLineFailure(runWithStdout("lut show builtin:8", ">/dev/full"), "No space left on device");
  expectOneLineFailure(runWithStdout(camera + " -n 100 -o -", ">&-"), "standard output");
}

TEST(FailedRun, LeavesNothingItMade) {
  TempDir dir;
  writeGrey(dir / "in.png");
  // The PNG is refused after the map was made: the map goes too.
  const RunResult png = runStipple(quoted(dir / "in.png") + " -n 20 --width 9000mm --dpi 10000 --save-importance " +
                                   quoted(dir / "map.png") + " -o " + quoted(dir / "out.png"));
  expectOneLineFailure(png, "out.png: a PNG of");
  const RunResult lights = runStipple("lights " + quoted(dir / "in.png") + " -n 4 -o " + quoted(dir / "l.csv") +
                                      " --preview " + quoted(dir / "l.unknown-format"));
  EXPECT_NE(lights.exitCode, 0);
  EXPECT_EQ(sortedFiles(dir), std::vector<std::string>{"in.png"});
}

TEST(Replacing, KeepsTheModeAndFitsLongNames) {
  TempDir dir;
  writeGrey(dir / "in.png");
  std::ofstream(dir / "out.svg") << "old";
  fs::permissions(dir / "out.svg", fs::perms::owner_read | fs::perms::owner_write);
  ASSERT_EQ(runStipple(quoted(dir / "in.png") + " -n 20 -o " + quoted(dir / "out.svg")).exitCode, 0);
  EXPECT_EQ(fs::status(dir / "out.svg").permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_NE(readFile(dir / "out.svg"), "old");
  const std::string longName = std::string(249, 'n') + ".svg";  // 253 bytes, legal
  const RunResult r = runStipple(quoted(dir / "in.png") + " -n 20 -o " + quoted(dir / longName));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / longName));
}

// SIGINT, SIGTERM and SIGHUP while the PDF is being written: the temporary is removed
// and the process dies of the signal.
TEST(Signals, RemoveTheTemporaryBeingWritten) {
  TempDir dir;
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      execl(STIPPLE_EXE, STIPPLE_EXE, samplePath("camera.png").c_str(), "-q", "-n", "1000000", "--relax", "0", "-o",
            (dir / "big.pdf").c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    bool seen = false;
    for (int i = 0; i < 6000 && !seen; ++i) {
      for (const std::string& name : dir.files()) seen |= name.find(".tmp") != std::string::npos;
      if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_TRUE(seen) << "no temporary appeared";
    kill(child, signal);
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << signal << " status " << status;
    EXPECT_EQ(dir.files(), std::vector<std::string>{}) << "signal " << signal;
  }
}

TEST(Numbers, NotFiniteOrOutOfRangeValuesAreRefused) {
  TempDir dir;
  writeGrey(dir / "in.png");
  const std::string in = quoted(dir / "in.png") + " ";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"-m nan -o x.svg", "--magnitude"},          {"-m 0 -o x.svg", "--magnitude"},
      {"--dpi nan -o x.svg", "--dpi"},             {"--dpi 1e-300 -o x.svg", "--dpi"},
      {"--width 1e9mm -o x.png", "1e9mm"},         {"--margin 1e308mm -o x.svg", "1e308mm"},
      {"--margin 1e308mm --plotter -o x.svg", "1e308mm"}, {"--page 1e300x100mm -o x.svg", "1e300"},
      {"--gamma inf -o x.svg", "--gamma"},         {"-m 1e300 -o x.svg", "limit of 100000000"},
      {"--shard 2/18446744073709551615 -o out/", "--shard"}, {"--shard 1/-1 -o out/", "--shard"},
      {"--shard 1/2x -o out/", "--shard"}};
  for (const auto& [args, named] : cases) {
    const RunResult r = runStipple(in + args);
    EXPECT_NE(r.exitCode, 0) << args;
    EXPECT_EQ(lineCount(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << args << ": " << r.err;
    EXPECT_LT(r.err.size(), 200u) << "short numbers: " << r.err;
  }
  for (const std::string lut : {"lut refine builtin:8 --step nan -o t.txt", "lut build --patch-points nan -o t.txt"}) {
    const RunResult r = runStipple(lut);
    EXPECT_NE(r.exitCode, 0) << lut;
    EXPECT_NE(r.err.find("not a finite number"), std::string::npos) << r.err;
  }
  EXPECT_EQ(sortedFiles(dir), std::vector<std::string>{"in.png"});
}

TEST(Limits, PixelCountIsCheckedFromTheHeader) {
  TempDir dir;
  // A valid PNG header of 20000 x 20000 and a few rows: refused before any allocation.
  auto chunk = [](const std::string& type, const std::string& data) {
    std::string out;
    for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((data.size() >> shift) & 0xff);
    const std::string body = type + data;
    out += body;
    const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()));
    for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((crc >> shift) & 0xff);
    return out;
  };
  std::string header = {0, 0, 0x4e, 0x20, 0, 0, 0x4e, 0x20, 8, 0, 0, 0, 0};
  const std::string rows(20001 * 4, '\0');  // four rows of filter byte 0 and black
  std::string packed(compressBound(rows.size()), '\0');
  uLongf packedSize = packed.size();
  compress(reinterpret_cast<Bytef*>(packed.data()), &packedSize, reinterpret_cast<const Bytef*>(rows.data()), rows.size());
  packed.resize(packedSize);
  std::ofstream(dir / "bomb.png", std::ios::binary) << std::string("\x89PNG\r\n\x1a\n", 8) << chunk("IHDR", header)
                                                    << chunk("IDAT", packed) << chunk("IEND", "");
  const RunResult bomb = runStipple(quoted(dir / "bomb.png") + " -o " + quoted(dir / "x.svg"));
  expectOneLineFailure(bomb, "--max-megapixels");
  EXPECT_NE(bomb.err.find("bomb.png: 20000 x 20000 is 400 megapixels"), std::string::npos) << bomb.err;
  writeGrey(dir / "small.png", 100, 100);
  expectOneLineFailure(runStipple(quoted(dir / "small.png") + " --max-megapixels 0.005 -o " + quoted(dir / "x.svg")),
                       "more than the limit of 0.005");
  EXPECT_EQ(runStipple(quoted(dir / "small.png") + " --max-megapixels 0.01 -n 10 -o " + quoted(dir / "x.svg")).exitCode, 0);
  expectOneLineFailure(runStipple("lights " + quoted(dir / "small.png") + " --max-megapixels 0.005 -o -"),
                       "--max-megapixels");
}

TEST(Limits, DevicesFoldersAndHugeTablesAreRefusedQuickly) {
  TempDir dir;
  writeGrey(dir / "in.png");
  expectOneLineFailure(runStipple("/dev/zero -o " + quoted(dir / "x.svg")), "/dev/zero: not a regular file");
  expectOneLineFailure(runStipple("--lut /dev/zero " + quoted(dir / "in.png") + " -o " + quoted(dir / "x.svg")),
                       "/dev/zero: not a regular file");
  expectOneLineFailure(runStipple("lut show /dev/zero"), "/dev/zero: not a regular file");
  expectOneLineFailure(runStipple("--lut " + quoted(dir.path().string()) + " " + quoted(dir / "in.png") + " -o " +
                                  quoted(dir / "x.svg")),
                       "is a folder");
  expectOneLineFailure(runStipple("lut refine " + quoted(dir / "in.png") + " -o " + quoted(dir / "t.txt")), "in.png");
  EXPECT_EQ(sortedFiles(dir), std::vector<std::string>{"in.png"});
}

TEST(Batch, SymbolicLinkLoopsDoNotStopTheBatch) {
  TempDir dir;
  fs::create_directories(dir.path() / "in");
  writeGrey(dir / "in/good.png");
  fs::create_symlink(dir / "in/loop.png", dir / "in/loop.png");
  const RunResult r = runStipple(quoted(dir / "in") + " -n 20 --format csv -o " + quoted(dir / "out/"));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_TRUE(fs::exists(dir / "out/good.csv")) << r.err;
  EXPECT_NE(r.err.find("loop.png"), std::string::npos) << r.err;
  // An output path that is a link loop: reported, never std::terminate.
  fs::create_directories(dir.path() / "out2");
  fs::create_symlink(dir / "out2/good.csv", dir / "out2/good.csv");
  writeGrey(dir / "in2.png");
  const RunResult skip = runStipple(quoted(dir / "in/good.png") + " " + quoted(dir / "in2.png") +
                                    " --skip-existing -j 2 -n 20 --format csv -o " + quoted(dir / "out2/"));
  EXPECT_EQ(skip.exitCode, 0) << skip.err;  // the loop is not an existing output: it is replaced
  EXPECT_EQ(skip.err.find("terminate"), std::string::npos) << skip.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "out2/good.csv")) << skip.err;
  EXPECT_TRUE(fs::exists(dir / "out2/in2.csv")) << skip.err;
}

TEST(Messages, NewlinesInNamesAreEscaped) {
  TempDir dir;
  const RunResult r = runStipple(quoted(dir / "two\nlines.png") + " -o " + quoted(dir / "x.svg"));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("two\\nlines.png: no such file"), std::string::npos) << r.err;
}

TEST(Glyphs, NotFiniteCoordinatesAreRefusedAndHugeOutlinesSimplified) {
  TempDir dir;
  writeGrey(dir / "in.png");
  std::ofstream(dir / "nan.svg") << "<svg xmlns='http://www.w3.org/2000/svg'><path d='M 0 0 L 1 0 L nan 1 Z'/></svg>";
  expectOneLineFailure(runStipple(quoted(dir / "in.png") + " --style glyph --style-opt svg=" + quoted(dir / "nan.svg") +
                                  " -n 50 -o " + quoted(dir / "x.svg")),
                       "finite");
  // A circle of 200 000 points: drawn as a few hundred.
  std::ostringstream circle, noise;
  circle << "<svg xmlns='http://www.w3.org/2000/svg'><polygon points='";
  noise << "<svg xmlns='http://www.w3.org/2000/svg'><polygon points='";
  for (int i = 0; i < 200000; ++i) {
    const double a = 2 * M_PI * i / 200000;
    circle << 100 + 90 * std::cos(a) << ',' << 100 + 90 * std::sin(a) << ' ';
    noise << (i * 7919LL) % 1000 << ',' << (i * 104729LL) % 997 << ' ';
  }
  circle << "'/></svg>";
  noise << "'/></svg>";
  std::ofstream(dir / "circle.svg") << circle.str();
  std::ofstream(dir / "noise.svg") << noise.str();
  const RunResult ok = runStipple(quoted(dir / "in.png") + " --style glyph --style-opt svg=" + quoted(dir / "circle.svg") +
                                  " -n 500 -o " + quoted(dir / "c.svg"));
  ASSERT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_LT(fs::file_size(dir / "c.svg"), 5'000'000u) << "500 marks of an unsimplified outline";
  const RunResult pdf = runStipple(quoted(dir / "in.png") + " --style glyph --style-opt svg=" + quoted(dir / "circle.svg") +
                                   " -n 500 -o " + quoted(dir / "c.pdf"));  // took past 120 s before
  ASSERT_EQ(pdf.exitCode, 0) << pdf.err;
  EXPECT_LT(fs::file_size(dir / "c.pdf"), 2'000'000u) << "500 marks of an unsimplified outline";
  expectOneLineFailure(runStipple(quoted(dir / "in.png") + " --style glyph --style-opt svg=" + quoted(dir / "noise.svg") +
                                  " -n 50 -o " + quoted(dir / "x.svg")),
                       "points after simplification");
}

// Headers claiming 100000 x 100000 (PNG, TIFF), 10^9 x 1 (TIFF: "std::bad_alloc" once) and
// 65500 x 65500 (JPEG): refused from the header in one line, naming the file and the option.
TEST(Limits, BombHeadersOfEveryFormatAreRefused) {
  TempDir dir;
  const auto be32 = [](uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
  };
  // A small PNG and JPEG with their sizes rewritten (the PNG's IHDR CRC recomputed).
  writeGrey(dir / "small.png", 8, 8);
  std::string png = readFile(dir / "small.png");
  png.replace(16, 8, be32(100000) + be32(100000));
  const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(png.data() + 12), 17);
  png.replace(29, 4, be32(static_cast<uint32_t>(crc)));
  std::ofstream(dir / "png-bomb.png", std::ios::binary) << png;
  writeGrey(dir / "small.jpg", 8, 8);
  std::string jpeg = readFile(dir / "small.jpg");
  const size_t sof = jpeg.find("\xff\xc0");
  ASSERT_NE(sof, std::string::npos);
  jpeg.replace(sof + 5, 4, std::string{'\xff', '\xdc', '\xff', '\xdc'});  // height, width 65500
  std::ofstream(dir / "jpeg-bomb.jpg", std::ios::binary) << jpeg;
  // A minimal strip TIFF (little-endian, 8-bit grey, one strip of a few bytes).
  const auto tiff = [](uint32_t width, uint32_t height) {
    const auto le = [](uint32_t v, int bytes) {
      std::string out;
      for (int i = 0; i < bytes; ++i) out += static_cast<char>(v >> (8 * i));
      return out;
    };
    const std::vector<std::pair<uint16_t, uint32_t>> tags{{256, width}, {257, height}, {258, 8},   {259, 1}, {262, 1},
                                                          {273, 200},   {277, 1},      {278, height}, {279, 16}};
    std::string out = "II*" + std::string(1, '\0') + le(8, 4) + le(static_cast<uint32_t>(tags.size()), 2);
    for (const auto& [tag, value] : tags) out += le(tag, 2) + le(tag == 258 || tag == 259 || tag == 262 || tag == 277 ? 3 : 4, 2) + le(1, 4) + le(value, 4);
    out += le(0, 4);
    out.resize(200, '\0');
    return out + std::string(16, '\x80');
  };
  std::ofstream(dir / "tiff-bomb.tif", std::ios::binary) << tiff(100000, 100000);
  std::ofstream(dir / "wide.tif", std::ios::binary) << tiff(1000000000, 1);
  for (const auto& [name, size] : std::vector<std::pair<std::string, std::string>>{
           {"png-bomb.png", "100000 x 100000 is 1e+04 megapixels"},
           {"jpeg-bomb.jpg", "65500 x 65500 is 4290 megapixels"},
           {"tiff-bomb.tif", "100000 x 100000 is 1e+04 megapixels"},
           {"wide.tif", "1000000000 x 1 is 1000 megapixels"}}) {
    const RunResult r = runStipple(quoted(dir / name) + " -o " + quoted(dir / "x.svg"));
    expectOneLineFailure(r, "--max-megapixels");
    EXPECT_NE(r.err.find(name + ": " + size), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "x.svg"));
}

// The main job and `lights` on tiled files (they died of SIGFPE): the same output as the untiled file.
TEST(TiledInput, MainJobAndLightsMatchTheUntiledFile) {
  TempDir dir;
  const int w = 90, h = 45;
  std::vector<float> v(static_cast<size_t>(w) * h * 3);
  for (size_t i = 0; i < v.size(); ++i) v[i] = static_cast<float>((i * 7919) % 1000) / 250;
  for (const std::string ext : {"tif", "exr"}) {
    const std::string flat = dir / ("flat." + ext), tiled = dir / ("tiled." + ext);
    writeImage(flat, w, h, 3, v, OIIO::TypeDesc::FLOAT);
    auto out = OIIO::ImageOutput::create(tiled);
    OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::FLOAT);
    spec.tile_width = spec.tile_height = 32;
    ASSERT_TRUE(out->open(tiled, spec) && out->write_image(OIIO::TypeDesc::FLOAT, v.data()) && out->close());
    for (const std::string command : {"", "lights "}) {
      const std::string common = command + (command.empty() ? "-n 300 -o -" : "-n 20 -o -");
      const RunResult a = runStipple(common.substr(0, command.size()) + quoted(flat) + " " + common.substr(command.size()));
      const RunResult b = runStipple(common.substr(0, command.size()) + quoted(tiled) + " " + common.substr(command.size()));
      ASSERT_EQ(b.exitCode, 0) << ext << " " << command << b.err;
      EXPECT_EQ(a.exitCode, 0) << a.err;
      EXPECT_FALSE(b.out.empty());
      std::string expected = a.out;  // lights names its source
      for (size_t at; (at = expected.find("flat." + ext)) != std::string::npos;) expected.replace(at, 4, "tiled");
      EXPECT_EQ(b.out, expected) << ext << " " << command;
    }
  }
}


// Every kind of output onto a full disk: one line with the reason, the old file kept,
// nothing else left (PNG drawing and the folder-less cases above).
TEST(FullDisk, EveryOutputFailsAndKeepsTheOldFile) {
  SmallDisk disk(128 * 1024);
  REQUIRE_SMALL_DISK(disk);
  const std::string camera = quoted(samplePath("camera.png")) + " ";
  const std::vector<std::string> olds{"out.svg", "out.pdf", "out.csv", "small.csv", "map.exr", "map.png", "l.json", "p.png"};
  for (const std::string& name : olds) std::ofstream(disk.path(name)) << "old " << name;
  fs::create_directories(disk.path("rep"));
  std::ofstream(disk.path("rep/results.csv")) << "old report";
  disk.fillUp(8 * 1024);
  // Cairo's PDF surface reports only its status, not the system's reason.
  const std::vector<std::pair<std::string, std::string>> runs{
      {camera + "-n 20000 -o " + quoted(disk.path("out.svg")), "No space left on device"},
      {camera + "-n 20000 -o " + quoted(disk.path("out.pdf")), "out.pdf: error while writing"},
      {camera + "-n 20000 -o " + quoted(disk.path("out.csv")), "No space left on device"},
      {camera + "-n 20 --save-importance " + quoted(disk.path("map.exr")) + " -o " + quoted(disk.path("small.csv")),
       "No space left on device"},
      {camera + "-n 20 --save-importance " + quoted(disk.path("map.png")) + " -o " + quoted(disk.path("small.csv")),
       "No space left on device"},
      {"lights " + camera + "-n 4 -o " + quoted(disk.path("l.json")) + " --preview " + quoted(disk.path("p.png")),
       "No space left on device"},
      {"compare " + camera + "--methods penrose,floyd-steinberg --runs 1 --no-tone-curve -q -o " + quoted(disk.path("rep")),
       "No space left on device"}};
  for (const auto& [args, words] : runs) {
    SCOPED_TRACE(args);
    expectOneLineFailure(runStipple(args), words);
  }
  for (const std::string& name : olds) EXPECT_EQ(readFile(disk.path(name)), "old " + name);
  EXPECT_EQ(readFile(disk.path("rep/results.csv")), "old report");
  std::vector<std::string> expected = olds;
  expected.push_back("rep");
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(disk.files(), expected);
  EXPECT_EQ(std::distance(fs::directory_iterator(disk.path("rep")), fs::directory_iterator()), 1);
}

// The target turns into a folder after the checks, while the temporary is written: the
// final rename fails, the run says so and leaves no temporary.
TEST(Replacing, AFailedFinalRenameLeavesNoTemporary) {
  TempDir dir;
  const std::string target = dir / "big.pdf";
  const RunResult r = runCommand("( '" + std::string(STIPPLE_EXE) + "' " + quoted(samplePath("camera.png")) +
                                 " -q -n 300000 --relax 0 -o " + quoted(target) + " & pid=$!; cd " + quoted(dir.path().string()) +
                                 "; for i in $(seq 3000); do ls -A | grep -q tmp && break; sleep 0.01; done; mkdir big.pdf;"
                                 " wait $pid )");
  EXPECT_NE(r.exitCode, 0) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("big.pdf"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Is a directory"), std::string::npos) << r.err;
  EXPECT_EQ(dir.files(), std::vector<std::string>{"big.pdf"});
  EXPECT_TRUE(fs::is_empty(target));
}

// The working folder `path` until the end of the scope: runStipple with names relative to it.
class WorkingFolder {
 public:
  explicit WorkingFolder(const fs::path& path) : saved_(fs::current_path()) { fs::current_path(path); }
  WorkingFolder(const WorkingFolder&) = delete;
  WorkingFolder& operator=(const WorkingFolder&) = delete;
  ~WorkingFolder() { fs::current_path(saved_); }

 private:
  fs::path saved_;
};

TEST(Numbers, FileNamesThatReadAsNumbersAreNames) {
  TempDir dir;
  writeGrey(dir / "in.png");
  const std::string in = quoted(dir / "in.png") + " -n 20 ";
  {
    // In this process, in the folder: the names are the bare words (a process was 6 starts).
    const WorkingFolder folder(dir.path());
    for (const std::string out : {"inf.svg", "nan.csv", "1e5.svg"}) {
      const RunResult r = runStipple(in + "-o " + out);
      EXPECT_EQ(r.exitCode, 0) << out << ": " << r.err;
      EXPECT_TRUE(fs::exists(dir / out)) << out;
    }
    const RunResult bare = runStipple(in + "--format svg -o nan");
    EXPECT_EQ(bare.err.find("not a finite number"), std::string::npos) << bare.err;
    const RunResult map = runStipple(in + "--save-importance inf.exr -o x.svg");
    EXPECT_EQ(map.exitCode, 0) << map.err;
    EXPECT_TRUE(fs::exists(dir / "inf.exr"));
    fs::copy_file(std::string(STIPPLE_SOURCE_DIR) + "/fuzz/corpus/correction_table_fuzz/8x21.txt", dir / "inf");
    const RunResult lut = runStipple(in + "--lut inf -o y.svg");
    EXPECT_EQ(lut.exitCode, 0) << lut.err;
  }
  // Numeric options still are numbers, and finite ones.
  for (const auto& [args, named] : std::vector<std::pair<std::string, std::string>>{
           {"--dpi nan", "--dpi"}, {"--dpi inf", "--dpi"}, {"--relax-step nan", "--relax-step"},
           {"--gamma nan", "--gamma"}, {"--max-megapixels inf", "--max-megapixels"}, {"-m inf", "--magnitude"}}) {
    const RunResult r = runStipple(in + args + " -o " + quoted(dir / "z.svg"));
    EXPECT_NE(r.exitCode, 0) << args;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(named + ": '"), std::string::npos) << args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "z.svg"));
}

// Pages and margins at the ends of their ranges with --plotter (UBSan found a NaN->int
// conversion in render/plotter_order.cpp): drawn or refused in one line, never a crash.
TEST(Numbers, PlotterAtExtremePagesAndMargins) {
  TempDir dir;
  writeGrey(dir / "in.png");
  const std::string in = quoted(dir / "in.png") + " -n 50 --plotter ";
  for (const std::string args : {"--margin 1e308mm", "--page 1e300x100mm", "--page 100000mx100000m",
                                 "--page 0.001mmx0.001mm", "--page A4 --margin 104.9mm", "--page A4 --margin 105mm",
                                 "--page A4 --margin 0mm", "--width 100000m", "--width 0.001mm", "--margin 99999m"}) {
    SCOPED_TRACE(args);
    const RunResult r = runStipple(in + args + " -o " + quoted(dir / "x.svg"));
    if (r.exitCode == 0) {
      EXPECT_EQ(readFile(dir / "x.svg").find("nan"), std::string::npos);
      EXPECT_EQ(readFile(dir / "x.svg").find("inf"), std::string::npos);
    } else {
      EXPECT_EQ(r.exitCode, 1) << r.err;  // not a signal, not an abort
      EXPECT_EQ(lineCount(r.err), 1) << r.err;
    }
    std::error_code ignored;
    fs::remove(dir / "x.svg", ignored);
  }
}

// A filter that enlarges the map (resize) is held to the pixel limit before the map is made.
TEST(Limits, FiltersAreHeldToThePixelLimit) {
  TempDir dir;
  writeGrey(dir / "in.png", 100, 100);
  const std::string in = quoted(dir / "in.png") + " -n 20 ";
  expectOneLineFailure(runStipple(in + "--filter resize=16 --max-megapixels 1 -o " + quoted(dir / "x.svg")),
                       "filter resize: 1600 x 1600 is 2.56 megapixels, more than the limit of 1 (raise it with --max-megapixels)");
  expectOneLineFailure(runStipple(in + "--filter resize=width:100000 -o " + quoted(dir / "x.svg")), "--max-megapixels");
  EXPECT_EQ(runStipple(in + "--filter resize=16 --max-megapixels 3 -o " + quoted(dir / "x.svg")).exitCode, 0);
  writeGrey(dir / "tall.png", 1, 30000);  // 100000 wide would be 3e9 tall: past INT_MAX
  expectOneLineFailure(runStipple(quoted(dir / "tall.png") + " -n 20 --filter resize=width:100000 -o " +
                                  quoted(dir / "t.svg")),
                       "--max-megapixels");
  EXPECT_EQ(sortedFiles(dir), (std::vector<std::string>{"in.png", "tall.png", "x.svg"}));
}

// A named pipe given as input is read (with a writer) or given up on in one line (without
// one, after the wait), never a hang in OpenImageIO's probe or in open(2).
TEST(NamedPipes, InputAndTableFromAPipeOrAClearFailure) {
  TempDir dir;
  writeGrey(dir / "in.png", 40, 30, 0.3f);
  fs::copy_file(std::string(STIPPLE_SOURCE_DIR) + "/fuzz/corpus/correction_table_fuzz/8x21.txt", dir / "t.txt");
  const std::string pipe = dir / "p", table = dir / "tp";
  ASSERT_EQ(mkfifo(pipe.c_str(), 0600), 0);
  ASSERT_EQ(mkfifo(table.c_str(), 0600), 0);
  const RunResult file = runStipple(quoted(dir / "in.png") + " -n 200 -o -");
  ASSERT_EQ(file.exitCode, 0) << file.err;
  const auto writer = [](const std::string& from, const std::string& to) {
    return "(timeout 30 cat " + quoted(from) + " > " + quoted(to) + " &) ; ";
  };
  const RunResult piped = runCommand(writer(dir / "in.png", pipe) + "'" + STIPPLE_EXE + "' " + quoted(pipe) + " -n 200 -o -");
  EXPECT_EQ(piped.exitCode, 0) << piped.err;
  EXPECT_EQ(piped.out, file.out);
  const RunResult lut = runCommand(writer(dir / "t.txt", table) + "'" + STIPPLE_EXE + "' " + quoted(dir / "in.png") +
                                   " --lut " + quoted(table) + " -n 200 -o -");
  EXPECT_EQ(lut.exitCode, 0) << lut.err;
  EXPECT_EQ(lut.out, runStipple(quoted(dir / "in.png") + " --lut " + quoted(dir / "t.txt") + " -n 200 -o -").out);
  const PipeWait wait(1);  // the default 10 s, shortened: the wait, not its length, is the point
  const auto start = std::chrono::steady_clock::now();
  expectOneLineFailure(runStipple(quoted(pipe) + " -o " + quoted(dir / "x.svg")),
                       "p: named pipe gave no data for 1 s (no writer?)");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
  EXPECT_FALSE(fs::exists(dir / "x.svg"));
}

}  // namespace
}  // namespace stipple::testing
