// `stipple list`: every registered filter (with each parameter and its
// default), style and comparison method appears, and a bad topic fails.
#include <gtest/gtest.h>

#include <string>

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

TEST(ListCommand, UnknownTopicFails) {
  const auto r = runStipple("list colours");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("colours"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace stipple
