// `stipple list`: every registered filter (with each parameter and its
// default), style and comparison method appears, and a bad topic fails.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "cli/list_command.hpp"
#include "compare/compare_methods.hpp"
#include "filters/filter.hpp"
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

// The one docs-sync test: every generated section of docs/ (filters, styles, options)
// matches the declarations; STIPPLE_UPDATE_DOCS=1 rewrites the files.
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
  std::string markdown;
  for (const DocSection& section : generatedDocSections()) markdown += section.text;
  const auto listed = runStipple("list --markdown");
  ASSERT_EQ(listed.exitCode, 0) << listed.err;
  EXPECT_EQ(listed.out, markdown) << "stipple list --markdown prints the docs sections";
}

TEST(ListCommand, UnknownTopicFails) {
  const auto r = runStipple("list colours");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("colours"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace stipple
