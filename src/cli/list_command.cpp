#include "cli/list_command.hpp"

#include <iostream>
#include <map>

#include "cli/compare_command.hpp"
#include "cli/lights_command.hpp"
#include "cli/lut_command.hpp"
#include "cli/main_options.hpp"
#include "compare/compare_methods.hpp"
#include "filters/filter.hpp"
#include "methods/lut_learning.hpp"
#include "methods/lut_refinement.hpp"
#include "params/param_json.hpp"
#include "styles/style.hpp"

namespace stipple {

namespace {

void printFilters() {
  std::cout << "Filters (--filter NAME, NAME=VALUE or NAME=KEY:VALUE,KEY:VALUE; applied in the order given):\n";
  std::cout << filterCatalogueText();
}

void printStyles() {
  std::cout << "Styles (--style NAME or a preset FILE.txt; options with --style-opt KEY=VALUE):\n"
            << styleCatalogueText();
}

void printMethods() {
  std::cout << "Methods of 'stipple compare' (--methods a,b,c):\n";
  for (const MethodSummary& m : compareMethodCatalogue()) std::cout << "  " << m.name << " - " << m.summary << '\n';
}

std::vector<Param> withFlagNames(std::vector<Param> params) {
  for (Param& p : params)
    if (!p.flags.empty()) p.name = p.flags.back();
  return params;
}

template <class Settings>
std::vector<Param> settingOptions(const std::vector<SettingParam<Settings>>& table) {
  std::vector<Param> params = settingParams(table);
  for (Param& p : params) p.flags = {"--" + p.name};
  return params;
}

void printOptions() {
  std::cout << "Options of the main command (stipple IMAGE... [OPTIONS]):\n";
  std::vector<Param> options = mainOptionParams();
  options.push_back(pixelLimitParam());
  for (const Param& p : withFlagNames(options)) std::cout << paramTextLine(p, "  ");
}

// The main command's options by --help group, then the lut settings.
std::string optionsMarkdown() {
  std::vector<Param> options = mainOptionParams();
  options.push_back(pixelLimitParam());
  std::vector<std::string> groups;
  std::map<std::string, std::vector<Param>> byGroup;
  for (const Param& p : options) {
    const std::string group = p.group.empty() ? "General" : p.group;
    if (!byGroup.count(group)) groups.push_back(group);
    byGroup[group].push_back(p);
  }
  std::string md;
  for (const std::string& group : groups) md += "### " + group + "\n\n" + paramMarkdownTable(byGroup[group], "option") + "\n";
  md += "### stipple lut build\n\n" + paramMarkdownTable(settingOptions(lutLearningParams()), "option") + "\n";
  md += "### stipple lut refine\n\n" + paramMarkdownTable(settingOptions(separationParams()), "option") + "\n";
  md += "### stipple lut report\n\n" + paramMarkdownTable(lutReportParams(), "option") + "\n";
  md += "### stipple compare\n\n" + paramMarkdownTable(compareOptionParams(), "option") + "\n";
  md += "### stipple lights\n\n" + paramMarkdownTable(lightsOptionParams(), "option") + "\n";
  return md;
}

std::string sectionText(const std::string& markdown) { return "\n" + markdown; }

}  // namespace

std::vector<DocSection> generatedDocSections() {
  return {
      {"docs/filters.md", "<!-- catalogue: generated -->\n", "<!-- end of catalogue -->", sectionText(filterCatalogueMarkdown())},
      {"docs/styles.md", "<!-- catalogue: generated from the style tables -->\n", "<!-- /catalogue -->",
       styleCatalogueMarkdown()},
      {"docs/options.md", "<!-- options: generated -->\n", "<!-- end of options -->", sectionText(optionsMarkdown())},
  };
}

void registerListCommand(CLI::App& app) {
  auto what = std::make_shared<std::string>("all");
  auto markdown = std::make_shared<bool>(false), json = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand("list", "List the filters, drawing styles, comparison methods and options");
  sub->add_option("what", *what, "filters, styles, methods, options or all (all: the first three)")
      ->check(CLI::IsMember({"filters", "styles", "methods", "options", "all"}));
  auto* asMarkdown = sub->add_flag("--markdown", *markdown, "The generated sections of docs/ (filters, styles, options)");
  sub->add_flag("--json", *json, "The whole parameter model as JSON (the browser preview's controls)")->excludes(asMarkdown);
  sub->callback([what, markdown, json] {
    if (*json) {
      std::cout << parameterModelJson();
      return;
    }
    const bool all = *what == "all";
    if (*markdown) {
      for (const DocSection& s : generatedDocSections())
        if (all || s.file == "docs/" + *what + ".md") std::cout << s.text;
      return;
    }
    if (*what == "options") return printOptions();
    if (all || *what == "filters") printFilters();
    if (all) std::cout << '\n';
    if (all || *what == "styles") printStyles();
    if (all) std::cout << '\n';
    if (all || *what == "methods") printMethods();
  });
}

}  // namespace stipple
