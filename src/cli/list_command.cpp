#include "cli/list_command.hpp"

#include <iostream>
#include <map>

#include "compare/compare_methods.hpp"
#include "filters/filter.hpp"
#include "params/param_cli.hpp"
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

// The main command's images and options, then each subcommand's arguments and options.
void printOptions() {
  const ParamModel model = parameterModel();
  std::cout << "Options of the main command (stipple IMAGE... [OPTIONS]):\n";
  for (const Param& p : withFlagNames(model.inputs)) std::cout << paramTextLine(p, "  ");
  for (const Param& p : withFlagNames(model.options)) std::cout << paramTextLine(p, "  ");
  for (const ParamSet& command : model.commands) {
    std::cout << "\nstipple " << command.name << " - " << command.summary << ":\n";
    for (const Param& p : withFlagNames(command.params)) std::cout << paramTextLine(p, "  ");
  }
}

// The main command's images, its options by --help group, then each subcommand's.
std::string optionsMarkdown() {
  const ParamModel model = parameterModel();
  const std::vector<Param>& options = model.options;
  std::vector<std::string> groups;
  std::map<std::string, std::vector<Param>> byGroup;
  for (const Param& p : options) {
    const std::string group = p.group.empty() ? "General" : p.group;
    if (!byGroup.count(group)) groups.push_back(group);
    byGroup[group].push_back(p);
  }
  std::string md = "### Images\n\n" + paramMarkdownTable(model.inputs, "argument") + "\n";
  for (const std::string& group : groups) md += "### " + group + "\n\n" + paramMarkdownTable(byGroup[group], "option") + "\n";
  for (const ParamSet& command : model.commands)
    md += "### stipple " + command.name + "\n\n" + command.summary + ".\n\n" + paramMarkdownTable(command.params, "option") + "\n";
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

std::vector<Param> listParams() {
  return {
      choiceParam("what", "filters, styles, methods, options or all (all: the first three)",
                  {"all", "filters", "styles", "methods", "options"}).byPosition(),
      flagParam("markdown", "The generated sections of docs/ (filters, styles, options)").spelled({"--markdown"}),
      flagParam("json", "The whole parameter model as JSON (the browser preview's controls)")
          .spelled({"--json"}).excluding("markdown"),
  };
}

void registerListCommand(CLI::App& app) {
  auto values = std::make_shared<ParamValues>(listParams(), "list", "option");
  CLI::App* sub = app.add_subcommand("list", kListSummary);
  addParamOptions(*sub, *values);
  sub->callback([values] {
    if (values->flag("json")) {
      std::cout << parameterModelJson();
      return;
    }
    const std::string& what = values->text("what");
    const bool all = what == "all";
    if (values->flag("markdown")) {
      for (const DocSection& s : generatedDocSections())
        if (all || s.file == "docs/" + what + ".md") std::cout << s.text;
      return;
    }
    if (what == "options") return printOptions();
    if (all || what == "filters") printFilters();
    if (all) std::cout << '\n';
    if (all || what == "styles") printStyles();
    if (all) std::cout << '\n';
    if (all || what == "methods") printMethods();
  });
}

}  // namespace stipple
