#include "io/image_input_exr_guard.hpp"

#include <cstdint>
#include <fstream>

#include "util/error.hpp"

namespace stipple {

namespace {

// A null-terminated name of at most 255 characters; false at the end of the file.
bool readName(std::istream& in, std::string& name) {
  name.clear();
  for (char c; in.get(c);) {
    if (c == '\0') return true;
    if (name.size() == 255) return false;
    name += c;
  }
  return false;
}

}  // namespace

void checkExrHeaderSizes(const std::string& file, const std::string& path) {
  std::ifstream in(file, std::ios::binary);
  unsigned char start[8] = {};
  if (!in.read(reinterpret_cast<char*>(start), 8) || start[0] != 0x76 || start[1] != 0x2f || start[2] != 0x31 ||
      start[3] != 0x01)
    return;  // not OpenEXR, or too short for OpenEXR to get far
  const bool multipart = (start[5] & 0x10) != 0;  // version flags, bit 12
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(8);
  std::string name, type;
  for (bool headerEmpty = true;;) {
    if (!readName(in, name)) return;  // truncated: OpenEXR says so itself
    if (name.empty()) {               // the end of a header (of the list, when multipart)
      if (!multipart || headerEmpty) return;
      headerEmpty = true;
      continue;
    }
    headerEmpty = false;
    unsigned char bytes[4] = {};
    if (!readName(in, type) || !in.read(reinterpret_cast<char*>(bytes), 4)) return;
    const int32_t claimed = static_cast<int32_t>(bytes[0] | bytes[1] << 8 | bytes[2] << 16 | uint32_t{bytes[3]} << 24);
    const std::streamoff left = size - in.tellg();
    if (claimed < 0 || claimed > left)
      throw UserError(path + ": damaged OpenEXR header: attribute '" + printable(name) + "' claims " +
                      std::to_string(claimed) + " bytes, " + std::to_string(left) + " are left in the file");
    in.seekg(claimed, std::ios::cur);
  }
}

}  // namespace stipple
