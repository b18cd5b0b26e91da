// Reading files into linear light (src/io/image_input.cpp), with files written by OpenImageIO.
#include "io/image_input.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <chrono>
#include <zlib.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>

#include "tests/test_support.hpp"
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
  writeImage(dir / "g.png", 2, 1, 1, {0.0f, 128 / 255.0f}, OIIO::TypeDesc::UINT8);
  const LinearImage image = readLinearImage(dir / "g.png");
  EXPECT_FALSE(image.floatingPoint);
  EXPECT_EQ(image.decoding, "sRGB");
  EXPECT_FLOAT_EQ(image.pixels.at<float>(0, 0), 0.0f);
  EXPECT_NEAR(image.pixels.at<float>(0, 1), srgbToLinear(128 / 255.0f), 1e-6f);
}

TEST(ImageInput, ReducesColourWhileReadingWhenAskedTo) {
  TempDir dir;
  writeImage(dir / "c.png", 1, 1, 3, {1.0f, 0.0f, 0.0f}, OIIO::TypeDesc::UINT8);
  const LinearImage colour = readLinearImage(dir / "c.png");
  EXPECT_EQ(colour.pixels.channels(), 3);
  ReadOptions reduce;
  reduce.luminanceWeights = std::array<float, 3>{0.25f, 0.5f, 0.25f};
  const LinearImage grey = readLinearImage(dir / "c.png", reduce);
  EXPECT_EQ(grey.pixels.channels(), 1);
  EXPECT_NEAR(grey.pixels.at<float>(0, 0), 0.25f, 1e-6f);
}

TEST(ImageInput, AlphaIsCompositedOverWhiteInLinearLight) {
  TempDir dir;
  // Black at half coverage, and a fully transparent black pixel.
  writeImage(dir / "a.png", 2, 1, 4, {0, 0, 0, 1, 0, 0, 0, 0}, OIIO::TypeDesc::UINT8);
  const LinearImage image = readLinearImage(dir / "a.png");
  ASSERT_EQ(image.pixels.channels(), 3);
  EXPECT_NEAR(image.pixels.at<cv::Vec3f>(0, 0)[1], 0.0f, 1e-6f);
  EXPECT_NEAR(image.pixels.at<cv::Vec3f>(0, 1)[1], 1.0f, 1e-6f);
  writeImage(dir / "h.png", 1, 1, 2, {0, 128 / 255.0f}, OIIO::TypeDesc::UINT8);  // grey + alpha
  EXPECT_NEAR(readLinearImage(dir / "h.png").pixels.at<float>(0, 0), 1 - 128 / 255.0f, 1e-6f);
}

TEST(ImageInput, SixteenBitTiffIsSrgbDecodedAtFullPrecision) {
  TempDir dir;
  writeImage(dir / "s.tif", 1, 1, 1, {30000 / 65535.0f}, OIIO::TypeDesc::UINT16);
  EXPECT_NEAR(readLinearImage(dir / "s.tif").pixels.at<float>(0, 0), srgbToLinear(30000 / 65535.0f), 1e-6f);
}

TEST(ImageInput, FloatFilesAreTakenAsLinear) {
  TempDir dir;
  writeImage(dir / "f.exr", 2, 1, 1, {0.5f, 7.0f}, OIIO::TypeDesc::FLOAT);
  const LinearImage image = readLinearImage(dir / "f.exr");
  EXPECT_TRUE(image.floatingPoint);
  EXPECT_FLOAT_EQ(image.pixels.at<float>(0, 0), 0.5f);
  EXPECT_FLOAT_EQ(image.peak, 7.0f);
}

