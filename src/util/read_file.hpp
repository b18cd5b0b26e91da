#pragma once
// Small text inputs (tables, kernels, glyph SVGs, presets) read whole, with a cap:
// `--lut /dev/zero` read until memory ran out.
#include <cstddef>
#include <string>

namespace stipple {

inline constexpr size_t kMaxTextFileBytes = 64u << 20;  // 64 MiB

// The bytes of a regular file (or a named pipe) of at most `maxBytes`. Throws UserError
// naming `path` and `what` it should be: a folder, a device, a larger file, or the reason
// it cannot be read.
std::string readSmallFile(const std::string& path, const std::string& what, size_t maxBytes = kMaxTextFileBytes);

}  // namespace stipple
