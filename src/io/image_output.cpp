#include "io/image_output.hpp"

#include <vector>

#include "io/image_codec.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace stipple {

void writeImageFile(const std::string& path, const std::string& format, const ImageToWrite& image) {
  const ImageCodec& codec = imageCodec();
  std::vector<unsigned char> encoded;
  if (!codec.encode(path, format, image, encoded)) {  // straight to the temporary: the writer's own checks only
    AtomicFile file(path);
    try {
      codec.writeTo(file.temporaryPath().string(), path, format, image);
    } catch (const UserError& e) {
      throw UserError(file.userMessage(e.what()));
    }
    return file.commit();
  }
  writeFileAtomically(path, {reinterpret_cast<const char*>(encoded.data()), encoded.size()});
}

}  // namespace stipple

namespace stipple {

// Through OpenImageIO rather than cairo_surface_write_to_png, for the zlib
// level and grey files: stipples are noise to a compressor, and level 2 wrote
// the camera gallery image 20% smaller than Cairo's writer and in less time
// (levels 4 and 6 were larger still, measured 2026-12). The level is --png-level.
void writeSrgbPng(const std::string& path, int width, int height, int channels, const unsigned char* pixels,
                  int zlibLevel) {
  ImageToWrite image;
  image.width = width, image.height = height, image.channels = channels, image.pixels = pixels;
  image.intAttributes = {{"png:compressionLevel", zlibLevel}};
  image.stringAttributes = {{"oiio:ColorSpace", "sRGB"}};
  writeImageFile(path, "png", image);
}

}  // namespace stipple
