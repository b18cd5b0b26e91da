#include "params/param.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "params/param_text.hpp"
#include "util/error.hpp"
#include "util/units.hpp"

namespace stipple {

Param& Param::spelled(std::vector<std::string> spellings) {
  flags = std::move(spellings);
  return *this;
}
Param& Param::inGroup(std::string section) {
  group = std::move(section);
  return *this;
}
Param& Param::only(std::string variant) {
  onlyFor = std::move(variant);
  return *this;
}
Param& Param::logarithmic() {
  logScale = true;
  return *this;
}
Param& Param::exclusiveMin() {
  aboveMin = true;
  return *this;
}
Param& Param::notSet() {
  defaultValue.clear();
  return *this;
}
Param& Param::mandatory() {
  required = true;
  return *this;
}
Param& Param::eachWhole(double min_, double max_) {
  wholeItems = true, min = min_, max = max_;
  return *this;
}
Param& Param::needsWholeDrawing() {
  wholeDrawing = true;
  return *this;
}
Param& Param::byPosition() {
  positional = true, flags = {name};
  return *this;
}
Param& Param::mustExist() {
  existingFile = true;
  return *this;
}
Param& Param::splitAtCommas() {
  commaSeparated = true;
  return *this;
}
Param& Param::excluding(std::string other) {
  excludes = std::move(other);
  return *this;
}

namespace {

Param declared(std::string name, std::string help, ParamType type, std::string defaultValue) {
  Param p;
  p.name = std::move(name), p.help = std::move(help), p.type = type, p.defaultValue = std::move(defaultValue);
  return p;
}

std::string joined(const std::vector<std::string>& items, const char* separator = ", ") {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

bool isNumeric(ParamType type) { return type == ParamType::Integer || type == ParamType::Number; }

std::string numberProblem(const Param& p, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') return "is not a number";
  if (!std::isfinite(v)) return "is not a finite number";
  const std::string range = p.type == ParamType::List ? "[" + boundText(p.min) + ", " + boundText(p.max) + "]" : describeRange(p);
  if (v < p.min || v > p.max || (p.aboveMin && v == p.min)) return "is out of range (outside " + range + ")";
  if ((p.type == ParamType::Integer || p.wholeItems) && v != std::floor(v)) return "must be a whole number";
  return "";
}

std::string flagProblem(const std::string& text) {
  if (text == "true" || text == "false") return "";
  char* end = nullptr;
  const long count = std::strtol(text.c_str(), &end, 10);  // a flag given k times: -vv
  return !text.empty() && *end == '\0' && count >= 0 ? "" : "is not 0, 1, true or false";
}

std::string fileProblem(const Param& p, const std::string& text) {
  if (!p.existingFile) return "";
  std::error_code error;
  return std::filesystem::is_regular_file(text, error) ? "" : "is not an existing file";
}

size_t choiceIndex(const Param& p, const std::string& text) {
  for (size_t i = 0; i < p.choices.size(); ++i)
    if (p.choices[i] == text) return i;
  return p.choices.size();
}

}  // namespace

Param integerParam(std::string name, std::string help, double defaultValue, double min, double max) {
  Param p = declared(std::move(name), std::move(help), ParamType::Integer, shortNumber(defaultValue));
  p.min = min, p.max = max;
  return p;
}

Param numberParam(std::string name, std::string help, double defaultValue, double min, double max,
                  std::string onlyFor) {
  Param p = declared(std::move(name), std::move(help), ParamType::Number, shortNumber(defaultValue));
  p.min = min, p.max = max, p.onlyFor = std::move(onlyFor);
  return p;
}

Param choiceParam(std::string name, std::string help, std::vector<std::string> choices, std::string defaultValue) {
  if (defaultValue.empty() && !choices.empty()) defaultValue = choices.front();
  Param p = declared(std::move(name), std::move(help), ParamType::Choice, std::move(defaultValue));
  p.choices = std::move(choices);
  return p;
}

Param textParam(std::string name, std::string help, std::string defaultValue) {
  return declared(std::move(name), std::move(help), ParamType::Text, std::move(defaultValue));
}

Param flagParam(std::string name, std::string help) {
  return declared(std::move(name), std::move(help), ParamType::Flag, "false");
}

Param sizeParam(std::string name, std::string help, std::string defaultValue) {
  return declared(std::move(name), std::move(help), ParamType::Size, std::move(defaultValue));
}

Param listParam(std::string name, std::string help, std::string defaultItems) {
  return declared(std::move(name), std::move(help), ParamType::List, std::move(defaultItems));
}

std::string valueProblem(const Param& p, const std::string& text) {
  switch (p.type) {
    case ParamType::Integer:
    case ParamType::Number: return numberProblem(p, text);
    case ParamType::Choice:
      return choiceIndex(p, text) < p.choices.size() ? "" : "is not one of " + joined(p.choices);
    case ParamType::Flag: return flagProblem(text);
    case ParamType::Size: {
      const std::string why = lengthSyntaxProblem(text, true);
      return why.empty() ? "" : "is not a length: " + why;
    }
    case ParamType::List:
      if (p.wholeItems) return numberProblem(p, text);
      return fileProblem(p, text);
    case ParamType::Text: return fileProblem(p, text);
  }
  return "";
}

namespace {

// A list's declared default, one item per comma.
std::vector<std::string> defaultItemsOf(const Param& p) {
  std::vector<std::string> items;
  for (size_t from = 0; from < p.defaultValue.size();) {
    const size_t comma = std::min(p.defaultValue.find(',', from), p.defaultValue.size());
    items.push_back(p.defaultValue.substr(from, comma - from));
    from = comma + 1;
  }
  return items;
}

}  // namespace

ParamValue parseValue(const Param& p, const std::string& text, const std::string& where) {
  if (const std::string problem = valueProblem(p, text); !problem.empty())
    throw UserError(where + ": " + p.name + "=" + text + " " + problem);
  ParamValue value{text, 0, {}};
  if (isNumeric(p.type)) value.number = std::strtod(text.c_str(), nullptr);
  if (p.type == ParamType::Choice) value.number = static_cast<double>(choiceIndex(p, text));
  if (p.type == ParamType::Flag) value.number = text == "true" ? 1 : text == "false" ? 0 : std::strtod(text.c_str(), nullptr);
  if (p.type == ParamType::List) value.items = {text};
  return value;
}

ParamValues::ParamValues(std::vector<Param> params, std::string where, std::string noun)
    : params_(std::move(params)), values_(params_.size()), given_(params_.size(), false),
      where_(std::move(where)), noun_(std::move(noun)) {
  for (size_t i = 0; i < params_.size(); ++i) {
    const Param& p = params_[i];
    // A declared default outside its own range is a programming error.
    if (!p.defaultValue.empty() && p.type != ParamType::List) values_[i] = parseValue(p, p.defaultValue, where_);
    if (p.type == ParamType::List)
      for (const std::string& item : defaultItemsOf(p)) values_[i].items.push_back(parseValue(p, item, where_).text);
  }
}

size_t ParamValues::index(std::string_view key) const {
  for (size_t i = 0; i < params_.size(); ++i)
    if (params_[i].name == key) return i;
  // Code asking for a parameter its table lacks is a programming error, not the user's.
  throw std::logic_error(where_ + " reads undeclared " + noun_ + " " + std::string(key));
}

const Param& ParamValues::find(const std::string& key) const {
  for (const Param& p : params_)
    if (p.name == key) return p;
  throw UserError(where_ + ": unknown " + noun_ + " '" + key + "'" +
                  (params_.empty() ? " (it takes none)" : " (known: " + paramNames(params_) + ")"));
}

void ParamValues::set(const std::string& key, const std::string& text) {
  const Param& p = find(key);
  const size_t i = static_cast<size_t>(&p - params_.data());
  // A length is checked where it is converted with the dpi (util/units.hpp), which
  // names the value: a run that exits 1, as before the model.
  ParamValue value = p.type == ParamType::Size ? ParamValue{text, 0, {}} : parseValue(p, text, where_);
  if (p.type == ParamType::List && given_[i]) {
    values_[i].items.push_back(text);
  } else {
    values_[i] = std::move(value);
  }
  given_[i] = true;
}

double ParamValues::number(std::string_view key) const { return values_[index(key)].number; }
const std::string& ParamValues::text(std::string_view key) const { return values_[index(key)].text; }
const std::vector<std::string>& ParamValues::list(std::string_view key) const { return values_[index(key)].items; }
bool ParamValues::given(std::string_view key) const { return given_[index(key)]; }

void ParamValues::checkOnlyFor(std::string_view selector) const {
  const std::string& chosen = text(selector);
  for (size_t i = 0; i < params_.size(); ++i) {
    const Param& p = params_[i];
    if (given_[i] && !p.onlyFor.empty() && p.onlyFor != chosen)
      throw UserError(where_ + ": " + p.name + " applies to " + p.onlyFor + " only, not " + chosen);
  }
}

std::string paramNames(const std::vector<Param>& params) {
  std::vector<std::string> names;
  for (const Param& p : params) names.push_back(p.name);
  return joined(names);
}

std::string boundText(double bound) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", bound);
  return text;
}

std::string describeRange(const Param& p) {
  switch (p.type) {
    case ParamType::Integer:
    case ParamType::Number:
      return (p.aboveMin ? "(" : "[") + boundText(p.min) + ", " + boundText(p.max) + "]" +
             (p.type == ParamType::Integer ? ", whole" : "");
    case ParamType::Choice: return "one of " + joined(p.choices);
    case ParamType::Text: return "text";
    case ParamType::Flag: return "flag";
    case ParamType::Size: return "length with a unit";
    case ParamType::List:
      return p.wholeItems ? "repeatable, each in [" + boundText(p.min) + ", " + boundText(p.max) + "], whole"
                          : "repeatable";
  }
  return "";
}

std::string describeDefault(const Param& p) {
  if (p.required) return "required";
  return p.defaultValue.empty() ? "not set" : p.defaultValue;
}

std::string paramTextLine(const Param& p, const std::string& indent) {
  return indent + p.name + (p.positional ? " (positional)" : "") + ": " + p.help +
         (p.required ? " [required, " : " [default " + describeDefault(p) + ", ") + describeRange(p) +
         (p.onlyFor.empty() ? "" : ", " + p.onlyFor + " only") + "]\n";
}

std::string paramMarkdownTable(const std::vector<Param>& params, const std::string& keyTitle) {
  std::string md = "| " + keyTitle + " | default | range | meaning |\n|---|---|---|---|\n";
  for (const Param& p : params) {
    const std::string key = "`" + (p.flags.empty() ? p.name : joined(p.flags)) + "`" + (p.positional ? " (positional)" : "");
    md += "| " + key + " | " + describeDefault(p) + " | " + describeRange(p) + " | " + p.help +
          (p.onlyFor.empty() ? "" : " (" + p.onlyFor + " only)") + " |\n";
  }
  return md;
}

std::string paramDefaults(const std::vector<Param>& params) {
  std::vector<std::string> pairs;
  for (const Param& p : params) pairs.push_back(p.name + "=" + p.defaultValue);
  return joined(pairs, " ");
}

}  // namespace stipple
