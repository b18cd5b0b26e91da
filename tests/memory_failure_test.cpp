// A run that cannot get its memory ends like bad input (cli/memory_failure.hpp): one
// line naming the image, exit status 1, no output and no temporary, never an abort.
// The binary runs under an address-space limit (ulimit -v) at several sizes, so that it
// fails at different places: the image module's mapping, OpenImageIO's threads, OpenCV's
// and the standard library's allocations.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <algorithm>
#include <filesystem>
#include <new>
#include <system_error>

#include "cli/memory_failure.hpp"
#include "core/user_error.hpp"
#include "large_tiff.hpp"
#include "test_support.hpp"

namespace stipple {
namespace {

using testing::quoted;
using testing::RunResult;
using testing::TempDir;

TEST(MemoryFailure, KnowsTheFailuresThatMeanNoMemory) {
  EXPECT_TRUE(isOutOfMemory(std::bad_alloc()));
  EXPECT_TRUE(isOutOfMemory(std::bad_array_new_length()));
  EXPECT_TRUE(isOutOfMemory(cv::Exception(cv::Error::StsNoMem, "Failed to allocate 8 bytes", "f", "alloc.cpp", 1)));
  EXPECT_FALSE(isOutOfMemory(cv::Exception(cv::Error::StsBadArg, "bad", "f", "x.cpp", 1)));
  EXPECT_TRUE(isOutOfMemory(std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again))));
  EXPECT_FALSE(isOutOfMemory(std::system_error(std::make_error_code(std::errc::invalid_argument))));
  EXPECT_TRUE(isOutOfMemory(UserError("cannot load the image module stipple_oiio.so (libicudata.so.72: failed to map "
                                      "segment from shared object; looked in /x/stipple_oiio.so): reinstall stipple")));
  EXPECT_FALSE(isOutOfMemory(UserError("cannot load the image module stipple_oiio.so (not found; looked in "
                                       "/x/stipple_oiio.so): reinstall stipple")));
  EXPECT_FALSE(isOutOfMemory(UserError("photo.png: not a PNG file")));
  EXPECT_FALSE(isOutOfMemory(std::runtime_error("std::bad_alloc")));  // the type, not the text
}

TEST(MemoryFailure, LineNamesTheImageItsSizeAndWhatToTry) {
  TempDir dir;
  const std::string image = dir / "photo.png";
  testing::writeImage(image, 1500, 1000, 1, std::vector<float>(1500 * 1000, 0.5f));
  EXPECT_EQ(outOfMemoryLine(image, MemoryAdvice::WholeImage),
            image + ": not enough memory for its 1500 x 1000 importance map (6 MB a map of floats): try "
                    "--band-rows 256 (streamed in bands) or a smaller -n");
  EXPECT_EQ(*memoryFailureLine(std::bad_alloc(), image, MemoryAdvice::Streamed),
            image + ": not enough memory for its 1500 x 1000 importance map (6 MB a map of floats): try a smaller "
                    "--band-rows or -n");
  EXPECT_FALSE(memoryFailureLine(std::runtime_error("other"), image, MemoryAdvice::Batch));
  // No header to read: the line without the size.
  EXPECT_EQ(outOfMemoryLine(dir / "gone.png", MemoryAdvice::Compare),
            dir / "gone.png" + ": not enough memory: try a smaller image (--filter resize=...) or fewer methods");
}

// `command` (after `ulimit -v KB;`) failed as bad input does: exit 1, one line on
// stderr naming `image` and the lack of memory, and nothing in `dir` but `inputs`.
void expectCleanFailure(const RunResult& r, const std::string& image, const TempDir& dir,
                        std::vector<std::string> inputs, const std::string& what) {
  EXPECT_EQ(r.exitCode, 1) << what << ": " << r.err;
  EXPECT_EQ(testing::lineCount(r.err), 1) << what << ": " << r.err;
  EXPECT_EQ(r.err.rfind("stipple: " + image + ": not enough memory", 0), 0u) << what << ": " << r.err;
  std::vector<std::string> left = dir.files();
  std::sort(left.begin(), left.end());
  std::sort(inputs.begin(), inputs.end());
  EXPECT_EQ(left, inputs) << what << ": an output or a temporary is left";
}

// OpenBLAS, where it is the system's BLAS (OpenCV links LAPACK), maps large buffers and
// starts threads as it loads, before main, and exits 130 if it cannot: its threads are
// left off, as they are not what these tests are about.
std::string limited(int kilobytes, const std::string& args) {
  return "ulimit -v " + std::to_string(kilobytes) + "; OPENBLAS_NUM_THREADS=1 " + quoted(STIPPLE_EXE) + " " + args;
}

// The smallest limit (in steps of 5 MB) under which the binary starts at all: its
// libraries alone need about 50 MB on the 2-core VM, more where OpenBLAS is the BLAS.
// The in-memory limits below are set above it, since a run that cannot start has no
// line to print (the dynamic loader's error is the system's).
int startingKb() {
  static const int kilobytes = [] {
    for (int limit = 20000; limit < 300000; limit += 5000)
      if (testing::runCommand(limited(limit, "--version")).exitCode == 0) return limit;
    return 300000;
  }();
  return kilobytes;
}

