// A run that cannot get its memory ends like bad input (cli/memory_failure.hpp): one
// line naming the image, exit status 1, no output and no temporary, never an abort.
// The binary runs under an address-space limit (ulimit -v) at several sizes, so that it
// fails at different places: the image module's mapping, OpenImageIO's threads, OpenCV's
// and the standard library's allocations.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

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

std::string limited(int kilobytes, const std::string& args) {
  return "ulimit -v " + std::to_string(kilobytes) + "; " + quoted(STIPPLE_EXE) + " " + args;
}

}  // namespace
}  // namespace stipple
