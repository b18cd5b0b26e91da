#pragma once
#include <stdexcept>

namespace stipple {

// A problem with what the user gave (a file, an option, an image): reported as
// one line on stderr and a non-zero exit, never as a crash. In the core, for what
// the core parses itself (a correction table's text); util/error.hpp has the helpers.
struct UserError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace stipple