// A 4000 x 3000 grey ramp (48 MB a float map): the binary alone maps about 50 MB.
std::string writeRamp(const TempDir& dir, const std::string& name, int width = 4000, int height = 3000) {
  std::vector<float> pixels(static_cast<size_t>(width) * height);
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<float>(i % width) / static_cast<float>(width);
  const std::string path = dir / name;
  testing::writeImage(path, width, height, 1, pixels);
  return path;
}

// 10, 25 and 40 MB above where the binary starts, the in-memory run fails at different
// allocations (OpenCV's, the standard library's; bisected on the 2-core VM, where it
// starts under 50 MB, it fails under 110 MB and succeeds under 115 MB); as CSV and PDF.
TEST(MemoryFailure, InMemoryRunFailsInOneLineUnderEveryLimit) {
  TempDir dir;
  const std::string image = writeRamp(dir, "ramp.png");
  for (const int limit : {startingKb() + 10000, startingKb() + 25000, startingKb() + 40000})
    for (const std::string output : {"out.csv", "out.pdf"}) {
      const auto r = testing::runCommand(limited(limit, quoted(image) + " -n 20000 --relax 0 -o " + quoted(dir / output)));
      expectCleanFailure(r, image, dir, {"ramp.png"}, std::to_string(limit) + " KB, " + output);
      EXPECT_NE(r.err.find("4000 x 3000 importance map (48 MB a map of floats): try --band-rows 256"), std::string::npos)
          << r.err;
    }
}

// The image module's ~200 libraries need about 400 MB of address space, and one of them
// starts a thread as it loads: under 300 MB it could not be mapped ("reinstall stipple"),
// under 400 MB that thread's failure was std::terminate. Both are now one line.
TEST(MemoryFailure, AnImageModuleThatDoesNotFitIsOneLine) {
  TempDir dir;
  const std::string image = dir / "small.tif";
  testing::writeLargeTiff(image, 600, 400);
  for (const int limit : {300000, 400000}) {
    const auto r = testing::runCommand(limited(limit, quoted(image) + " -n 2000 --relax 0 -o " + quoted(dir / "a.svg")));
    expectCleanFailure(r, image, dir, {"small.tif"}, std::to_string(limit) + " KB");
  }
  // Streamed, the module reads every band: the same line, with the streamed run's advice.
  const auto streamed = testing::runCommand(
      limited(400000, quoted(image) + " -n 2000 --relax 0 --band-rows 64 -o " + quoted(dir / "a.svg")));
  expectCleanFailure(streamed, image, dir, {"small.tif"}, "streamed");
}

// A streamed run whose band does not fit (one band of the whole image, after the module
// is loaded), and compare on an image too large: one line each, nothing written.
TEST(MemoryFailure, StreamedAndCompareRunsFailInOneLine) {
  TempDir dir;
  const std::string image = writeRamp(dir, "ramp.png");
  const auto streamed = testing::runCommand(
      limited(500000, quoted(image) + " -n 20000 --relax 0 --band-rows 100000 -o " + quoted(dir / "a.svg")));
  expectCleanFailure(streamed, image, dir, {"ramp.png"}, "streamed");
  EXPECT_NE(streamed.err.find("try a smaller --band-rows"), std::string::npos) << streamed.err;
  const auto compare = testing::runCommand(limited(startingKb() + 40000, "compare -q " + quoted(image) + " -o " + quoted(dir / "report")));
  expectCleanFailure(compare, image, dir, {"ramp.png"}, "compare");
}

// In a batch the image that does not fit is named, the others are written.
TEST(MemoryFailure, BatchNamesTheImageThatFailed) {
  TempDir dir;
  const std::string large = writeRamp(dir, "large.png"), small = writeRamp(dir, "small.png", 300, 200);
  const auto r = testing::runCommand(limited(startingKb() + 40000, quoted(large) + " " + quoted(small) + " -n 2000 --relax 0 -j 1 -o " +
                                                        quoted(dir / "out/") + " --format csv"));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.err, "stipple: " + large + ": not enough memory for its 4000 x 3000 importance map (48 MB a map of "
                   "floats): try fewer images at once (-j 1), or this one alone with --band-rows 256\n"
                   "stipple: 1 written, 0 skipped, 1 failed\n");
  std::vector<std::string> written;
  for (const auto& e : std::filesystem::directory_iterator(dir / "out")) written.push_back(e.path().filename());
  EXPECT_EQ(written, std::vector<std::string>{"small.csv"});
}

// A thread the system cannot create (a 3 GB stack under a 2.5 GB address space: every
// pthread_create fails) is left out: the run goes on with the threads it has, and its
// output is the unlimited run's. (It was "stipple: Resource temporarily unavailable".)
TEST(MemoryFailure, ThreadsTheSystemCannotCreateAreLeftOut) {
  TempDir dir;
  const std::string run = quoted(testing::samplePath("camera.png")) + " -n 5000 --relax 2 -j 4 -o ";
  const auto r = testing::runCommand("ulimit -s 3000000; " + limited(2500000, run + quoted(dir / "a.csv")));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_EQ(testing::runStipple(run + quoted(dir / "b.csv")).exitCode, 0);
  EXPECT_EQ(testing::readFile(dir / "a.csv"), testing::readFile(dir / "b.csv"));
}

}  // namespace
}  // namespace stipple
