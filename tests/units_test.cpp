// Physical lengths and sheet sizes as a user types them.
#include <gtest/gtest.h>

#include "util/error.hpp"
#include "util/units.hpp"

namespace stipple {
namespace {

TEST(Units, LengthsInEveryUnit) {
  EXPECT_DOUBLE_EQ(parseLengthMm("200mm", 96), 200);
  EXPECT_DOUBLE_EQ(parseLengthMm("20cm", 96), 200);
  EXPECT_DOUBLE_EQ(parseLengthMm("2in", 96), 50.8);
  EXPECT_DOUBLE_EQ(parseLengthMm("72pt", 96), 25.4);
  EXPECT_DOUBLE_EQ(parseLengthMm("300px", 300), 25.4);
  EXPECT_DOUBLE_EQ(parseLengthMm("15", 96), 15);
  for (const char* bad : {"", "mm", "0mm", "-5mm", "5parsecs", "nan", "inf"})
    EXPECT_THROW(parseLengthMm(bad, 96), UserError) << bad;
}

TEST(Units, AMarginMayBeZero) {
  EXPECT_DOUBLE_EQ(parseNonNegativeLengthMm("0", 96), 0);
  EXPECT_DOUBLE_EQ(parseNonNegativeLengthMm("0.5in", 96), 12.7);
  EXPECT_THROW(parseNonNegativeLengthMm("-1mm", 96), UserError);
}

void expectPage(const std::string& text, double width, double height) {
  const PageSizeMm page = parsePageSize(text, 96);
  EXPECT_NEAR(page.width, width, 1e-9) << text;
  EXPECT_NEAR(page.height, height, 1e-9) << text;
}

TEST(Units, NamedPagesInAnyCaseAndLandscape) {
  expectPage("A4", 210, 297);
  expectPage("a5", 148, 210);
  expectPage("A3", 297, 420);
  expectPage("Letter", 215.9, 279.4);
  expectPage("legal", 215.9, 355.6);
  expectPage("A4-landscape", 297, 210);
  expectPage("letter-Landscape", 279.4, 215.9);
}

TEST(Units, PagesAsWidthByHeightWithUnits) {
  expectPage("210x297mm", 210, 297);
  expectPage("210X297", 210, 297);
  expectPage("8.5x11in", 215.9, 279.4);
  expectPage("8.5inx279.4mm", 215.9, 279.4);
  expectPage("20cmx10", 200, 100);  // the bare side takes the other's unit
  expectPage("960x480px", 960 * 25.4 / 96, 480 * 25.4 / 96);
  expectPage("960pxx480px", 960 * 25.4 / 96, 480 * 25.4 / 96);
  expectPage("210\u00d7297mm", 210, 297);
  expectPage("100x200mm-landscape", 200, 100);
}

TEST(Units, BadPagesAreErrorsNamingThem) {
  for (const char* bad : {"A7", "", "x297mm", "210x", "210x0mm", "210x-297mm", "210x297furlongs", "landscape",
                          "-landscape", "A4-portrait"}) {
    try {
      parsePageSize(bad, 96);
      ADD_FAILURE() << bad << " accepted";
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace stipple
