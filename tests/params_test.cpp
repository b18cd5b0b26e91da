// The parameter model (params/param.hpp): the one parser and the one printer.
#include <gtest/gtest.h>

#include <stdexcept>

#include "params/param.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {

std::string errorOf(const Param& p, const std::string& text) {
  try {
    parseValue(p, text, "filter demo");
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(Params, NumbersAreCheckedAgainstTheirRange) {
  const Param sigma = numberParam("sigma", "blur", 1, 0, 4);
  EXPECT_DOUBLE_EQ(parseValue(sigma, "2.5", "x").number, 2.5);
  EXPECT_DOUBLE_EQ(parseValue(sigma, "4", "x").number, 4);  // inclusive
  EXPECT_EQ(errorOf(sigma, "4.01"), "filter demo: sigma=4.01 is out of range (outside [0, 4])");
  EXPECT_EQ(errorOf(sigma, "-1"), "filter demo: sigma=-1 is out of range (outside [0, 4])");
  EXPECT_EQ(errorOf(sigma, "2x"), "filter demo: sigma=2x is not a number");
  EXPECT_EQ(errorOf(sigma, ""), "filter demo: sigma= is not a number");
  Param m = numberParam("magnitude", "m", 1, 0, 1e300);
  m.exclusiveMin();
  EXPECT_NE(errorOf(m, "0").find("out of range (outside (0, 1e+300])"), std::string::npos) << errorOf(m, "0");
  EXPECT_TRUE(errorOf(m, "1e-300").empty());
}

TEST(Params, NonFiniteValuesAreRefusedEvenWithAnOpenRange) {
  const Param wide = numberParam("x", "any", 0, -1e308, 1e308);
  for (const char* bad : {"nan", "inf", "-inf", "NAN", "infinity", "1e999"})
    EXPECT_NE(errorOf(wide, bad).find("is not a finite number"), std::string::npos) << bad << ": " << errorOf(wide, bad);
}

TEST(Params, IntegersMustBeWhole) {
  const Param x = integerParam("x", "left edge", 0, 0, 1e6);
  EXPECT_EQ(parseValue(x, "12", "crop").number, 12);
  EXPECT_EQ(errorOf(x, "1.5"), "filter demo: x=1.5 must be a whole number");
  EXPECT_EQ(describeRange(x), "[0, 1e+06], whole");
}

TEST(Params, ChoicesNameOneOfTheirValues) {
  const Param op = choiceParam("op", "operator", {"reinhard", "drago"});
  EXPECT_EQ(op.defaultValue, "reinhard");  // the first unless given
  EXPECT_EQ(parseValue(op, "drago", "x").number, 1);
  EXPECT_EQ(errorOf(op, "sepia"), "filter demo: op=sepia is not one of reinhard, drago");
  EXPECT_EQ(describeRange(op), "one of reinhard, drago");
}

TEST(Params, SizesNeedAKnownUnit) {
  const Param width = sizeParam("width", "drawing width");
  for (const char* good : {"200mm", "8in", "20cm", "612pt", "600px", "15"}) EXPECT_TRUE(errorOf(width, good).empty()) << good;
  EXPECT_NE(errorOf(width, "5furlong").find("unknown unit 'furlong'"), std::string::npos) << errorOf(width, "5furlong");
  EXPECT_NE(errorOf(width, "infmm").find("is not a length"), std::string::npos);
  EXPECT_NE(errorOf(width, "-3mm").find("is not a length"), std::string::npos);
}

TEST(Params, FlagsTakeCountsOrTruth) {
  const Param verbose = flagParam("verbose", "more");
  EXPECT_EQ(parseValue(verbose, "2", "x").number, 2);  // -vv
  EXPECT_EQ(parseValue(verbose, "true", "x").number, 1);
  EXPECT_NE(errorOf(verbose, "maybe").find("is not 0, 1, true or false"), std::string::npos);
}

std::vector<Param> tonemapLike() {
  return {choiceParam("op", "operator", {"reinhard", "drago"}), numberParam("bias", "log base", 0.85, 0, 1, "drago"),
          listParam("filter", "repeatable"), integerParam("width", "pixels", 0, 1, 100).notSet()};
}

TEST(Params, ValuesStartAtTheDefaultsAndRecordWhatWasGiven) {
  ParamValues values(tonemapLike(), "filter tonemap");
  EXPECT_EQ(values.text("op"), "reinhard");
  EXPECT_DOUBLE_EQ(values.number("bias"), 0.85);
  EXPECT_FALSE(values.given("bias"));
  values.set("bias", "0.5");
  EXPECT_TRUE(values.given("bias"));
  EXPECT_DOUBLE_EQ(values.number("bias"), 0.5);
  values.set("bias", "0.25");  // a later value wins (a preset, then the command line)
  EXPECT_DOUBLE_EQ(values.number("bias"), 0.25);
  EXPECT_FALSE(values.given("width"));
  EXPECT_EQ(describeDefault(values.params()[3]), "not set");
  values.set("filter", "blur");
  values.set("filter", "gamma=2");
  EXPECT_EQ(values.list("filter"), (std::vector<std::string>{"blur", "gamma=2"}));
  EXPECT_THROW(values.number("nonesuch"), std::logic_error);  // the code's mistake, not the user's
}

// A list's declared default is its value until the first item is given; items
// declared whole are each checked against the range.
TEST(Params, ListsKeepTheirDefaultUntilGivenAndCheckEachItem) {
  ParamValues values({listParam("counts", "point counts", "20,30").eachWhole(1, 100), listParam("names", "any")},
                     "report", "option");
  EXPECT_EQ(values.list("counts"), (std::vector<std::string>{"20", "30"}));
  EXPECT_TRUE(values.list("names").empty());
  values.set("counts", "5");
  values.set("counts", "7");
  EXPECT_EQ(values.list("counts"), (std::vector<std::string>{"5", "7"}));
  EXPECT_THROW(values.set("counts", "0"), UserError);
  EXPECT_THROW(values.set("counts", "2.5"), UserError);
  EXPECT_THROW(values.set("counts", "many"), UserError);
  EXPECT_EQ(valueProblem(values.find("counts"), "101"), "is out of range (outside [1, 100])");
  EXPECT_EQ(describeRange(values.find("counts")), "repeatable, each in [1, 100], whole");
  EXPECT_EQ(describeDefault(values.find("counts")), "20,30");
  EXPECT_THROW(ParamValues({listParam("counts", "", "1,x").eachWhole(1, 100)}, "report"), UserError)
      << "a declared default outside its own range";
}

TEST(Params, UnknownKeysNameTheSetAndWhatItKnows) {
  ParamValues values(tonemapLike(), "style dots", "option");
  try {
    values.set("bais", "0.5");
    ADD_FAILURE() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), "style dots: unknown option 'bais' (known: op, bias, filter, width)");
  }
  ParamValues none({}, "filter invert");
  EXPECT_NE(std::string([&] {
              try {
                none.set("x", "1");
              } catch (const UserError& e) {
                return std::string(e.what());
              }
              return std::string();
            }()).find("(it takes none)"),
            std::string::npos);
}

