// Reading files into linear light (src/io/image_input.cpp), with files written by OpenImageIO.
#include "io/image_input.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "tests/filter_test_support.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {
using testing::TempDir;
using testing::writeImage;

TEST(SrgbDecoding, HalfDecodesToAbout0214) {
  EXPECT_NEAR(srgbToLinear(0.5f), 0.214f, 5e-4f);
  EXPECT_FLOAT_EQ(srgbToLinear(0.0f), 0.0f);
  EXPECT_NEAR(srgbToLinear(1.0f), 1.0f, 1e-6f);
  EXPECT_NEAR(srgbToLinear(0.04f), 0.04f / 12.92f, 1e-7f);  // the linear toe
}

TEST(ImageInput, EightBitGreyIsSrgbDecoded) {
  TempDir dir;
  writeImage(dir.file("g.png"), 2, 1, 1, OIIO::TypeDesc::UINT8, {0.0f, 128 / 255.0f});
  const LinearImage image = readLinearImage(dir.file("g.png"));
  EXPECT_FALSE(image.floatingPoint);
  EXPECT_EQ(image.decoding, "sRGB");
  EXPECT_FLOAT_EQ(image.pixels.at<float>(0, 0), 0.0f);
  EXPECT_NEAR(image.pixels.at<float>(0, 1), srgbToLinear(128 / 255.0f), 1e-6f);
}

TEST(ImageInput, ReducesColourWhileReadingWhenAskedTo) {
  TempDir dir;
  writeImage(dir.file("c.png"), 1, 1, 3, OIIO::TypeDesc::UINT8, {1.0f, 0.0f, 0.0f});
  const LinearImage colour = readLinearImage(dir.file("c.png"));
  EXPECT_EQ(colour.pixels.channels(), 3);
  ReadOptions reduce;
  reduce.luminanceWeights = std::array<float, 3>{0.25f, 0.5f, 0.25f};
  const LinearImage grey = readLinearImage(dir.file("c.png"), reduce);
  EXPECT_EQ(grey.pixels.channels(), 1);
  EXPECT_NEAR(grey.pixels.at<float>(0, 0), 0.25f, 1e-6f);
}

TEST(ImageInput, AlphaIsCompositedOverWhiteInLinearLight) {
  TempDir dir;
  // Black at half coverage, and a fully transparent black pixel.
  writeImage(dir.file("a.png"), 2, 1, 4, OIIO::TypeDesc::UINT8, {0, 0, 0, 1, 0, 0, 0, 0});
  const LinearImage image = readLinearImage(dir.file("a.png"));
  ASSERT_EQ(image.pixels.channels(), 3);
  EXPECT_NEAR(image.pixels.at<cv::Vec3f>(0, 0)[1], 0.0f, 1e-6f);
  EXPECT_NEAR(image.pixels.at<cv::Vec3f>(0, 1)[1], 1.0f, 1e-6f);
  writeImage(dir.file("h.png"), 1, 1, 2, OIIO::TypeDesc::UINT8, {0, 128 / 255.0f});  // grey + alpha
  EXPECT_NEAR(readLinearImage(dir.file("h.png")).pixels.at<float>(0, 0), 1 - 128 / 255.0f, 1e-6f);
}

TEST(ImageInput, SixteenBitTiffIsSrgbDecodedAtFullPrecision) {
  TempDir dir;
  writeImage(dir.file("s.tif"), 1, 1, 1, OIIO::TypeDesc::UINT16, {30000 / 65535.0f});
  EXPECT_NEAR(readLinearImage(dir.file("s.tif")).pixels.at<float>(0, 0), srgbToLinear(30000 / 65535.0f), 1e-6f);
}

TEST(ImageInput, FloatFilesAreTakenAsLinear) {
  TempDir dir;
  writeImage(dir.file("f.exr"), 2, 1, 1, OIIO::TypeDesc::FLOAT, {0.5f, 7.0f});
  const LinearImage image = readLinearImage(dir.file("f.exr"));
  EXPECT_TRUE(image.floatingPoint);
  EXPECT_FLOAT_EQ(image.pixels.at<float>(0, 0), 0.5f);
  EXPECT_FLOAT_EQ(image.peak, 7.0f);
}

