#pragma once
// Checks of option values shared by the commands. Every numeric option's value must be
// a finite number: CLI11's Range and PositiveNumber let NaN through (every
// comparison with it is false).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

#include "cli/main_options.hpp"
#include "io/image_input.hpp"
#include "params/param_cli.hpp"

namespace stipple {

inline std::string notFinite(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  const bool number = !text.empty() && end == text.c_str() + text.size();
  return number && !std::isfinite(value) ? "'" + text + "' is not a finite number" : std::string();
}

// --max-megapixels: the pixel limit of the images read (io/image_input.hpp).
inline void addPixelLimitOption(CLI::App& app) {
  addParamOption(app, pixelLimitParam(), [](const std::string& text) { setPixelLimit(std::stod(text) * 1e6); });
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
