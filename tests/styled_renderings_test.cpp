// `stipple compare --style` (compare/styled_renderings.hpp): the style is resolved
// once, when the run is checked, and every method's drawing is drawn from it.
#include "compare/styled_renderings.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "test_support.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {

TEST(StyledRenderings, DrawsFromTheStyleCheckedOnceNotFromThePresetFile) {
  testing::TempDir dir;
  const std::string preset = dir / "look.txt";
  { std::ofstream(preset) << "style=ellipses\naspect=3\n"; }
  const StyledRenderings styled{preset, {}, "svg", 1};
  const std::optional<PreparedStyle> style = checkStyledRenderings(styled);
  ASSERT_TRUE(style.has_value());
  ASSERT_TRUE(std::filesystem::remove(preset));

  MethodInput input;
  input.darkness = cv::Mat(40, 40, CV_32FC1, cv::Scalar(0.5f));
  input.domain = SamplingDomain::forImage(40, 40);
  std::vector<MethodRow> rows(2);
  rows[0].name = "first", rows[1].name = "second";
  for (MethodRow& row : rows) row.output.points = {{10, 10}, {20, 25}, {30, 15}};
  writeStyledRenderings(rows, input, styled, style, dir.path().string());
  for (const MethodRow& row : rows)
    EXPECT_EQ(testing::occurrences(testing::readFile(dir / ("look/" + row.name + ".svg")), "<ellipse"), 3u) << row.name;
  // The file is gone: checking (resolving) the style again fails.
  EXPECT_THROW(checkStyledRenderings(styled), UserError);
}

TEST(StyledRenderings, NoStyleAsksForNoDrawings) {
  EXPECT_FALSE(checkStyledRenderings(StyledRenderings{}).has_value());
}

}  // namespace
}  // namespace stipple