TEST(ImageInput, BadFloatsAreCountedLocatedAndReplacedByTheRule) {
  TempDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  writeImage(dir / "bad.exr", 4, 2, 1, {0.5f, nan, 4.0f, -inf, -2.0f, inf, nan, 0.25f}, OIIO::TypeDesc::FLOAT);
  const LinearImage image = readLinearImage(dir / "bad.exr");
  EXPECT_FLOAT_EQ(image.pixels.at<float>(0, 1), 0.0f);  // NaN -> 0
  EXPECT_FLOAT_EQ(image.pixels.at<float>(1, 1), 4.0f);  // +Inf -> largest finite
  EXPECT_FLOAT_EQ(image.pixels.at<float>(1, 0), 0.0f);  // negative -> 0
  EXPECT_FLOAT_EQ(image.pixels.at<float>(0, 3), 0.0f);  // -Inf -> 0
  EXPECT_FLOAT_EQ(image.pixels.at<float>(0, 2), 4.0f);
  EXPECT_FLOAT_EQ(image.pixels.at<float>(1, 3), 0.25f);
  ASSERT_EQ(image.warnings.size(), 1u) << "one line per file";
  const std::string& w = image.warnings[0];
  EXPECT_EQ(w.find('\n'), std::string::npos);
  EXPECT_NE(w.find("2 NaN (first at x=1, y=0) set to 0"), std::string::npos) << w;
  EXPECT_NE(w.find("1 +Inf (first at x=1, y=1) set to 4, the largest finite value"), std::string::npos) << w;
  EXPECT_NE(w.find("1 -Inf (first at x=3, y=0) set to 0"), std::string::npos) << w;
  EXPECT_NE(w.find("1 negative (first at x=0, y=1) set to 0"), std::string::npos) << w;
}

// "The largest finite value" is one value over all colour channels (a repaired pixel
// stays neutral), not the largest of its own channel; alpha +Inf is full coverage.
TEST(ImageInput, InfinityTakesTheLargestValueOverAllColourChannels) {
  TempDir dir;
  const float inf = std::numeric_limits<float>::infinity();
  writeImage(dir / "rgb.exr", 2, 1, 3, {inf, 0.5f, 0.5f, 0.25f, 6.0f, 0.5f}, OIIO::TypeDesc::FLOAT);
  const cv::Vec3f repaired = readLinearImage(dir / "rgb.exr").pixels.at<cv::Vec3f>(0, 0);
  EXPECT_FLOAT_EQ(repaired[0], 6.0f);  // the red channel's own largest would be 0.25
  EXPECT_FLOAT_EQ(repaired[1], 0.5f);
  auto out = OIIO::ImageOutput::create(dir / "a.exr");
  OIIO::ImageSpec spec(2, 1, 2, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"Y", "A"};
  spec.alpha_channel = 1;
  const float pixels[4] = {0.5f, inf, 0.5f, 0.5f};  // associated alpha, as OpenEXR defines it
  ASSERT_TRUE(out->open(dir / "a.exr", spec) && out->write_image(OIIO::TypeDesc::FLOAT, pixels) && out->close());
  const LinearImage alpha = readLinearImage(dir / "a.exr");
  EXPECT_FLOAT_EQ(alpha.pixels.at<float>(0, 0), 0.5f);  // opaque: no white mixed in
  EXPECT_FLOAT_EQ(alpha.pixels.at<float>(0, 1), 1.0f);  // 0.5 + (1 - 0.5)
}

TEST(ImageInput, IntegerFilesTaggedLinearOrGammaAreDecodedSo) {
  TempDir dir;
  const auto write = [&](const std::string& name, const std::string& colorSpace, float gamma) {
    auto out = OIIO::ImageOutput::create(dir / name);
    OIIO::ImageSpec spec(1, 1, 1, OIIO::TypeDesc::UINT16);
    spec.attribute("oiio:ColorSpace", colorSpace);
    if (gamma > 0) spec.attribute("oiio:Gamma", gamma);
    const float v = 0.5f;
    EXPECT_TRUE(out->open(dir / name, spec) && out->write_image(OIIO::TypeDesc::FLOAT, &v) && out->close());
    return (dir / name);
  };
  const float half = 32768 / 65535.0f;
  // A PNG gAMA chunk of 1.0, as OpenImageIO writes and reports it ("linear", oiio:Gamma 1).
  const LinearImage linear = readLinearImage(write("linear.png", "linear", 0));
  EXPECT_EQ(linear.decoding, "linear");
  EXPECT_FLOAT_EQ(linear.pixels.at<float>(0, 0), half);
  EXPECT_EQ(readLinearImage(write("upper.png", "Linear", 0)).decoding, "linear");
  EXPECT_EQ(readLinearImage(write("scene.png", "scene_linear", 0)).decoding, "linear");
  const LinearImage gamma = readLinearImage(write("gamma.png", "Gamma2.2", 2.2f));
  EXPECT_EQ(gamma.decoding, "gamma 2.2");
  EXPECT_NEAR(gamma.pixels.at<float>(0, 0), std::pow(half, 2.2f), 1e-6f);
  const LinearImage srgb = readLinearImage(write("srgb.png", "sRGB", 0));
  EXPECT_EQ(srgb.decoding, "sRGB");
  EXPECT_NEAR(srgb.pixels.at<float>(0, 0), srgbToLinear(half), 1e-6f);
}