TEST(ImageInput, BadFloatsAreCountedLocatedAndReplacedByTheRule) {
  TempDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  writeImage(dir.file("bad.exr"), 3, 2, 1, OIIO::TypeDesc::FLOAT, {0.5f, nan, 4.0f, -2.0f, inf, nan});
  const LinearImage image = readLinearImage(dir.file("bad.exr"));
  EXPECT_FLOAT_EQ(image.pixels.at<float>(0, 1), 0.0f);  // NaN -> 0
  EXPECT_FLOAT_EQ(image.pixels.at<float>(1, 1), 4.0f);  // +Inf -> largest finite
  EXPECT_FLOAT_EQ(image.pixels.at<float>(1, 0), 0.0f);  // negative -> 0
  EXPECT_FLOAT_EQ(image.pixels.at<float>(0, 2), 4.0f);
  ASSERT_EQ(image.warnings.size(), 3u);
  EXPECT_NE(image.warnings[0].find("2 NaN values (first at x=1, y=0)"), std::string::npos) << image.warnings[0];
  EXPECT_NE(image.warnings[1].find("1 +Inf values (first at x=1, y=1)"), std::string::npos) << image.warnings[1];
  EXPECT_NE(image.warnings[2].find("1 negative values (first at x=0, y=1)"), std::string::npos) << image.warnings[2];
  for (const std::string& w : image.warnings) EXPECT_EQ(w.find('\n'), std::string::npos);
}

// File pixels (x, y) of a 3x2 image hold x + 10 y; each EXIF orientation puts them
// where a viewer shows them.
TEST(ImageInput, OrientationIsApplied) {
  TempDir dir;
  const std::vector<float> v{0, 1, 2, 10, 11, 12};
  const auto read = [&](int orientation) {
    const std::string path = dir.file("o" + std::to_string(orientation) + ".tif");
    writeImage(path, 3, 2, 1, OIIO::TypeDesc::FLOAT, v, {{"Orientation", orientation}});
    return readLinearImage(path).pixels;
  };
  const cv::Mat normal = read(1), rotated = read(6), mirrored = read(2), rotated180 = read(3), ccw = read(8);
  EXPECT_EQ(normal.cols, 3);
  ASSERT_EQ(rotated.cols, 2);
  ASSERT_EQ(rotated.rows, 3);
  // Orientation 6: the file's left column is the displayed top row, its bottom row is the left.
  EXPECT_FLOAT_EQ(rotated.at<float>(0, 0), 10);
  EXPECT_FLOAT_EQ(rotated.at<float>(0, 1), 0);
  EXPECT_FLOAT_EQ(rotated.at<float>(2, 1), 2);
  EXPECT_FLOAT_EQ(mirrored.at<float>(0, 0), 2);
  EXPECT_FLOAT_EQ(rotated180.at<float>(0, 0), 12);
  EXPECT_FLOAT_EQ(ccw.at<float>(0, 0), 2);
  EXPECT_FLOAT_EQ(ccw.at<float>(2, 1), 10);
}

TEST(ImageInput, PaletteFilesAreExpanded) {
  const std::string path = "/usr/lib/python3/dist-packages/skimage/data/palette_color.png";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no skimage data";
  const LinearImage image = readLinearImage(path);
  EXPECT_GT(image.pixels.cols, 0);
  double lo = 0, hi = 0;
  cv::minMaxLoc(image.pixels.reshape(1), &lo, &hi);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
}

TEST(ImageInput, MissingAndUnreadableFilesAreUserErrors) {
  TempDir dir;
  EXPECT_THROW(readLinearImage(dir.file("missing.png")), UserError);
  std::ofstream(dir.file("junk.png")) << "not an image";
  EXPECT_THROW(readLinearImage(dir.file("junk.png")), UserError);
}

}  // namespace
}  // namespace stipple
