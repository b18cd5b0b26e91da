// The colour methods of `stipple compare` and their colour error (issue 10):
// Floyd–Steinberg per ink and the rgb and cmyk stipples, composed in linear
// light and measured by PSNR over linear RGB and the mean CIEDE2000.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "compare/colour_compare.hpp"
#include "compare/colour_difference.hpp"
#include "io/image_input.hpp"
#include "test_support.hpp"

namespace stipple {
namespace {

// A 128 x 96 picture of hues left to right and light to dark top to bottom.
std::string writeColourPicture(testing::TempDir& dir) {
  constexpr int w = 128, h = 96;
  std::vector<float> pixels;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double hue = 6.0 * x / w, value = 1 - 0.7 * y / h;
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(std::fmod(hue + 2.0 * c, 6.0) - 3.0);  // 3 at the channel's own hue
        pixels.push_back(static_cast<float>(value * std::clamp(d - 1.0, 0.15, 1.0)));
      }
    }
  testing::writeImage(dir / "colours.png", w, h, 3, pixels);
  return dir / "colours.png";
}

TEST(ColourCompare, AnImageAgainstItselfHasNoError) {
  cv::Mat light(16, 16, CV_32FC3, cv::Scalar(0.2, 0.5, 0.7));
  const ColourError e = compareColours(light, light, 1.5);
  EXPECT_TRUE(std::isinf(e.psnr));
  EXPECT_NEAR(e.meanDeltaE, 0, 1e-9);
  EXPECT_NEAR(e.toneDeltaE, 0, 1e-9);
}

TEST(ColourCompare, GreyImagesHaveNoColourComparison) {
  testing::TempDir dir;
  testing::writeImage(dir / "grey.png", 16, 16, 3, std::vector<float>(16 * 16 * 3, 0.4f));
  EXPECT_TRUE(loadColourInput(dir / "grey.png", {}, 0).light.empty());
}

TEST(ColourCompare, HalftoneInksComposeAsInksOnPaper) {
  testing::TempDir dir;
  const std::string picture = writeColourPicture(dir);
  const std::vector<ImportanceMap> inks = loadColourInput(picture, {}, 0).rgbInks;  // cyan, magenta, yellow
  ASSERT_EQ(inks.size(), 3u);
  const cv::Mat on(1, 1, CV_32FC1, cv::Scalar(1)), off(1, 1, CV_32FC1, cv::Scalar(0));
  const cv::Vec3f green = composedHalftones({on, off, on}, inks).at<cv::Vec3f>(0, 0);
  EXPECT_NEAR(green[0], 0, 1e-6);
  EXPECT_NEAR(green[1], 1, 1e-6);
  EXPECT_NEAR(green[2], 0, 1e-6);
}

// Every method on a colourful picture: the colour comes back (a grey
// rendering of it is far off), the stipples use the points asked for, and
// cmyk, which lays four inks' dots, stays near rgb.
TEST(ColourCompare, ColourMethodsKeepThePicturesColour) {
  testing::TempDir dir;
  const ColourInput input = loadColourInput(writeColourPicture(dir), {}, 3000);
  ASSERT_FALSE(input.light.empty());
  ASSERT_EQ(input.cmykInks.size(), 4u);
  const std::vector<ColourRow> rows = runColourComparison(input, 1.5, 1);
  ASSERT_EQ(rows.size(), 4u);
  cv::Mat grey;
  cv::transform(input.light, grey, cv::Matx33f::all(1.0f / 3));
  const ColourError greyError = compareColours(input.light, grey, 1.5);
  for (const ColourRow& r : rows) {
    std::printf("%-13s marks %6zu  PSNR %.2f dB  mean dE2000 %.2f  mean colour dE2000 %.2f\n", r.name.c_str(), r.marks,
                r.error.psnr, r.error.meanDeltaE, r.error.toneDeltaE);
    EXPECT_LT(r.error.meanDeltaE, greyError.meanDeltaE / 2) << r.name;
    EXPECT_LT(r.error.toneDeltaE, 3) << r.name;
  }
  std::printf("grey rendering: mean dE2000 %.2f\n", greyError.meanDeltaE);
  EXPECT_EQ(rows[2].marks, 3000u);
  EXPECT_EQ(rows[3].marks, 3000u);
  EXPECT_LT(rows[0].error.meanDeltaE, rows[2].error.meanDeltaE) << "one mark per pixel per ink is finer";
  EXPECT_GT(rows[3].error.psnr, rows[2].error.psnr - 2) << "cmyk near rgb";
  // Black first, colour inks where it left the paper white: 0.4 dB behind rgb
  // here (each ink diffused alone lost 3-10 dB on photos, docs/colour.md).
  EXPECT_GT(rows[1].error.psnr, rows[0].error.psnr - 1) << "fs-cmyk near fs-rgb";
}

}  // namespace
}  // namespace stipple
