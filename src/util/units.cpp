#include "util/units.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <utility>

#include "util/error.hpp"

namespace stipple {

namespace {

double checkedLengthMm(const std::string& text, double mm, bool allowZero) {
  if (!std::isfinite(mm) || mm > kMaxLengthMm || (mm < kMinLengthMm && !(allowZero && mm == 0)))
    throw UserError("bad length '" + text + "': want " + (allowZero ? "0 or " : "") + "between 0.001 mm and 100 m");
  return mm;
}

// The millimetres of one unit ("" is mm; px at `dpi`), or 0 for an unknown unit.
double unitMm(const std::string& unit, double dpi) {
  if (unit.empty() || unit == "mm") return 1;
  if (unit == "cm") return 10;
  if (unit == "in") return 25.4;
  if (unit == "pt") return 25.4 / 72;
  if (unit == "px") return 25.4 / dpi;
  return 0;
}

double unitLengthMm(const std::string& text, double dpi, bool allowZero) {
  if (const std::string why = lengthSyntaxProblem(text, allowZero); !why.empty())
    throw UserError("bad length '" + text + "': " + why);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  return value * unitMm(end, dpi);
}

double lengthMm(const std::string& text, double dpi, bool allowZero) {
  return checkedLengthMm(text, unitLengthMm(text, dpi, allowZero), allowZero);
}

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// Portrait sizes, millimetres (ISO 216; ANSI in inches × 25.4).
const std::map<std::string, PageSizeMm>& namedPages() {
  static const std::map<std::string, PageSizeMm> pages = {
      {"a2", {420, 594}},       {"a3", {297, 420}},       {"a4", {210, 297}},         {"a5", {148, 210}},
      {"a6", {105, 148}},       {"letter", {215.9, 279.4}}, {"legal", {215.9, 355.6}}, {"tabloid", {279.4, 431.8}}};
  return pages;
}

// "210x297mm": the separator is the x before a digit (so "800pxx600px" splits
// after "800px"); a side without a unit takes the other side's.
PageSizeMm customPage(const std::string& text, double dpi) {
  size_t at = std::string::npos;
  for (size_t i = 1; i + 1 < text.size() && at == std::string::npos; ++i)
    if (text[i] == 'x' && (std::isdigit(static_cast<unsigned char>(text[i + 1])) || text[i + 1] == '.')) at = i;
  if (at == std::string::npos) return {};
  std::string across = text.substr(0, at), down = text.substr(at + 1);
  const auto unitAt = [](const std::string& side) { return side.find_first_not_of("0123456789."); };
  if (unitAt(across) == std::string::npos && unitAt(down) != std::string::npos) across += down.substr(unitAt(down));
  if (unitAt(down) == std::string::npos && unitAt(across) != std::string::npos) down += across.substr(unitAt(across));
  return {lengthMm(across, dpi, false), lengthMm(down, dpi, false)};
}

}  // namespace

std::string lengthSyntaxProblem(const std::string& text, bool allowZero) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(value) || value < 0 || (value == 0 && !allowZero))
    return std::string("want a ") + (allowZero ? "non-negative" : "positive") + " number with a unit, e.g. 200mm";
  if (unitMm(end, 96) == 0) return "unknown unit '" + std::string(end) + "' (use mm, cm, in, pt or px)";
  return "";
}

double parseLengthMm(const std::string& text, double dpi) { return lengthMm(text, dpi, false); }

double parseNonNegativeLengthMm(const std::string& text, double dpi) { return lengthMm(text, dpi, true); }

PageSizeMm parsePageSize(const std::string& text, double dpi) {
  std::string name = lowercase(text);
  if (const size_t times = name.find("\u00d7"); times != std::string::npos) name.replace(times, 2, 1, 'x');  // 210×297mm (the char form: GCC 12 warns falsely on the other)
  const std::string suffix = "-landscape";
  const bool landscape = name.size() > suffix.size() && name.ends_with(suffix);
  if (landscape) name.resize(name.size() - suffix.size());
  const std::string problem = "bad page size '" + text + "'";
  PageSizeMm page;
  if (const auto it = namedPages().find(name); it != namedPages().end()) {
    page = it->second;
  } else {
    try {
      page = customPage(name, dpi);
    } catch (const UserError& e) {
      throw UserError(problem + ": " + e.what());
    }
  }
  if (page.width <= 0)
    throw UserError(problem + ": want A2..A6, letter, legal, tabloid (optionally -landscape) or WxH with a unit, "
                    "e.g. 210x297mm");
  if (landscape && page.width < page.height) std::swap(page.width, page.height);
  return page;
}

}  // namespace stipple
