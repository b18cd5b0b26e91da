// What a run of the binary loads: the dynamic loader's own list (LD_DEBUG=files), so
// that a command which reads no image pays for no image library (io/image_codec.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "test_support.hpp"

namespace stipple::testing {
namespace {

// Every object the loader initialised in `args`' run (LD_DEBUG "calling init: PATH"
// lines, dlopen()ed ones included), by file name; `r` gets the run.
std::set<std::string> loadedBy(const std::string& executable, const std::string& args, RunResult& r) {
  TempDir trace;
  r = runCommand("LD_DEBUG=files LD_DEBUG_OUTPUT=" + quoted(trace / "ld") + " " + quoted(executable) + " " + args);
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(trace.path())) {  // one file a process: ld.PID
    std::istringstream lines(readFile(entry.path().string()));
    for (std::string line; std::getline(lines, line);) {
      const size_t at = line.find("calling init: ");
      if (at != std::string::npos) names.insert(fs::path(line.substr(at + 14)).filename().string());
    }
  }
  return names;
}

std::set<std::string> loadedBy(const std::string& args, RunResult& r) { return loadedBy(STIPPLE_EXE, args, r); }

// Libraries no command needs until it reads or writes an image; prefixes of file names.
// (libpng and libjpeg, without dependencies of their own, are the binary's: it reads PNG
// and JPEG itself, io/direct_readers.hpp; Cairo loads libpng anyway.)
const char* const kImageOnly[] = {"libOpenImageIO", "stipple_oiio", "libgdal", "libgst", "libavcodec", "libavformat",
                                  "libavutil", "libswscale", "libhdf5", "libpoppler", "libopencv_videoio",
                                  "libopencv_imgcodecs", "libOpenEXR", "libtiff", "libheif", "libraw"};

std::string listed(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += n + " ";
  return out;
}

void expectNoImageLibraries(const std::string& args) {
  RunResult r;
  const std::set<std::string> loaded = loadedBy(args, r);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // The run was traced: the C library is always initialised.
  ASSERT_TRUE(std::any_of(loaded.begin(), loaded.end(), [](const std::string& n) { return n.rfind("libc.so", 0) == 0; }))
      << listed(loaded);
  for (const std::string& name : loaded)
    for (const char* prefix : kImageOnly) EXPECT_NE(name.rfind(prefix, 0), 0u) << "stipple " << args << " loads " << name;
  // Before the module: 264 objects. OpenCV's four modules, Cairo, lcms2, fontconfig
  // and their closures are about 60; a new dependency that brings a large closure fails here.
  EXPECT_LT(loaded.size(), 100u) << listed(loaded);
}

TEST(LoadedLibraries, VersionLoadsNoImageLibrary) { expectNoImageLibraries("--version"); }

TEST(LoadedLibraries, HelpLoadsNoImageLibrary) { expectNoImageLibraries("--help"); }

TEST(LoadedLibraries, ListLoadsNoImageLibrary) { expectNoImageLibraries("list"); }

bool anyStartsWith(const std::set<std::string>& names, const std::string& prefix) {
  return std::any_of(names.begin(), names.end(), [&](const std::string& n) { return n.rfind(prefix, 0) == 0; });
}

// A PNG is read without the module; other formats (TIFF here) open it. (JPEGs too are
// read without it, DirectJpeg.*, unless they carry Exif, as OpenImageIO's own writer's do.)
TEST(LoadedLibraries, PngRunOpensNoModuleOtherFormatsDo) {
  TempDir dir;
  writeImage(dir / "in.tif", 40, 30, 1, std::vector<float>(40 * 30, 0.4f));
  {
    RunResult r;
    const std::set<std::string> loaded =
        loadedBy(quoted(samplePath("camera.png")) + " -n 100 -o " + quoted(dir / "points.csv"), r);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(loaded.count("stipple_oiio.so"), 0u) << listed(loaded);
    EXPECT_FALSE(anyStartsWith(loaded, "libOpenImageIO")) << listed(loaded);
    EXPECT_LT(loaded.size(), 100u) << listed(loaded);
  }
  RunResult r;
  const std::set<std::string> loaded = loadedBy(quoted(dir / "in.tif") + " -n 100 -o " + quoted(dir / "points.csv"), r);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(loaded.count("stipple_oiio.so"), 1u) << listed(loaded);
  EXPECT_TRUE(anyStartsWith(loaded, "libOpenImageIO.so")) << listed(loaded);
}

// A folder of PNGs and JPEGs is listed and read without the module: the binary knows
// their extensions (it reads them itself); another extension asks OpenImageIO.
TEST(LoadedLibraries, FolderOfPngsAndJpegsOpensNoModule) {
  TempDir dir;
  const fs::path in = dir / "in", out = dir / "out", out2 = dir / "out2";
  fs::create_directories(in);
  fs::copy_file(samplePath("camera.png"), in / "a.png");
  fs::copy_file(samplePath("camera.png"), in / "b.PNG");
  RunResult r;
  const std::set<std::string> loaded =
      loadedBy(quoted(in) + " -n 100 --relax 0 --format csv -o " + quoted(out.string() + "/"), r);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "a.csv") && fs::exists(out / "b.csv")) << r.err;
  EXPECT_EQ(loaded.count("stipple_oiio.so"), 0u) << listed(loaded);
  EXPECT_FALSE(anyStartsWith(loaded, "libOpenImageIO")) << listed(loaded);
  std::ofstream(in / "notes.txt") << "not an image\n";
  const std::set<std::string> asked =
      loadedBy(quoted(in) + " -n 100 --relax 0 --format csv -o " + quoted(out2.string() + "/"), r);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_FALSE(fs::exists(out2 / "notes.csv"));
  EXPECT_EQ(asked.count("stipple_oiio.so"), 1u) << listed(asked);
}

// The binary alone, without the module beside it: one line naming the module, no output.
TEST(LoadedLibraries, MissingModuleIsAOneLineError) {
  if (fs::exists(fs::path(STIPPLE_MODULE_DIR) / "stipple_oiio.so")) GTEST_SKIP() << "an installed module would be found";
  TempDir dir, input;
  fs::copy_file(STIPPLE_EXE, dir / "stipple");
  writeImage(input / "in.tif", 40, 30, 1, std::vector<float>(40 * 30, 0.4f));
  const RunResult r =
      runCommand(quoted(dir / "stipple") + " " + quoted(input / "in.tif") + " -o " + quoted(dir / "out.svg"));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("stipple_oiio.so"), std::string::npos) << r.err;
  EXPECT_EQ(dir.files(), std::vector<std::string>{"stipple"});
  // Commands that read no image, or a PNG, still work.
  EXPECT_EQ(runCommand(quoted(dir / "stipple") + " --version").exitCode, 0);
  EXPECT_EQ(runCommand(quoted(dir / "stipple") + " " + quoted(samplePath("camera.png")) + " -n 50 -o " +
                       quoted(input / "out.csv")).exitCode, 0);
}

}  // namespace
}  // namespace stipple::testing
