// The style tables printed for people: `stipple list` and docs/styles.md.
#include <sstream>

#include "styles/style.hpp"
#include "util/error.hpp"

namespace stipple {

namespace {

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

}  // namespace

std::string styleCatalogueText() {
  const std::vector<StyleInfo> catalogue = styleCatalogue();
  const std::vector<ParamSpec> shared = sharedParams(catalogue);
  std::ostringstream out;
  for (const StyleInfo& info : catalogue) {
    out << "  " << info.name << " - " << info.summary << "\n";
    for (const ParamSpec& p : info.params)
      if (!p.shared) out << paramTextLine(p);
    if (const std::string own = ownDefaults(info, shared); !own.empty()) out << "      (defaults: " << own << ")\n";
  }
  out << "  every style:\n";
  for (const ParamSpec& p : shared) out << paramTextLine(p);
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
    std::vector<ParamSpec> own;
    for (const ParamSpec& p : info.params)
      if (!p.shared) own.push_back(p);
    if (!own.empty()) out << paramMarkdownTable(own, "option") << "\n";
  }
  out << "### Options every style takes\n\n" << paramMarkdownTable(shared, "option") << "\n";
  return out.str();
}

}  // namespace stipple
