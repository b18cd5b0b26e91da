#include "filters/filter.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "util/error.hpp"

namespace stipple {

FilterParam numberParam(std::string name, std::string help, double defaultValue, double min, double max,
                        std::string onlyFor) {
  FilterParam p;
  p.name = std::move(name), p.help = std::move(help), p.defaultValue = defaultValue, p.min = min, p.max = max;
  p.onlyFor = std::move(onlyFor);
  return p;
}

FilterParam wholeParam(std::string name, std::string help, double defaultValue, double min, double max) {
  FilterParam p = numberParam(std::move(name), std::move(help), defaultValue, min, max);
  p.integer = true;
  return p;
}

FilterParam choiceParam(std::string name, std::string help, std::vector<std::string> choices) {
  FilterParam p;
  p.name = std::move(name), p.help = std::move(help), p.choices = std::move(choices);
  return p;
}

FilterArgs::FilterArgs(const FilterInfo& info)
    : info_(&info), values_(info.params.size()), given_(info.params.size(), false) {
  for (size_t i = 0; i < info.params.size(); ++i) values_[i] = info.params[i].defaultValue;
}

size_t FilterArgs::index(std::string_view name) const {
  for (size_t i = 0; i < info_->params.size(); ++i)
    if (info_->params[i].name == name) return i;
  // A filter asking for a parameter it did not declare is a programming error.
  throw std::logic_error("filter " + info_->name + " has no parameter " + std::string(name));
}

const FilterParam& FilterArgs::param(std::string_view name) const { return info_->params[index(name)]; }
double FilterArgs::number(std::string_view name) const { return values_[index(name)]; }
bool FilterArgs::given(std::string_view name) const { return given_[index(name)]; }

const std::string& FilterArgs::choice(std::string_view name) const {
  return param(name).choices.at(static_cast<size_t>(number(name)));
}

void FilterArgs::set(std::string_view name, double value) {
  const size_t i = index(name);
  values_[i] = value;
  given_[i] = true;
}

void clampValues(cv::Mat& pixels, double lo, double hi) {
  cv::Mat samples = pixels.reshape(1);  // a scalar bound acts on the first channel only otherwise
  cv::max(samples, lo, samples);
  cv::min(samples, hi, samples);
}

void mapAffineClipped(cv::Mat& pixels, double scale, double offset) {
  pixels.convertTo(pixels, CV_32F, scale, offset);
  clampValues(pixels, 0, 1);
}

namespace {

const FilterInfo& findFilter(const std::string& name) {
  for (const FilterInfo& info : filterCatalogue())
    if (info.name == name) return info;
  std::string known;
  for (const FilterInfo& info : filterCatalogue()) known += (known.empty() ? "" : ", ") + info.name;
  throw UserError("unknown filter '" + name + "' (known: " + known + ")");
}

const FilterParam& findParam(const FilterInfo& info, const std::string& key) {
  for (const FilterParam& p : info.params)
    if (p.name == key) return p;
  std::string known;
  for (const FilterParam& p : info.params) known += (known.empty() ? "" : ", ") + p.name;
  throw UserError("filter " + info.name + ": unknown parameter '" + key + "'" +
                  (known.empty() ? " (it takes none)" : " (known: " + known + ")"));
}

double parseChoice(const FilterInfo& info, const FilterParam& p, const std::string& text) {
  for (size_t i = 0; i < p.choices.size(); ++i)
    if (p.choices[i] == text) return static_cast<double>(i);
  std::string known;
  for (const std::string& c : p.choices) known += (known.empty() ? "" : ", ") + c;
  throw UserError("filter " + info.name + ": " + p.name + " '" + text + "' is not one of " + known);
}

double parseNumber(const FilterInfo& info, const FilterParam& p, const std::string& text) {
  char* end = nullptr;
  const double v = text.empty() ? NAN : std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw UserError("filter " + info.name + ": " + p.name + " '" + text + "' is not a number");
  if (v < p.min || v > p.max)
    throw UserError("filter " + info.name + ": " + p.name + " = " + text + " is out of range [" +
                    shortNumber(p.min) + ", " + shortNumber(p.max) + "]");
  if (p.integer && v != std::floor(v))
    throw UserError("filter " + info.name + ": " + p.name + " = " + text + " must be a whole number");
  return v;
}

void assign(FilterArgs& args, const FilterInfo& info, const FilterParam& p, const std::string& text) {
  if (args.given(p.name)) throw UserError("filter " + info.name + ": " + p.name + " given twice");
  args.set(p.name, p.choices.empty() ? parseNumber(info, p, text) : parseChoice(info, p, text));
}

// A parameter tied to one choice of the first parameter (e.g. tonemap's bias,
// which only Drago uses) would be silently ignored with another: refuse it.
void checkApplicable(const FilterArgs& args, const FilterInfo& info) {
  for (const FilterParam& p : info.params) {
    if (p.onlyFor.empty() || !args.given(p.name)) continue;
    const std::string& chosen = args.choice(info.params.front().name);
    if (chosen != p.onlyFor)
      throw UserError("filter " + info.name + ": " + p.name + " applies to " + p.onlyFor + " only, not " + chosen);
  }
}

std::vector<std::string> splitOn(const std::string& s, char sep) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (size_t at; (at = s.find(sep, start)) != std::string::npos; start = at + 1) parts.push_back(s.substr(start, at - start));
  parts.push_back(s.substr(start));
  return parts;
}

}  // namespace

