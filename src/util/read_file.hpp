#pragma once
// Small text inputs (tables, kernels, glyph SVGs, presets) read whole, with a cap:
// `--lut /dev/zero` read until memory ran out. Named pipes are read with a bound on
// the wait: one with no writer used to block in open(2) for ever.
#include <cstddef>
#include <functional>
#include <string>

namespace stipple {

inline constexpr size_t kMaxTextFileBytes = 64u << 20;  // 64 MiB

// The bytes of a regular file (or a named pipe) of at most `maxBytes`. Throws UserError
// naming `path` and `what` it should be: a folder, a device, a larger file, or the reason
// it cannot be read.
std::string readSmallFile(const std::string& path, const std::string& what, size_t maxBytes = kMaxTextFileBytes);

// How long a named pipe may stay silent: for its first bytes (a writer to appear) and
// between any two reads.
inline constexpr double kDefaultPipeWaitSeconds = 10;
void setPipeWaitSeconds(double seconds);
double pipeWaitSeconds();

// All the bytes of the named pipe `path`, handed to `consume` as they come. Throws
// UserError naming `path` and `what` when nothing comes for pipeWaitSeconds(), when more
// than `maxBytes` come (`tooLarge` is the message), or when reading fails.
void readNamedPipe(const std::string& path, const std::string& what, size_t maxBytes, const std::string& tooLarge,
                   const std::function<void(const char*, size_t)>& consume);

}  // namespace stipple
