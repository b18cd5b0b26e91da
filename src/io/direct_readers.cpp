#include "io/direct_readers.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <cstring>
#include <memory>

#include "io/integer_rows.hpp"

namespace stipple {

namespace {

enum class DirectFormat { None, Png, Jpeg };

// A regular file's format by its first bytes.
DirectFormat directFormatOf(const std::string& path) {
  struct stat s {};
  if (stat(path.c_str(), &s) != 0 || !S_ISREG(s.st_mode) || s.st_size < 8) return DirectFormat::None;
  unsigned char head[8] = {};
  {
    const std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!file || std::fread(head, 1, sizeof head, file.get()) != sizeof head) return DirectFormat::None;
  }
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (std::memcmp(head, kPng, sizeof kPng) == 0) return DirectFormat::Png;
  if (head[0] == 0xff && head[1] == 0xd8 && head[2] == 0xff) return DirectFormat::Jpeg;
  return DirectFormat::None;
}

}  // namespace

std::optional<LinearImage> readDirectly(const std::string& path, const ReadOptions& options, double pixelLimit) {
  switch (directFormatOf(path)) {
    case DirectFormat::Png: return readPngDirectly(path, options, pixelLimit);
    case DirectFormat::Jpeg: return readJpegDirectly(path, options, pixelLimit);
    case DirectFormat::None: break;
  }
  return std::nullopt;
}

std::optional<cv::Size> readSizeDirectly(const std::string& path, double pixelLimit) {
  switch (directFormatOf(path)) {
    case DirectFormat::Png: return readPngSizeDirectly(path, pixelLimit);
    case DirectFormat::Jpeg: return readJpegSizeDirectly(path, pixelLimit);
    case DirectFormat::None: break;
  }
  return std::nullopt;
}

}  // namespace stipple
