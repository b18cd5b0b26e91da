#pragma once
#include <string>

namespace stipple {

// A physical length such as "200mm", "20cm", "8.5in", "612pt" or "96px" (at
// `dpi`), in millimetres. A bare number is millimetres. Throws UserError.
double parseLengthMm(const std::string& text, double dpi);

}  // namespace stipple
