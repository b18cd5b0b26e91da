#pragma once
#include <stdexcept>
#include <string>

namespace stipple {

// A problem with what the user gave (a file, an option, an image): reported as
// one line on stderr and a non-zero exit, never as a crash.
struct UserError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A library's message cut to its first line (OpenCV's and libpng's run over several),
// so that errors stay one line.
inline std::string firstLine(const std::string& message) { return message.substr(0, message.find('\n')); }

}  // namespace stipple
