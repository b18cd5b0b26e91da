#pragma once
// Image files in, linear light out (OpenImageIO): every format OpenImageIO reads;
// grey, grey+alpha, RGB, RGBA, palette (expanded by OpenImageIO).
//
// Decoding rules (docs/filters.md, "Input"):
// - 8/16-bit files: sRGB transfer decoded, unless the file declares linear data
//   ("oiio:ColorSpace" linear, scene_linear, lin_srgb, ...; any case) or a plain
//   gamma ("Gamma2.2" with "oiio:Gamma", as OpenImageIO reports a PNG gAMA chunk).
// - float/half files: taken as linear; NaN -> 0, +Inf -> the largest finite colour
//   value of the image, negative and -Inf -> 0, all kinds reported in one line
//   (count and first location of each).
// - alpha: composited over white in linear light (transparent = paper, no dots).
//   Channels past RGB other than alpha (Z, ...) are not read.
// - the "Orientation" attribute (EXIF 1-8) is applied while reading, so row 0 is
//   the top as seen, without a rotated copy.
#include <opencv2/core.hpp>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "util/pixel_limit.hpp"  // the limit readLinearImage checks
#include "util/srgb.hpp"         // the curve the decoding applies

namespace stipple {

// What the numbers of an 8/16-bit file encode. Auto: what the file declares
// (oiio:ColorSpace), sRGB when it declares nothing. The others overrule the file, for
// files that cannot say (OpenImageIO 2.4 reports no colour space for TIFF).
struct InputTransfer {
  enum class Kind { Auto, Srgb, Linear, Gamma } kind = Kind::Auto;
  float gamma = 0;  // Kind::Gamma: linear = encoded^gamma
};

// "auto", "srgb", "linear", or a gamma such as "2.2". Throws UserError.
InputTransfer parseInputTransfer(const std::string& text);

struct ReadOptions {
  InputTransfer transfer;  // integer files only: float files are linear light
  // Set: reduce colour to one channel with these weights while reading, so that
  // no full-size colour copy is ever made (luminance mode without tone mapping).
  std::optional<std::array<float, 3>> luminanceWeights;
  // Set: only this rectangle of the picture as displayed (given its displayed size and
  // whether the file stores floats; may throw UserError) is read, repaired, reported
  // and stored: a leading crop without a full-size buffer.
  std::function<cv::Rect(cv::Size, bool floatingPoint)> region;
};

struct LinearImage {
  cv::Mat pixels;               // CV_32FC1 (grey or reduced) or CV_32FC3 (RGB), linear light, top row first
  cv::Size displayedSize;       // of the whole picture, orientation applied
  cv::Rect region;              // what `pixels` holds of it (all of it unless ReadOptions::region)
  bool floatingPoint = false;   // the file stores floats (taken as linear, maybe HDR)
  int bitsPerSample = 0;        // as stored: 8, 16, 32 (half: 16)
  std::string colorSpace;       // as the file declares it ("sRGB", "Linear", ...)
  std::string decoding;         // what was done: "sRGB", "linear", "gamma 2.2"
  int orientation = 1;          // EXIF orientation found in the file (already applied)
  double peak = 0;              // largest linear value after repair (> 1: high dynamic range)
  std::vector<std::string> warnings;  // bad float values found and how they were replaced (one line)
};

// Throws UserError naming the file when it is missing, not a regular file or named pipe,
// larger than pixelLimit(), or not a readable image. A named pipe is read into memory
// first (at most 16 bytes a pixel of the limit, waiting at most pipeWaitSeconds()).
LinearImage readLinearImage(const std::string& path, const ReadOptions& options = {});

// The picture's size as displayed (orientation applied), from its header alone: no pixel
// is decoded, no pixel buffer made (what a message about a run that ran out of memory
// can still afford). PNG and JPEG by the binary's own readers where they take the file
// (without the module, which may be what did not fit), the rest by OpenImageIO
// (ImageInput::open and its spec). Throws UserError naming the file, as readLinearImage
// would for its header; a named pipe is not read (its bytes are the run's, once).
cv::Size readDisplayedSize(const std::string& path);

// One picture read a band of whole rows at a time, for pictures larger than memory
// (pipeline/streamed_job.hpp). Each band is decoded as readLinearImage decodes the
// picture, except that a float file's +Inf becomes the largest finite value of the band.
class ImageBands {
 public:
  // What the reader asked of a scanline file's decoder so far: the rows it decoded and
  // the times it went back above the last row decoded (a file without random access,
  // PNG or JPEG, then decodes again from its first row; those rows are counted too), and
  // the rows it keeps now.
  struct Decoding {
    long long rows = 0;
    int restarts = 0;
    int keptRows = 0;
  };
  virtual ~ImageBands() = default;
  virtual cv::Size size() const = 0;  // of the picture as displayed
  // Rows [y0, y1) of the displayed picture, every column (region = those rows), in
  // pixels of their own: never shared with the reader nor with another band.
  virtual LinearImage rows(int y0, int y1) = 0;
  virtual Decoding decoding() const = 0;
};

// Opens `path` (a regular file; options.region unset) for bands of at most `bandRows`
// rows: pixelLimit() holds for a band, not for the picture. Throws UserError naming the file.
// A scanline file shown with its rows in file order (orientation 1 or 2) keeps its
// decoder where it stopped and the last rows it decoded, as the file stores them (width x
// channels x bytes a sample each): `bandRows` of them, or as many as the tallest read
// asked for, so that bands that overlap, read top to bottom, decode each row once (a read
// taller than any before that starts above the rows kept decodes the file again from its
// first row). Tiled files are read where their tiles are; files turned or flipped upside
// down are read as readLinearImage reads a region, every band.
std::unique_ptr<ImageBands> openImageBands(const std::string& path, const ReadOptions& options, int bandRows);

// The file extensions (".png", lower case) the installed OpenImageIO reads: opens the
// image module (io/image_codec.hpp) on the first call.
const std::set<std::string>& readableImageExtensions();

// The OpenImageIO version the module was built against ("2.4.7"), without opening it.
const char* openImageIoBuiltVersion();


// Rotates/flips `pixels` from file order to display order for EXIF orientation 1-8.
cv::Mat orientedForDisplay(const cv::Mat& pixels, int orientation);

}  // namespace stipple