// A CMYK TIFF without an InkSet tag (as OpenImageIO writes one) comes as four raw
// inks; the fourth is black ink, not alpha, and the inks become RGB before decoding.
TEST(ImageInput, RawCmykTiffInksAreTurnedIntoRgb) {
  TempDir dir;
  {  // OpenImageIO writes CMYK TIFF with 8 bits whatever it is asked
    const OIIO::TypeDesc type = OIIO::TypeDesc::UINT8;
    const std::string path = (dir / "cmyk.tif");
    auto out = OIIO::ImageOutput::create(path);
    OIIO::ImageSpec spec(3, 1, 4, type);
    spec.attribute("tiff:ColorSpace", "CMYK");
    const std::vector<float> inks{1, 0, 0, 0,  0, 0, 0, 0.5f,  0, 0, 0, 0};  // cyan, half black, paper
    ASSERT_TRUE(out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, inks.data()) && out->close());
    const LinearImage image = readLinearImage(path);
    ASSERT_EQ(image.pixels.channels(), 3);
    const float halfBlack = srgbToLinear(0.5f);  // up to one code value off: OpenImageIO rounds 0.5 * max
    const float codeValue = 0.0025f;
    const auto at = [&](int x, int c) { return image.pixels.at<cv::Vec3f>(0, x)[c]; };
    EXPECT_FLOAT_EQ(at(0, 0), 0.0f) << "cyan ink takes the red";
    EXPECT_FLOAT_EQ(at(0, 1), 1.0f);
    EXPECT_FLOAT_EQ(at(0, 2), 1.0f);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(at(1, c), halfBlack, codeValue) << "black ink is not alpha";
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(at(2, c), 1.0f) << "no ink is white paper";
  }
}

// A TIFF cannot say it is linear (OpenImageIO 2.4 reports no colour space for it):
// the user's --input-transfer overrules the sRGB default, and a file's own tag too.
TEST(ImageInput, TheUsersTransferOverrulesTheFile) {
  TempDir dir;
  const float v = 30000 / 65535.0f;
  writeImage(dir / "scan.tif", 1, 1, 1, {v}, OIIO::TypeDesc::UINT16);
  const auto read = [&](const std::string& path, const std::string& transfer) {
    ReadOptions options;
    options.transfer = parseInputTransfer(transfer);
    return readLinearImage(path, options);
  };
  EXPECT_NEAR(read(dir / "scan.tif", "auto").pixels.at<float>(0, 0), srgbToLinear(v), 1e-6f);
  const LinearImage linear = read(dir / "scan.tif", "linear");
  EXPECT_EQ(linear.decoding, "linear");
  EXPECT_FLOAT_EQ(linear.pixels.at<float>(0, 0), v);
  EXPECT_NEAR(read(dir / "scan.tif", "1.8").pixels.at<float>(0, 0), std::pow(v, 1.8f), 1e-6f);
  // A PNG tagged linear, read as sRGB because the user says its tag is wrong.
  auto out = OIIO::ImageOutput::create(dir / "tagged.png");
  OIIO::ImageSpec spec(1, 1, 1, OIIO::TypeDesc::UINT16);
  spec.attribute("oiio:ColorSpace", "linear");
  ASSERT_TRUE(out->open(dir / "tagged.png", spec) && out->write_image(OIIO::TypeDesc::FLOAT, &v) && out->close());
  EXPECT_FLOAT_EQ(read(dir / "tagged.png", "auto").pixels.at<float>(0, 0), 30000 / 65535.0f);
  EXPECT_NEAR(read(dir / "tagged.png", "SRGB").pixels.at<float>(0, 0), srgbToLinear(v), 1e-6f);
  // Float files are linear light whatever is asked.
  writeImage(dir / "f.exr", 1, 1, 1, {0.5f}, OIIO::TypeDesc::FLOAT);
  EXPECT_FLOAT_EQ(read(dir / "f.exr", "srgb").pixels.at<float>(0, 0), 0.5f);
}

TEST(ImageInput, ABadTransferIsAUserErrorNamingIt) {
  for (const char* bad : {"", "rgb", "0", "-2.2", "2.2x", "11", "nan"}) {
    try {
      parseInputTransfer(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos) << e.what();
    }
  }
}

