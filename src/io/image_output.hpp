#pragma once
// Image files out through OpenImageIO (the module of io/image_codec.hpp), checked to the
// last byte: the file is encoded in memory and written by writeFileAtomically, which
// checks every write and the close. OpenImageIO 2.4's PNG writer ignores a full disk
// and reports success.
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace stipple {

enum class SampleType { UInt8, UInt16, Float };

// Pixels to write, described without OpenImageIO's types: rows top first, channels
// interleaved, no padding.
struct ImageToWrite {
  int width = 0, height = 0, channels = 0;
  SampleType stored = SampleType::UInt8;  // in the file
  SampleType given = SampleType::UInt8;   // in `pixels` (converted to `stored`)
  const void* pixels = nullptr;
  std::vector<std::string> channelNames;  // empty: the format's defaults
  // OpenImageIO attributes, e.g. {"png:compressionLevel", 2}, {"oiio:ColorSpace", "sRGB"}.
  std::vector<std::pair<std::string, int>> intAttributes;
  std::vector<std::pair<std::string, std::string>> stringAttributes;
};

// Writes `image` to `path` in `format` (an OpenImageIO format name, or "" for the one
// the extension names), atomically. Throws UserError naming `path` and the reason.
void writeImageFile(const std::string& path, const std::string& format, const ImageToWrite& image);

// A drawing's PNG written a band of rows at a time (libpng), so that a streamed run
// never holds the picture: 8-bit sRGB, grey or RGB, tagged sRGB. Written to a
// temporary beside `path`; every write, the flush and the close are checked, and the
// file appears on finish() (in the open OutputGroup, if any). Destroyed unfinished,
// it leaves nothing. Throws UserError naming `path`.
class SrgbPngWriter {
 public:
  SrgbPngWriter(const std::string& path, int width, int height, int channels, int zlibLevel);
  ~SrgbPngWriter();
  SrgbPngWriter(const SrgbPngWriter&) = delete;
  SrgbPngWriter& operator=(const SrgbPngWriter&) = delete;
  // `count` rows, top first, width * channels bytes each, no padding.
  void writeRows(const unsigned char* rows, int count);
  // After the last row: the end of the file, then it appears.
  void finish();

  struct Png;  // libpng's state (image_output.cpp)

 private:
  std::unique_ptr<Png> png_;
};

// A drawing's PNG: 8-bit sRGB pixels (grey or RGB, rows top first, no padding),
// tagged sRGB, at the zlib level that suits stipples, through SrgbPngWriter (the
// streamed run's writer: the same pixels are the same bytes).
void writeSrgbPng(const std::string& path, int width, int height, int channels, const unsigned char* pixels,
                  int zlibLevel);

}  // namespace stipple
