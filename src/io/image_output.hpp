#pragma once
// Image files out through OpenImageIO, checked to the last byte: the file is encoded
// in memory (an IOProxy) and written by writeFileAtomically, which checks every write
// and the close. OpenImageIO 2.4's PNG writer ignores a full disk and reports success.
#include <OpenImageIO/imageio.h>

#include <string>

namespace stipple {

// Writes `pixels` (of `type`, laid out as `spec` says) to `path` in `format`
// (an OpenImageIO format name, or "" for the one the extension names), atomically.
// Throws UserError naming `path` and the reason.
void writeImageFile(const std::string& path, const std::string& format, const OIIO::ImageSpec& spec,
                    OIIO::TypeDesc type, const void* pixels);

}  // namespace stipple
