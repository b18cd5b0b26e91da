// The style tables printed for people: `stipple list` and docs/styles.md.
#include <sstream>

#include "styles/style.hpp"
#include "util/error.hpp"

namespace stipple {

namespace {

std::string allowedValues(const ParamSpec& p) {
  if (p.kind == ParamKind::Number) return shortNumber(p.min) + " .. " + shortNumber(p.max);
  if (p.choices.empty()) return "text";
  std::string values;
  for (const std::string& c : p.choices) values += (values.empty() ? "" : ", ") + c;
  return values;
}

std::string shownDefault(const ParamSpec& p) { return p.defaultValue.empty() ? "(none)" : p.defaultValue; }

// The options every style takes, as declared (with the first style's defaults).
std::vector<ParamSpec> sharedParams(const std::vector<StyleInfo>& catalogue) {
  std::vector<ParamSpec> shared;
  for (const ParamSpec& p : catalogue.front().params)
    if (p.shared) shared.push_back(p);
  return shared;
}

// A style's default for a shared option when it differs from the first style's.
std::string ownDefaults(const StyleInfo& info, const std::vector<ParamSpec>& shared) {
  std::string text;
  for (const ParamSpec& p : info.params)
    for (const ParamSpec& s : shared)
      if (p.shared && p.name == s.name && p.defaultValue != s.defaultValue)
        text += (text.empty() ? "" : ", ") + p.name + "=" + p.defaultValue;
  return text;
}

void textRow(std::ostringstream& out, const ParamSpec& p) {
  out << "  " << p.name << "=" << shownDefault(p) << "  [" << allowedValues(p) << "]  " << p.help << "\n";
}

void markdownRow(std::ostringstream& out, const ParamSpec& p) {
  out << "| `" << p.name << "` | `" << shownDefault(p) << "` | " << allowedValues(p) << " | " << p.help << " |\n";
}

const char* kMarkdownHeader = "| option | default | range | meaning |\n|---|---|---|---|\n";

}  // namespace

std::string styleCatalogueText() {
  const std::vector<StyleInfo> catalogue = styleCatalogue();
  const std::vector<ParamSpec> shared = sharedParams(catalogue);
  std::ostringstream out;
  for (const StyleInfo& info : catalogue) {
    out << info.name << ": " << info.summary << "\n";
    for (const ParamSpec& p : info.params)
      if (!p.shared) textRow(out, p);
    if (const std::string own = ownDefaults(info, shared); !own.empty()) out << "  (defaults: " << own << ")\n";
  }
  out << "every style:\n";
  for (const ParamSpec& p : shared) textRow(out, p);
  out << "Use: --style NAME --style-opt KEY=VALUE ..., or --style PRESET.txt (see styles/presets/)\n";
  return out.str();
}

std::string styleCatalogueMarkdown() {
  const std::vector<StyleInfo> catalogue = styleCatalogue();
  const std::vector<ParamSpec> shared = sharedParams(catalogue);
  std::ostringstream out;
  for (const StyleInfo& info : catalogue) {
    out << "### " << info.name << "\n\n" << info.summary << ".";
    if (const std::string own = ownDefaults(info, shared); !own.empty()) out << " Defaults of shared options: " << own << ".";
    out << "\n\n";
    bool any = false;
    for (const ParamSpec& p : info.params)
      if (!p.shared) {
        if (!any) out << kMarkdownHeader;
        any = true;
        markdownRow(out, p);
      }
    if (any) out << "\n";
  }
  out << "### Options every style takes\n\n" << kMarkdownHeader;
  for (const ParamSpec& p : shared) markdownRow(out, p);
  out << "\n";
  return out.str();
}

}  // namespace stipple
