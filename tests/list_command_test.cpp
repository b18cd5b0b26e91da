// `stipple list`: every registered filter (with each parameter and its
// default), style and comparison method appears, and a bad topic fails.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

#include "cli/list_command.hpp"
#include "compare/compare_methods.hpp"
#include "filters/filter.hpp"
#include "params/param_json.hpp"
#include "styles/style.hpp"
#include "test_support.hpp"

namespace stipple {
namespace {

using testing::runStipple;

TEST(ListCommand, FiltersWithEveryParameterAndItsDefault) {
  const auto r = runStipple("list filters");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const FilterInfo& f : filterCatalogue()) {
    EXPECT_NE(r.out.find("  " + f.name + " - " + f.summary), std::string::npos) << f.name;
    for (const FilterParam& p : f.params) EXPECT_NE(r.out.find("      " + p.name + ": " + p.help + " [default "), std::string::npos) << f.name << " " << p.name;
  }
  EXPECT_NE(r.out.find("gamma: "), std::string::npos);
  EXPECT_EQ(r.out.find("Styles"), std::string::npos) << "only the topic asked for";
}

TEST(ListCommand, StylesAndMethods) {
  const auto styles = runStipple("list styles"), methods = runStipple("list methods"), all = runStipple("list");
  ASSERT_EQ(styles.exitCode, 0) << styles.err;
  ASSERT_EQ(methods.exitCode, 0) << methods.err;
  for (const StyleInfo& s : styleCatalogue()) EXPECT_NE(styles.out.find(s.name), std::string::npos) << s.name;
  for (const MethodSummary& m : compareMethodCatalogue())
    EXPECT_NE(methods.out.find("  " + m.name + " - " + m.summary), std::string::npos) << m.name;
  EXPECT_EQ(all.out, runStipple("list filters").out + "\n" + styles.out + "\n" + methods.out);
}

// The one docs-sync test: every generated section of docs/ (filters, styles, options:
// the main command's and every subcommand's) matches the declarations; STIPPLE_UPDATE_DOCS=1 rewrites the files.
TEST(ListCommand, DocsMatchTheDeclarations) {
  for (const DocSection& section : generatedDocSections()) {
    const std::string path = std::string(STIPPLE_SOURCE_DIR) + "/" + section.file;
    std::ifstream in(path);
    ASSERT_TRUE(in) << path;
    std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t from = doc.find(section.begin), to = doc.find(section.end);
    ASSERT_NE(from, std::string::npos) << path;
    ASSERT_NE(to, std::string::npos) << path;
    const size_t start = from + section.begin.size();
    if (std::getenv("STIPPLE_UPDATE_DOCS")) {
      doc.replace(start, to - start, section.text);
      std::ofstream(path) << doc;
      continue;
    }
    EXPECT_EQ(doc.substr(start, to - start), section.text)
        << section.file << " is out of date: run STIPPLE_UPDATE_DOCS=1 build/stipple_tests --gtest_filter='*DocsMatch*'";
  }
  EXPECT_FALSE(styleCatalogueText().empty());
  // docs/options.md has every subcommand's section, each with every option and argument.
  const std::string options = generatedDocSections().back().text;
  for (const ParamSet& command : parameterModel().commands) {
    const size_t at = options.find("### stipple " + command.name + "\n");
    ASSERT_NE(at, std::string::npos) << command.name;
    const std::string section = options.substr(at, options.find("\n### ", at + 1) - at);
    for (const Param& p : command.params)
      EXPECT_NE(section.find("| `" + p.flags.front()), std::string::npos) << command.name << " " << p.name;
  }
  std::string markdown;
  for (const DocSection& section : generatedDocSections()) markdown += section.text;
  const auto listed = runStipple("list --markdown");
  ASSERT_EQ(listed.exitCode, 0) << listed.err;
  EXPECT_EQ(listed.out, markdown) << "stipple list --markdown prints the docs sections";
}

// The arguments and options `--help` lists: positional names and every flag spelling.
std::set<std::string> namesInHelp(const std::string& help) {
  std::set<std::string> names;
  std::istringstream in(help);
  bool positionals = false;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] != ' ') {
      positionals = line.rfind("POSITIONALS:", 0) == 0 || line.rfind("Positionals:", 0) == 0;
      continue;
    }
    if (line.size() < 3 || line[2] == ' ') continue;  // a description carried over to the next line
    std::string first;
    std::istringstream(line) >> first;
    if (positionals) names.insert(first);
    if (first.empty() || first[0] != '-') continue;
    std::istringstream spellings(first);
    for (std::string flag; std::getline(spellings, flag, ',');) names.insert(flag);
  }
  return names;
}

std::set<std::string> declaredNames(const std::vector<Param>& params) {
  std::set<std::string> names{"-h", "--help"};
  for (const Param& p : params) names.insert(p.flags.begin(), p.flags.end());
  return names;
}

// Every option and argument each command takes is a declaration of the parameter model,
// and each declaration is an option: --help lists exactly the declared spellings.
TEST(ListCommand, EveryCommandsHelpListsExactlyItsDeclarations) {
  const ParamModel model = parameterModel();
  std::vector<Param> main = model.inputs;
  main.insert(main.end(), model.options.begin(), model.options.end());
  std::set<std::string> mainNames = declaredNames(main);
  mainNames.insert("--version");
  const auto mainHelp = runStipple("--help");
  ASSERT_EQ(mainHelp.exitCode, 0) << mainHelp.err;
  EXPECT_EQ(namesInHelp(mainHelp.out), mainNames);
  ASSERT_EQ(model.commands.size(), 9u);  // lut build, refine, show, report, compare, lights, merge, list, preview
  for (const ParamSet& command : model.commands) {
    const auto help = runStipple(command.name + " --help");
    ASSERT_EQ(help.exitCode, 0) << command.name << ": " << help.err;
    EXPECT_EQ(namesInHelp(help.out), declaredNames(command.params)) << command.name;
    EXPECT_NE(help.out.find(command.summary), std::string::npos) << command.name;
  }
}

TEST(ListCommand, UnknownTopicFails) {
  const auto r = runStipple("list colours");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("colours"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace stipple
