// libFuzzer: any bytes as an input image, through the reader the command line uses
// (readLinearImage, OpenImageIO's format probe and decoders) with the pixel limit on.
// A file is read or refused with UserError; nothing else (no crash, no other exception),
// and what is read is finite, non-negative and of the size the header promised.
#include <opencv2/core.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "io/image_input.hpp"
#include "util/error.hpp"
#include "util/memory_file.hpp"

namespace {

void check(bool condition) {
  if (!condition) std::abort();
}

void checkImage(const stipple::LinearImage& image) {
  check(image.pixels.size() == image.region.size());
  check(image.pixels.total() <= stipple::pixelLimit());
  double low = 0, high = 0;
  cv::minMaxLoc(image.pixels.reshape(1), &low, &high);
  check(cv::checkRange(image.pixels) && low >= 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace stipple;
  setPixelLimit(4e6);  // as --max-megapixels 4: bombs are refused from the header
  // A file with no name to guess the format from: OpenImageIO's probe tries every reader.
  MemoryFile file;
  file.append(data, size);
  // Odd-sized inputs through a leading crop reduced to grey, as luminance mode reads
  // them; even-sized ones whole. One read a run: OpenImageIO's read_scanlines takes a
  // large scratch buffer a call, and ASan makes each one slow (about 5 runs a second).
  ReadOptions options;
  if (size % 2) {
    options.luminanceWeights = std::array<float, 3>{0.2126f, 0.7152f, 0.0722f};
    options.region = [](cv::Size shown, bool) {
      return cv::Rect(shown.width / 4, shown.height / 4, std::max(1, shown.width / 2), std::max(1, shown.height / 2));
    };
  }
  try {
    checkImage(readLinearImage(file.path(), options));
  } catch (const UserError&) {
  }
  return 0;
}
