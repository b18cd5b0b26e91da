#pragma once
// Checks of option values shared by the commands. Every numeric option's value must be
// a finite number: CLI11's Range and PositiveNumber let NaN through (every
// comparison with it is false).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "io/image_input.hpp"

namespace stipple {

inline std::string notFinite(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  const bool number = !text.empty() && end == text.c_str() + text.size();
  return number && !std::isfinite(value) ? "'" + text + "' is not a finite number" : std::string();
}

// A number in [low, high] (or (0, high] when low is 0), the bounds printed short
// (CLI11's PositiveNumber printed a 330-digit range).
inline CLI::Validator numberWithin(double low, double high) {
  return CLI::Validator(
      [low, high](const std::string& text) {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        const bool inside = low > 0 ? value >= low && value <= high : value > 0 && value <= high;
        if (!text.empty() && end == text.c_str() + text.size() && inside) return std::string();
        const auto shortNumber = [](double v) {
          char buffer[32];
          std::snprintf(buffer, sizeof buffer, "%g", v);
          return std::string(buffer);
        };
        const std::string range = low > 0 ? "from " + shortNumber(low) + " to " + shortNumber(high)
                                           : "above 0 and at most " + shortNumber(high);
        return "'" + text + "': want a number " + range;
      },
      "", "");
}

// --max-megapixels: the pixel limit of the images read (io/image_input.hpp).
inline void addPixelLimitOption(CLI::App& app) {
  app.add_option_function<double>(
         "--max-megapixels", [](double megapixels) { setPixelLimit(megapixels * 1e6); },
         "Refuse images of more pixels than this, from the header (default 128, as ImageMagick's policy)")
      ->check(numberWithin(0, 1e6));
}

// Whether CLI11 reads the option's value as a number (its type name FLOAT, INT, UINT,
// NUMBER, before any ":" of the validators): file names and texts are not numbers, so
// that `-o inf` or `-o nan.svg` name files.
inline bool takesNumber(const CLI::Option& option) {
  const std::string type = option.get_type_name();
  const std::string base = type.substr(0, type.find_first_of(": "));
  return base == "FLOAT" || base == "INT" || base == "UINT" || base == "NUMBER";
}

// Adds the check to every named numeric option of `app` and of its subcommands, at any
// depth. Numbers given as text (lengths, --shard) are checked where they are parsed.
inline void requireFiniteNumbers(CLI::App& app) {
  for (CLI::Option* option : app.get_options())
    if (!option->get_positional() && option->get_expected_max() > 0 && takesNumber(*option))
      option->check(CLI::Validator(notFinite, "", ""));
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) requireFiniteNumbers(*sub);
}

}  // namespace stipple
