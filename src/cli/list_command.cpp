#include "cli/list_command.hpp"

#include <iostream>

#include "compare/compare_methods.hpp"
#include "filters/filter.hpp"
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

}  // namespace

void registerListCommand(CLI::App& app) {
  auto what = std::make_shared<std::string>("all");
  CLI::App* sub = app.add_subcommand("list", "List the filters, drawing styles and comparison methods");
  sub->add_option("what", *what, "filters, styles, methods or all")
      ->check(CLI::IsMember({"filters", "styles", "methods", "all"}));
  sub->callback([what] {
    const bool all = *what == "all";
    if (all || *what == "filters") printFilters();
    if (all) std::cout << '\n';
    if (all || *what == "styles") printStyles();
    if (all) std::cout << '\n';
    if (all || *what == "methods") printMethods();
  });
}

}  // namespace stipple
