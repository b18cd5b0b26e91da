// Option parsing and preset files, shared by every style.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "styles/style.hpp"
#include "util/error.hpp"
#include "util/read_file.hpp"

namespace stipple {

namespace {

std::string trimmed(const std::string& s) {
  const size_t begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

std::pair<std::string, std::string> splitKeyValue(const std::string& keyValue, const std::string& where) {
  const size_t eq = keyValue.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UserError(where + ": '" + keyValue + "' is not KEY=VALUE");
  return {trimmed(keyValue.substr(0, eq)), trimmed(keyValue.substr(eq + 1))};
}

bool looksLikePresetFile(const std::string& style) {
  return style.size() > 4 && style.substr(style.size() - 4) == ".txt";
}

}  // namespace

StyleOptions::StyleOptions(const std::string& style, const std::vector<ParamSpec>& params,
                           const std::vector<std::string>& keyValues)
    : ParamValues(params, "style " + style, "option") {
  for (const std::string& kv : keyValues) {
    const auto [key, value] = splitKeyValue(kv, where());
    set(key, value);
  }
}

namespace {

class FunctionStyle : public Style {
 public:
  FunctionStyle(MarkFunction function, const StyleOptions& options) : marks_(function), options_(options) {}
  MarkLayer marks(const StyleInput& input) const override { return marks_(input, options_); }

 private:
  MarkFunction marks_;
  StyleOptions options_;
};

}  // namespace

BandNeeds fromPointsAlone(const StyleOptions&) { return {}; }

StyleFactory styleFrom(MarkFunction marks) {
  return [marks](const StyleOptions& options) { return std::make_unique<FunctionStyle>(marks, options); };
}

const StyleInfo& findStyle(const std::string& name) {
  static const std::vector<StyleInfo> catalogue = styleCatalogue();
  for (const StyleInfo& info : catalogue)
    if (info.name == name) return info;
  std::string names;
  for (const StyleInfo& info : catalogue) names += (names.empty() ? "" : ", ") + info.name;
  throw UserError("unknown style '" + name + "' (styles: " + names + "; or a preset FILE.txt)");
}

ResolvedStyle resolveStyle(const std::string& styleOrPreset, const std::vector<std::string>& keyValues) {
  if (!looksLikePresetFile(styleOrPreset)) return {&findStyle(styleOrPreset), keyValues};
  std::istringstream in(readSmallFile(styleOrPreset, "style preset", 1 << 20));
  std::string styleName;
  std::vector<std::string> merged;
  std::string line;
  for (int lineNumber = 1; std::getline(in, line); ++lineNumber) {
    line = trimmed(line);
    if (line.empty() || line[0] == '#') continue;  // whole-line comments only: inks are #rrggbb
    auto [key, value] = splitKeyValue(line, styleOrPreset + ":" + std::to_string(lineNumber));
    if (key == "style") styleName = value;
    else merged.push_back(key + "=" + value);
  }
  if (styleName.empty()) throw UserError(styleOrPreset + ": a preset needs a 'style=NAME' line");
  merged.insert(merged.end(), keyValues.begin(), keyValues.end());  // later keys win
  return {&findStyle(styleName), merged};
}

}  // namespace stipple