FilterStep parseFilterSpec(const std::string& spec) {
  const size_t eq = spec.find('=');
  const std::string name = spec.substr(0, eq);
  FilterStep step;
  step.info = &findFilter(name);
  step.args = FilterArgs(*step.info);
  step.spec = spec;
  if (eq == std::string::npos) return step;
  const std::string rest = spec.substr(eq + 1);
  if (rest.find(':') == std::string::npos) {
    if (step.info->params.empty()) throw UserError("filter " + name + " takes no parameters: '" + spec + "'");
    assign(step.args, *step.info, step.info->params.front(), rest);
  } else {
    for (const std::string& pair : splitOn(rest, ',')) {
      const size_t colon = pair.find(':');
      if (colon == std::string::npos)
        throw UserError("filter " + name + ": '" + pair + "' is not key:value (in '" + spec + "')");
      assign(step.args, *step.info, findParam(*step.info, pair.substr(0, colon)), pair.substr(colon + 1));
    }
  }
  checkApplicable(step.args, *step.info);
  return step;
}

namespace {

const char* stageName(FilterStage s) {
  return s == FilterStage::Light ? "light" : s == FilterStage::Importance ? "importance" : "either";
}

std::string describeRange(const FilterParam& p) {
  if (!p.choices.empty()) {
    std::ostringstream text;
    text << "one of";
    for (size_t i = 0; i < p.choices.size(); ++i) text << (i ? ", " : " ") << p.choices[i];
    return text.str();
  }
  std::ostringstream text;
  text << "[" << p.min << ", " << p.max << "]" << (p.integer ? ", whole" : "");
  return text.str();
}

std::string describeDefault(const FilterParam& p) {
  if (!p.choices.empty()) return p.choices.at(static_cast<size_t>(p.defaultValue));
  return p.defaultValue < p.min ? "not set" : shortNumber(p.defaultValue);  // e.g. crop's width: the rest
}

}  // namespace

std::string filterCatalogueMarkdown() {
  std::ostringstream md;
  for (const FilterInfo& f : filterCatalogue()) {
    md << "### " << f.name << "\n\n" << f.summary << " Stage: " << stageName(f.stage) << ".\n\n";
    if (f.params.empty()) {
      md << "No parameters.\n\n";
      continue;
    }
    md << "| parameter | default | range | meaning |\n|---|---|---|---|\n";
    for (const FilterParam& p : f.params)
      md << "| " << p.name << " | " << describeDefault(p) << " | " << describeRange(p) << " | " << p.help
         << (p.onlyFor.empty() ? "" : " (" + p.onlyFor + " only)") << " |\n";
    md << "\n";
  }
  return md.str();
}

std::string filterCatalogueText() {
  std::ostringstream text;
  for (const FilterInfo& f : filterCatalogue()) {
    text << "  " << f.name << " - " << f.summary << '\n';
    for (const FilterParam& p : f.params)
      text << "      " << p.name << ": " << p.help << " [default " << describeDefault(p) << ", " << describeRange(p)
           << "]\n";
  }
  return text.str();
}

}  // namespace stipple