// File pixels (x, y) of a 3x2 image hold x + 10 y; each EXIF orientation puts them
// where a viewer shows them (the tables are the EXIF definitions, written out).
TEST(ImageInput, EveryOrientationIsApplied) {
  const std::vector<std::vector<std::vector<float>>> shown{
      {{0, 1, 2}, {10, 11, 12}},     // 1: as stored
      {{2, 1, 0}, {12, 11, 10}},     // 2: mirrored left-right
      {{12, 11, 10}, {2, 1, 0}},     // 3: rotated 180
      {{10, 11, 12}, {0, 1, 2}},     // 4: mirrored top-bottom
      {{0, 10}, {1, 11}, {2, 12}},   // 5: transposed
      {{10, 0}, {11, 1}, {12, 2}},   // 6: rotated 90 clockwise
      {{12, 2}, {11, 1}, {10, 0}},   // 7: transversed
      {{2, 12}, {1, 11}, {0, 10}}};  // 8: rotated 90 counter-clockwise
  TempDir dir;
  for (const OIIO::TypeDesc type : {OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::UINT8}) {
    const float scale = type == OIIO::TypeDesc::FLOAT ? 1.0f : 1 / 255.0f;
    const std::vector<float> v{0, scale, 2 * scale, 10 * scale, 11 * scale, 12 * scale};
    for (int orientation = 1; orientation <= 8; ++orientation) {
      const std::string path = (dir / std::to_string(orientation) + ".tif");
      writeImage(path, 3, 2, 1, v, type, {{"Orientation", orientation}});
      const LinearImage image = readLinearImage(path);
      EXPECT_EQ(image.orientation, orientation);
      const auto& expected = shown[orientation - 1];
      ASSERT_EQ(image.pixels.rows, static_cast<int>(expected.size())) << orientation;
      ASSERT_EQ(image.pixels.cols, static_cast<int>(expected[0].size())) << orientation;
      for (int y = 0; y < image.pixels.rows; ++y)
        for (int x = 0; x < image.pixels.cols; ++x) {
          const float stored = expected[y][x] * scale;
          const float want = type == OIIO::TypeDesc::FLOAT ? stored : srgbToLinear(stored);
          EXPECT_NEAR(image.pixels.at<float>(y, x), want, 1e-6f) << "orientation " << orientation << " at " << x << ","
                                                                  << y;
        }
    }
  }
}

// Files taller than one 64-row strip: each strip lands where the orientation shows
// it, and a repaired +Inf pixel too (it is composed after the last strip).
TEST(ImageInput, OrientationPlacesEveryStripOfATallImage) {
  TempDir dir;
  const int w = 5, h = 150;
  std::vector<float> v(w * h);
  for (int i = 0; i < w * h; ++i) v[i] = static_cast<float>(i % 251) / 251;
  v[137 * w + 3] = std::numeric_limits<float>::infinity();
  writeImage(dir / "o1.exr", w, h, 1, v, OIIO::TypeDesc::FLOAT, {{"Orientation", 1}});
  const cv::Mat upright = readLinearImage(dir / "o1.exr").pixels;
  EXPECT_FLOAT_EQ(upright.at<float>(137, 3), 250.0f / 251);
  for (int orientation = 2; orientation <= 8; ++orientation) {
    const std::string path = (dir / std::to_string(orientation) + ".exr");
    writeImage(path, w, h, 1, v, OIIO::TypeDesc::FLOAT, {{"Orientation", orientation}});
    EXPECT_EQ(cv::norm(readLinearImage(path).pixels, orientedForDisplay(upright, orientation), cv::NORM_INF), 0)
        << orientation;
  }
}

// A tiled copy of `samples` (tiles of 16 x 16, which do not divide 70 x 45).
void writeTiled(const std::string& path, int w, int h, int channels, OIIO::TypeDesc format,
                const std::vector<float>& samples, int orientation) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->supports("tiles")) << path;
  OIIO::ImageSpec spec(w, h, channels, format);
  spec.tile_width = spec.tile_height = 16;
  spec.attribute("Orientation", orientation);
  ASSERT_TRUE(out->open(path, spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, samples.data())) << out->geterror();
  ASSERT_TRUE(out->close());
}

