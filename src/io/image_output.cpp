#include "io/image_output.hpp"

#include <OpenImageIO/filesystem.h>

#include <vector>

#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace stipple {

void writeImageFile(const std::string& path, const std::string& format, const OIIO::ImageSpec& spec,
                    OIIO::TypeDesc type, const void* pixels) {
  auto out = OIIO::ImageOutput::create(format.empty() ? path : format);
  if (!out) throw UserError(path + ": cannot write an image of this type");
  const auto failed = [&](const OIIO::ImageOutput& o) {
    return UserError(path + ": cannot write (" + firstLine(o.geterror()) + ")");
  };
  if (!out->supports("ioproxy")) {  // straight to the temporary: the writer's own checks only
    AtomicFile file(path);
    if (!out->open(file.temporaryPath().string(), spec) || !out->write_image(type, pixels) || !out->close())
      throw UserError(file.userMessage(failed(*out).what()));
    return file.commit();
  }
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  if (!out->set_ioproxy(&memory) || !out->open(path, spec) || !out->write_image(type, pixels) || !out->close())
    throw failed(*out);
  writeFileAtomically(path, {reinterpret_cast<const char*>(encoded.data()), encoded.size()});
}

}  // namespace stipple
