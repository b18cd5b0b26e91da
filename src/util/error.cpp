#include "util/error.hpp"

#include <cstdio>
#include <cstring>

namespace stipple {

std::string printable(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (byte < 0x20 || byte == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", byte);
      out += hex;
    } else out += c;
  }
  return out;
}

std::string messageLine(std::string message, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const std::string shown = printable(name);
    if (name.empty() || shown == name) continue;
    for (size_t at = 0; (at = message.find(name, at)) != std::string::npos; at += shown.size())
      message.replace(at, name.size(), shown);
  }
  return firstLine(message);
}

std::string withReason(const std::string& what, int error) { return what + ": " + std::strerror(error); }

}  // namespace stipple