TEST(Params, OnlyForRefusesAParameterOfAnotherVariant) {
  ParamValues values(tonemapLike(), "filter tonemap");
  values.set("bias", "0.8");
  EXPECT_THROW(values.checkOnlyFor("op"), UserError);
  values.set("op", "drago");
  EXPECT_NO_THROW(values.checkOnlyFor("op"));
  ParamValues untouched(tonemapLike(), "filter tonemap");
  EXPECT_NO_THROW(untouched.checkOnlyFor("op")) << "a default is not a choice the user made";
}

TEST(Params, ThePrinterShowsDefaultRangeAndVariant) {
  const std::vector<Param> params = tonemapLike();
  EXPECT_EQ(paramTextLine(params[1]), "      bias: log base [default 0.85, [0, 1], drago only]\n");
  EXPECT_EQ(paramMarkdownTable({params[0], params[1]}),
            "| parameter | default | range | meaning |\n|---|---|---|---|\n"
            "| `op` | reinhard | one of reinhard, drago | operator |\n"
            "| `bias` | 0.85 | [0, 1] | log base (drago only) |\n");
  Param dpi = numberParam("dpi", "pixels per inch", 96, 1, 1e5).spelled({"--dpi"});
  EXPECT_NE(paramMarkdownTable({dpi}, "option").find("| `--dpi` | 96 | [1, 100000] |"), std::string::npos)
      << paramMarkdownTable({dpi}, "option");
  EXPECT_EQ(paramDefaults({numberParam("sigma", "s", 1.5, 0, 4), choiceParam("start", "s", {"penrose", "white-noise"})}),
            "sigma=1.5 start=penrose");
}

// A command's argument given by position, a file that must exist and a required option
// are declared like any option, and the printer says so.
TEST(Params, PositionalsFilesAndRequiredOptionsAreDeclaredLikeOptions) {
  const Param map = textParam("map", "environment map").byPosition().mandatory().mustExist();
  EXPECT_TRUE(map.positional);
  EXPECT_EQ(map.flags, std::vector<std::string>{"map"}) << "CLI11 takes a name without a dash by position";
  EXPECT_EQ(valueProblem(map, "/no/such/sky.exr"), "is not an existing file");
  EXPECT_EQ(valueProblem(map, "/"), "is not an existing file") << "a folder is not a file";
  EXPECT_EQ(valueProblem(map, STIPPLE_SOURCE_DIR "/CMakeLists.txt"), "");
  EXPECT_EQ(errorOf(map, "/no/such/sky.exr"), "filter demo: map=/no/such/sky.exr is not an existing file");
  EXPECT_EQ(valueProblem(textParam("output", "o"), "/no/such/dir/out.svg"), "") << "only declared files must exist";
  EXPECT_EQ(paramTextLine(map, "  "), "  map (positional): environment map [required, text]\n");
  EXPECT_EQ(paramMarkdownTable({map}, "argument"),
            "| argument | default | range | meaning |\n|---|---|---|---|\n"
            "| `map` (positional) | required | text | environment map |\n");
  const Param tiles = listParam("tiles", "t").byPosition().mustExist();
  EXPECT_EQ(valueProblem(tiles, "/no/such/tile.svg"), "is not an existing file") << "each item";
}

}  // namespace
}  // namespace stipple
