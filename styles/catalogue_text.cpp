// The style tables printed for people: `stipple list` and docs/styles.md.
#include <sstream>

#include "styles/style.hpp"

namespace stipple {

namespace {

std::string number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

std::string allowedValues(const ParamSpec& p) {
  if (p.kind == ParamKind::Number) return number(p.min) + " .. " + number(p.max);
  if (p.choices.empty()) return "text";
  std::string values;
  for (const std::string& c : p.choices) values += (values.empty() ? "" : ", ") + c;
  return values;
}

std::string shownDefault(const ParamSpec& p) { return p.defaultValue.empty() ? "(none)" : p.defaultValue; }

}  // namespace

std::string styleCatalogueText() {
  std::ostringstream out;
  for (const StyleInfo& info : styleCatalogue()) {
    out << info.name << ": " << info.summary << "\n";
    for (const ParamSpec& p : info.params)
      out << "  " << p.name << "=" << shownDefault(p) << "  [" << allowedValues(p) << "]  " << p.help << "\n";
  }
  out << "Use: --style NAME --style-opt KEY=VALUE ..., or --style PRESET.txt (see styles/presets/)\n";
  return out.str();
}

std::string styleCatalogueMarkdown() {
  std::ostringstream out;
  for (const StyleInfo& info : styleCatalogue()) {
    out << "### " << info.name << "\n\n" << info.summary << ".\n\n";
    out << "| option | default | range | meaning |\n|---|---|---|---|\n";
    for (const ParamSpec& p : info.params)
      out << "| `" << p.name << "` | `" << shownDefault(p) << "` | " << allowedValues(p) << " | " << p.help << " |\n";
    out << "\n";
  }
  return out.str();
}

}  // namespace stipple
