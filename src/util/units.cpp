#include "util/units.hpp"

#include <cmath>
#include <cstdlib>

#include "util/error.hpp"

namespace stipple {

double parseLengthMm(const std::string& text, double dpi) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(value) || value <= 0)
    throw UserError("bad length '" + text + "': want a positive number with a unit, e.g. 200mm");
  const std::string unit(end);
  if (unit.empty() || unit == "mm") return value;
  if (unit == "cm") return value * 10;
  if (unit == "in") return value * 25.4;
  if (unit == "pt") return value * 25.4 / 72;
  if (unit == "px") return value * 25.4 / dpi;
  throw UserError("bad length '" + text + "': unknown unit '" + unit + "' (use mm, cm, in, pt or px)");
}

}  // namespace stipple
