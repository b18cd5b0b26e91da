#pragma once
#include <cctype>
#include <string>

namespace stipple {

// ASCII lower case, for names compared without case (extensions, option words).
inline std::string lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace stipple
