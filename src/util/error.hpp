#pragma once
#include <charconv>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/user_error.hpp"

namespace stipple {


// A library's message cut to its first line (OpenCV's and libpng's run over several),
// so that errors stay one line.
inline std::string firstLine(const std::string& message) { return message.substr(0, message.find('\n')); }

// A number as a message shows it: the shortest text that reads back as the
// same value ("1", "50", "0.3", "1e-07"), not std::to_string's "1.000000";
// a float (a pixel value) reads back as that float.
template <typename Number>
std::string shortNumber(Number value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

// A name as it may stand in a one-line message: control characters as \n, \t, \xHH.
std::string printable(const std::string& name);

// The line to show for `message`: each of `names` (the user's file names) that holds a
// control character is escaped first, so that a newline in a name does not cut it.
std::string messageLine(std::string message, const std::vector<std::string>& names);

// "what: reason" with strerror(errno) as the reason.
std::string withReason(const std::string& what, int error);

}  // namespace stipple
