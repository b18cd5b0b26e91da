#pragma once
// OpenEXR 3.1 allocates and clears whatever size a header attribute claims before it
// finds the file too short: a 1 KB file took 2 GB and 15 s (found by fuzz/image_input_fuzz).
// The header is walked first, as the OpenEXR file layout describes it (attributes of
// name, type, size and value, each header ended by an empty name), and an attribute
// larger than the rest of the file is refused.
#include <string>

namespace stipple {

// Throws UserError naming `path` when `file` starts as an OpenEXR file and one of its
// header attributes claims more bytes than follow it. Other files pass untouched.
void checkExrHeaderSizes(const std::string& file, const std::string& path);

}  // namespace stipple