// Tiled TIFF and EXR (OpenImageIO 2.4 died of SIGFPE reading them by scanlines) give the
// pixels of the same file untiled: 8, 16 and 32 bits, every orientation, whole and
// through a leading crop, which reads only the tiles under it.
TEST(ImageInput, TiledFilesReadAsTheirUntiledTwin) {
  TempDir dir;
  const int w = 70, h = 45, channels = 3;
  std::vector<float> v(static_cast<size_t>(w) * h * channels);
  for (size_t i = 0; i < v.size(); ++i) v[i] = static_cast<float>((i * 7919) % 1000) / 999;
  const std::vector<std::pair<std::string, OIIO::TypeDesc>> kinds{
      {"tif", OIIO::TypeDesc::UINT8}, {"tif", OIIO::TypeDesc::UINT16}, {"tif", OIIO::TypeDesc::FLOAT},
      {"exr", OIIO::TypeDesc::HALF},  {"exr", OIIO::TypeDesc::FLOAT}};
  ReadOptions cropped;
  cropped.region = [](cv::Size, bool) { return cv::Rect(7, 5, 30, 20); };
  for (const auto& [ext, type] : kinds)
    for (int orientation = 1; orientation <= 8; ++orientation) {
      const std::string name = ext + std::string(type.c_str()) + "-" + std::to_string(orientation);
      const std::string flat = (dir / name + "." + ext), tiled = (dir / name + "-tiled." + ext);
      writeImage(flat, w, h, channels, v, type, {{"Orientation", orientation}});
      writeTiled(tiled, w, h, channels, type, v, orientation);
      OIIO::ImageSpec config;
      ASSERT_GT(OIIO::ImageInput::open(tiled, &config)->spec().tile_width, 0) << name;
      for (const ReadOptions& options : {ReadOptions{}, cropped}) {
        const LinearImage a = readLinearImage(flat, options), b = readLinearImage(tiled, options);
        ASSERT_EQ(a.pixels.size(), b.pixels.size()) << name;
        EXPECT_EQ(b.orientation, orientation) << name;
        EXPECT_EQ(cv::norm(a.pixels, b.pixels, cv::NORM_INF), 0) << name << (options.region ? " cropped" : "");
      }
    }
}

