#pragma once
#include <string>

namespace stipple {

// Lengths the user gives (sizes, margins, pages): 1 µm to 100 m, finite; beyond that
// the page arithmetic and pixel counts lose meaning (1e308mm overflowed to inf).
inline constexpr double kMinLengthMm = 1e-3;
inline constexpr double kMaxLengthMm = 1e5;

// A physical length such as "200mm", "20cm", "8.5in", "612pt" or "96px" (at
// `dpi`), in millimetres. A bare number is millimetres. Throws UserError
// unless the length is positive and within [kMinLengthMm, kMaxLengthMm].
double parseLengthMm(const std::string& text, double dpi);

// Why `text` is not a number with a known unit ("" when it is one), whatever the dpi:
// the check of the parameter model's size type (params/param.hpp).
std::string lengthSyntaxProblem(const std::string& text, bool allowZero);

// As parseLengthMm, but 0 is allowed (a margin).
double parseNonNegativeLengthMm(const std::string& text, double dpi);

struct PageSizeMm {
  double width = 0, height = 0;
};

// A sheet: a name (A2..A6, letter, legal, tabloid; any case) or WxH with
// units ("210x297mm", "8.5inx11in", "800x600px"); a "-landscape" suffix puts
// the long side across. Throws UserError.
PageSizeMm parsePageSize(const std::string& text, double dpi);

}  // namespace stipple
