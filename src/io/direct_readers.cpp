#include "io/direct_readers.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <cstring>
#include <memory>

#include "io/integer_rows.hpp"

namespace stipple {

std::optional<LinearImage> readDirectly(const std::string& path, const ReadOptions& options, double pixelLimit) {
  struct stat s {};
  if (stat(path.c_str(), &s) != 0 || !S_ISREG(s.st_mode) || s.st_size < 8) return std::nullopt;
  unsigned char head[8] = {};
  {
    const std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!file || std::fread(head, 1, sizeof head, file.get()) != sizeof head) return std::nullopt;
  }
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (std::memcmp(head, kPng, sizeof kPng) == 0) return readPngDirectly(path, options, pixelLimit);
  if (head[0] == 0xff && head[1] == 0xd8 && head[2] == 0xff) return readJpegDirectly(path, options, pixelLimit);
  return std::nullopt;
}

}  // namespace stipple