TEST(ImageInput, DamagedTiledTiffIsAUserError) {
  TempDir dir;
  std::vector<float> v(64 * 64, 0.5f);
  for (size_t i = 0; i < v.size(); ++i) v[i] = static_cast<float>(i % 97) / 96;
  writeTiled(dir / "t.tif", 64, 64, 1, OIIO::TypeDesc::UINT8, v, 1);
  std::string bytes;
  {
    std::ifstream in(dir / "t.tif", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  for (const size_t at : {bytes.size() / 3, bytes.size() / 2}) {
    std::string damaged = bytes;  // compressed tile data overwritten, the directory intact
    for (size_t i = at; i < at + 64; ++i) damaged[i] = static_cast<char>(0xff);
    std::ofstream(dir / "bad.tif", std::ios::binary) << damaged;
    EXPECT_THROW(readLinearImage(dir / "bad.tif"), UserError) << at;
    std::ofstream(dir / "cut.tif", std::ios::binary) << bytes.substr(0, at);
    EXPECT_THROW(readLinearImage(dir / "cut.tif"), UserError) << at;
  }
}

// Extra channels are neither colour nor alpha: an EXR depth channel of 0.25 must not
// make the picture a quarter opaque.
TEST(ImageInput, ExtraChannelsAreNotTakenForAlpha) {
  TempDir dir;
  auto out = OIIO::ImageOutput::create(dir / "z.exr");
  OIIO::ImageSpec spec(1, 1, 4, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"R", "G", "B", "Z"};
  spec.alpha_channel = -1;
  spec.z_channel = 3;
  const float pixel[4] = {0.2f, 0.2f, 0.2f, 0.25f};
  ASSERT_TRUE(out->open(dir / "z.exr", spec) && out->write_image(OIIO::TypeDesc::FLOAT, pixel) && out->close());
  EXPECT_FLOAT_EQ(readLinearImage(dir / "z.exr").pixels.at<cv::Vec3f>(0, 0)[0], 0.2f);
}

// OpenImageIO's GIF reader reports alpha as channel 4 of 4; reading "channel 4" took
// the next pixel's red for alpha.
TEST(ImageInput, GifIsReadWithItsAlpha) {
  TempDir dir;
  writeImage(dir / "g.gif", 3, 1, 3, {0, 0, 0, 1, 1, 1, 0, 0, 0}, OIIO::TypeDesc::UINT8);
  const LinearImage image = readLinearImage(dir / "g.gif");
  ASSERT_EQ(image.pixels.channels(), 3);
  EXPECT_FLOAT_EQ(image.pixels.at<cv::Vec3f>(0, 0)[0], 0.0f);
  EXPECT_FLOAT_EQ(image.pixels.at<cv::Vec3f>(0, 1)[0], 1.0f);
  EXPECT_FLOAT_EQ(image.pixels.at<cv::Vec3f>(0, 2)[0], 0.0f);
}

// A palette PNG, built chunk by chunk (OpenImageIO writes none): 8-bit indices into
// `palette` (RGB triples), with `alpha` per entry (a tRNS chunk) when not empty.
std::string palettePng(const std::vector<uint8_t>& indices, const std::vector<uint8_t>& palette,
                       const std::vector<uint8_t>& alpha) {
  std::string png("\x89PNG\r\n\x1a\n", 8);
  const auto chunk = [&](const char* type, const std::vector<uint8_t>& data) {
    const auto be32 = [&](uint32_t v) { for (int s = 24; s >= 0; s -= 8) png += static_cast<char>(v >> s & 0xff); };
    be32(static_cast<uint32_t>(data.size()));
    std::vector<uint8_t> body(type, type + 4);
    body.insert(body.end(), data.begin(), data.end());
    png.append(body.begin(), body.end());
    be32(static_cast<uint32_t>(crc32(0, body.data(), static_cast<uInt>(body.size()))));
  };
  const uint8_t width = static_cast<uint8_t>(indices.size());
  chunk("IHDR", {0, 0, 0, width, 0, 0, 0, 1, 8, 3, 0, 0, 0});  // one row, 8-bit, colour type 3 (palette)
  chunk("PLTE", palette);
  if (!alpha.empty()) chunk("tRNS", alpha);
  std::vector<uint8_t> row{0};  // filter type 0
  row.insert(row.end(), indices.begin(), indices.end());
  std::vector<uint8_t> packed(compressBound(static_cast<uLong>(row.size())));
  uLongf size = static_cast<uLongf>(packed.size());
  compress(packed.data(), &size, row.data(), static_cast<uLong>(row.size()));
  packed.resize(size);
  chunk("IDAT", packed);
  chunk("IEND", {});
  return png;
}

TEST(ImageInput, PaletteFilesAreExpandedAndDecoded) {
  TempDir dir;
  // black, red, mid grey, white; index 3 (white) twice.
  const std::vector<uint8_t> palette{0, 0, 0, 255, 0, 0, 128, 128, 128, 255, 255, 255};
  std::ofstream(dir / "p.png", std::ios::binary) << palettePng({0, 1, 2, 3}, palette, {});
  const LinearImage image = readLinearImage(dir / "p.png");
  ASSERT_EQ(image.pixels.cols, 4);
  ASSERT_EQ(image.pixels.channels(), 3);
  EXPECT_EQ(image.pixels.at<cv::Vec3f>(0, 0), cv::Vec3f(0, 0, 0));
  EXPECT_EQ(image.pixels.at<cv::Vec3f>(0, 1), cv::Vec3f(1, 0, 0));
  EXPECT_NEAR(image.pixels.at<cv::Vec3f>(0, 2)[1], srgbToLinear(128 / 255.0f), 1e-6f);
  EXPECT_EQ(image.pixels.at<cv::Vec3f>(0, 3), cv::Vec3f(1, 1, 1));
  // Entry 0 (black) fully transparent through tRNS: paper, so white.
  std::ofstream(dir / "t.png", std::ios::binary) << palettePng({0, 1}, palette, {0, 255});
  const LinearImage transparent = readLinearImage(dir / "t.png");
  EXPECT_EQ(transparent.pixels.at<cv::Vec3f>(0, 0), cv::Vec3f(1, 1, 1));
  EXPECT_EQ(transparent.pixels.at<cv::Vec3f>(0, 1), cv::Vec3f(1, 0, 0));
}

// The message names the file and the problem (tested for one line in cli_test).
void expectUserError(const std::string& path, const std::string& problem) {
  try {
    readLinearImage(path);
    ADD_FAILURE() << path << ": no error";
  } catch (const UserError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(ImageInput, MissingEmptyTruncatedAndNonImageFilesAreUserErrors) {
  TempDir dir;
  expectUserError(dir / "missing.png", "no such file");
  std::ofstream(dir / "junk.png") << "not an image";
  expectUserError(dir / "junk.png", "not a readable image");
  std::ofstream(dir / "empty.png").flush();
  expectUserError(dir / "empty.png", "empty file");
  std::filesystem::create_directory(dir / "folder.png");
  expectUserError(dir / "folder.png", "folder");
  // Noise does not compress: cutting off the last quarter cuts the pixel data.
  std::vector<float> noise(96 * 96 * 3);
  cv::Mat(1, static_cast<int>(noise.size()), CV_32F, noise.data()) = testing::randomMap(static_cast<int>(noise.size()), 1);
  for (const std::string name : {"noise.png", "noise.jpg"}) {
    writeImage(dir / name, 96, 96, 3, noise, OIIO::TypeDesc::UINT8);
    std::ifstream in(dir / name, std::ios::binary);
    const std::string whole((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir / "cut-" + name, std::ios::binary) << whole.substr(0, whole.size() * 3 / 4);
    // OpenImageIO's JPEG reader decodes while opening; its own words name the problem.
    expectUserError(dir / "cut-" + name, name == "noise.png" ? "truncated or corrupt" : "Premature end of JPEG file");
  }
}

// The size as displayed from the header alone: a file cut in its pixel data still gives
// it, by the binary's PNG and JPEG readers and by OpenImageIO (a TIFF, turned by its
// orientation); a named pipe is refused at once, not read.
TEST(ImageInput, DisplayedSizeIsReadFromTheHeaderAlone) {
  TempDir dir;
  std::vector<float> noise(96 * 64 * 3);  // does not compress: the pixel data is most of each file
  uint32_t state = 7;
  for (float& v : noise) v = static_cast<float>((state = state * 1664525u + 1013904223u) >> 8) / 16777216.0f;
  writeImage(dir / "plain.png", 96, 64, 3, noise);
  writeImage(dir / "plain.jpg", 96, 64, 3, noise);
  writeImage(dir / "turned.tif", 96, 64, 3, noise, OIIO::TypeDesc::UINT8, {{"Orientation", 8}});
  for (const auto& [name, shown] : {std::pair{"plain.png", cv::Size(96, 64)}, std::pair{"plain.jpg", cv::Size(96, 64)},
                                    std::pair{"turned.tif", cv::Size(64, 96)}}) {
    EXPECT_EQ(readDisplayedSize(dir / name), shown) << name;
    const std::string whole = testing::readFile(dir / name), cut = dir / ("cut-" + std::string(name));
    std::ofstream(cut, std::ios::binary) << whole.substr(0, whole.size() * 3 / 4);
    EXPECT_THROW(readLinearImage(cut), UserError) << cut;
    EXPECT_EQ(readDisplayedSize(cut), shown) << cut;
  }
  EXPECT_THROW(readDisplayedSize(dir / "missing.png"), UserError);
  ASSERT_EQ(mkfifo((dir / "pipe.png").c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(readDisplayedSize(dir / "pipe.png"), UserError);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));  // no writer was waited for
}

// OpenEXR 3.1 allocated and cleared what a header attribute claims (2 GB, 15 s for the
// fuzzer's 1 KB file): the header is checked against the file's size first.
TEST(ImageInput, ExrHeaderClaimingMoreThanTheFileIsRefusedQuickly) {
  const std::string finding = std::string(STIPPLE_SOURCE_DIR) + "/fuzz/findings/exr-header-string-size";
  const auto start = std::chrono::steady_clock::now();
  expectUserError(finding, "damaged OpenEXR header: attribute");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  // Good files, scanline and tiled, single part, pass the check unchanged.
  TempDir dir;
  std::vector<float> ramp(20 * 10 * 3);
  for (size_t i = 0; i < ramp.size(); ++i) ramp[i] = static_cast<float>(i) / ramp.size();
  writeImage(dir / "f.exr", 20, 10, 3, ramp, OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(readLinearImage(dir / "f.exr").pixels.size(), cv::Size(20, 10));
  EXPECT_EQ(readLinearImage(std::string(STIPPLE_SOURCE_DIR) + "/fuzz/corpus/image_input_fuzz/tiled-half.exr").pixels.size(),
            cv::Size(9, 7));
}

}  // namespace
}  // namespace stipple
