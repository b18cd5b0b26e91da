// The spec grammar and the parameter tables (filters/filter.cpp).
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "filters/filter.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {

std::string errorOf(const std::string& spec) {
  try {
    parseFilterSpec(spec);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(FilterSpec, NameAloneTakesTheDefaults) {
  const FilterStep step = parseFilterSpec("blur");
  EXPECT_EQ(step.info->name, "blur");
  EXPECT_DOUBLE_EQ(step.args.number("sigma"), 1);
  EXPECT_FALSE(step.args.given("sigma"));
}

TEST(FilterSpec, ABareValueSetsTheFirstParameter) {
  EXPECT_DOUBLE_EQ(parseFilterSpec("gamma=1.8").args.number("gamma"), 1.8);
  EXPECT_EQ(parseFilterSpec("tonemap=drago").args.choice("op"), "drago");
}

TEST(FilterSpec, KeyValuePairsSetNamedParameters) {
  const FilterStep step = parseFilterSpec("unsharp=amount:3,sigma:1.5");
  EXPECT_DOUBLE_EQ(step.args.number("amount"), 3);
  EXPECT_DOUBLE_EQ(step.args.number("sigma"), 1.5);
}

TEST(FilterSpec, MistakesAreOneLineUserErrorsNamingTheProblem) {
  EXPECT_NE(errorOf("gama=2").find("unknown filter 'gama'"), std::string::npos);
  EXPECT_NE(errorOf("blur=sigam:2").find("unknown parameter 'sigam'"), std::string::npos);
  EXPECT_NE(errorOf("gamma=0").find("out of range"), std::string::npos);
  EXPECT_NE(errorOf("gamma=abc").find("not a number"), std::string::npos);
  EXPECT_NE(errorOf("gamma=2x").find("not a number"), std::string::npos);
  EXPECT_NE(errorOf("blur=sigma:1,sigma:2").find("given twice"), std::string::npos);
  EXPECT_NE(errorOf("invert=1").find("takes no parameters"), std::string::npos);
  EXPECT_NE(errorOf("crop=x:1.5").find("whole number"), std::string::npos);
  EXPECT_NE(errorOf("tonemap=sepia").find("is not one of"), std::string::npos);
  EXPECT_NE(errorOf("blur=sigma:1,2").find("not key:value"), std::string::npos);
  for (const char* bad : {"gama=2", "blur=sigam:2", "gamma=0", "tonemap=op:reinhard,bias:0.8"})
    EXPECT_EQ(errorOf(bad).find('\n'), std::string::npos) << bad;
}

TEST(FilterSpec, AParameterOfAnotherOperatorIsRefusedNotIgnored) {
  EXPECT_NE(errorOf("tonemap=op:reinhard,bias:0.8").find("applies to drago only"), std::string::npos);
  EXPECT_DOUBLE_EQ(parseFilterSpec("tonemap=op:drago,bias:0.8").args.number("bias"), 0.8);
}

TEST(FilterCatalogue, NamesAreUniqueAndEveryDefaultIsInRange) {
  std::set<std::string> names;
  for (const FilterInfo& f : filterCatalogue()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_FALSE(f.summary.empty()) << f.name;
    for (const FilterParam& p : f.params) {
      EXPECT_FALSE(p.help.empty()) << f.name << "." << p.name;
      const bool optionalSize = p.type == ParamType::Integer && p.defaultValue.empty();  // crop/resize sizes: "not set"
      if (p.choices.empty() && !optionalSize) {
        EXPECT_GE(std::stod(p.defaultValue), p.min) << f.name << "." << p.name;
        EXPECT_LE(std::stod(p.defaultValue), p.max) << f.name << "." << p.name;
      }
    }
  }
  for (const char* required : {"none", "luminance", "exposure", "tonemap", "gamma", "brightness", "contrast",
                               "levels", "invert", "blur", "unsharp", "dog", "resize", "crop"})
    EXPECT_TRUE(names.count(required)) << required;
}

}  // namespace
}  // namespace stipple
