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
