// The PNG and JPEG readers in the binary (src/io/direct_readers.hpp) against the
// OpenImageIO reader of the image module, on the same files: the same pixels and the
// same report, or declined (and then read by OpenImageIO, as readLinearImage does).
#include "io/direct_readers.hpp"

#include <gtest/gtest.h>
#include <lcms2.h>
#include <png.h>
// jpeglib.h needs FILE and size_t first.
#include <cstdio>
#include <jpeglib.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "io/image_codec.hpp"
#include "tests/test_support.hpp"
#include "util/error.hpp"
#include "util/pixel_limit.hpp"

namespace stipple {
namespace {
using testing::TempDir;

// One PNG written through libpng: `bits` per sample of `colorType`, samples given as
// integers (palette: indices), with the chunks `extra` adds before the pixels.
void writePng(const std::string& path, int w, int h, int colorType, int bits, const std::vector<int>& samples,
              const std::function<void(png_structp, png_infop)>& extra = {}, bool interlaced = false) {
  FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, file);
  png_set_IHDR(png, info, w, h, bits, colorType, interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (extra) extra(png, info);
  png_write_info(png, info);
  if (bits < 8) png_set_packing(png);
  const int perPixel = static_cast<int>(samples.size()) / (w * h);
  std::vector<std::vector<unsigned char>> rows(h);
  for (int y = 0; y < h; ++y) {
    for (int i = 0; i < w * perPixel; ++i) {
      const int v = samples[static_cast<size_t>(y) * w * perPixel + i];
      if (bits == 16) rows[y].push_back(static_cast<unsigned char>(v >> 8));
      rows[y].push_back(static_cast<unsigned char>(v & 0xff));
    }
  }
  std::vector<png_bytep> pointers;
  for (auto& r : rows) pointers.push_back(r.data());
  png_write_image(png, pointers.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
}

// An Exif APP1 segment, little-endian: IFD0 with Orientation `orientation` (none if 0)
// and, when `colorSpace` is not 0, an Exif IFD with that ColorSpace.
std::vector<unsigned char> exifSegment(int orientation, int colorSpace) {
  std::vector<unsigned char> s{'E', 'x', 'i', 'f', 0, 0, 'I', 'I', 42, 0, 8, 0, 0, 0};
  auto u16 = [&](unsigned v) { s.insert(s.end(), {static_cast<unsigned char>(v), static_cast<unsigned char>(v >> 8)}); };
  auto u32 = [&](unsigned v) { u16(v & 0xffff), u16(v >> 16); };
  auto entry = [&](unsigned tag, unsigned type, unsigned value) { u16(tag), u16(type), u32(1), u32(value); };
  const unsigned entries = (orientation ? 1 : 0) + (colorSpace ? 1 : 0);
  u16(entries);
  if (orientation) entry(0x0112, 3, static_cast<unsigned>(orientation));
  if (colorSpace) entry(0x8769, 4, 8 + 2 + entries * 12 + 4);  // the Exif IFD right after IFD0
  u32(0);
  if (colorSpace) u16(1), entry(0xA001, 3, static_cast<unsigned>(colorSpace)), u32(0);
  return s;
}

// One JPEG written through libjpeg: `components` 1 (grey), 3 (RGB) or 4 (CMYK).
void writeJpeg(const std::string& path, int w, int h, int components, const std::vector<unsigned char>& samples,
               bool progressive = false, const std::vector<unsigned char>& app1 = {}) {
  FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  jpeg_compress_struct info{};
  jpeg_error_mgr errors{};
  info.err = jpeg_std_error(&errors);
  jpeg_create_compress(&info);
  jpeg_stdio_dest(&info, file);
  info.image_width = w, info.image_height = h, info.input_components = components;
  info.in_color_space = components == 1 ? JCS_GRAYSCALE : components == 3 ? JCS_RGB : JCS_CMYK;
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, 85, TRUE);
  if (progressive) jpeg_simple_progression(&info);
  jpeg_start_compress(&info, TRUE);
  if (!app1.empty()) jpeg_write_marker(&info, JPEG_APP0 + 1, app1.data(), static_cast<unsigned>(app1.size()));
  for (int y = 0; y < h; ++y) {
    JSAMPROW row = const_cast<JSAMPROW>(samples.data() + static_cast<size_t>(y) * w * components);
    jpeg_write_scanlines(&info, &row, 1);
  }
  jpeg_finish_compress(&info);
  jpeg_destroy_compress(&info);
  std::fclose(file);
}

// A smooth ramp with texture, `channels` samples a pixel in [0, maxValue].
std::vector<int> ramp(int w, int h, int channels, int maxValue) {
  std::vector<int> v;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) v.push_back(((x * 7 + y * 13 + c * 29) * (maxValue + 1) / (w * 7 + h * 13)) % (maxValue + 1));
  return v;
}

std::vector<unsigned char> bytes(const std::vector<int>& v) { return {v.begin(), v.end()}; }

void expectSameImage(const LinearImage& direct, const LinearImage& oiio) {
  EXPECT_EQ(direct.displayedSize, oiio.displayedSize);
  EXPECT_EQ(direct.region, oiio.region);
  EXPECT_EQ(direct.floatingPoint, oiio.floatingPoint);
  EXPECT_EQ(direct.bitsPerSample, oiio.bitsPerSample);
  EXPECT_EQ(direct.colorSpace, oiio.colorSpace);
  EXPECT_EQ(direct.decoding, oiio.decoding);
  EXPECT_EQ(direct.orientation, oiio.orientation);
  EXPECT_EQ(direct.peak, oiio.peak);
  EXPECT_EQ(direct.warnings, oiio.warnings);
  ASSERT_EQ(direct.pixels.type(), oiio.pixels.type());
  ASSERT_EQ(direct.pixels.size(), oiio.pixels.size());
  EXPECT_EQ(cv::norm(direct.pixels, oiio.pixels, cv::NORM_INF), 0.0) << "pixels differ";
}

// The direct reader takes `path` and gives what OpenImageIO gives, with each option set.
void expectReadAsOiioReads(const std::string& path) {
  SCOPED_TRACE(path);
  ReadOptions plain, reduced, cropped, linear;
  reduced.luminanceWeights = std::array<float, 3>{0.2126f, 0.7152f, 0.0722f};
  cropped.region = [](cv::Size size, bool) { return cv::Rect(1, 2, size.width - 3, size.height - 5); };
  linear.transfer = parseInputTransfer("2.4");
  for (const ReadOptions* options : {&plain, &reduced, &cropped, &linear}) {
    const std::optional<LinearImage> direct = readDirectly(path, *options, pixelLimit());
    ASSERT_TRUE(direct.has_value()) << "declined";
    expectSameImage(*direct, readLinearImageThroughOiio(path, *options, pixelLimit()));
  }
}

// Declined by the direct readers, and then read by OpenImageIO as before.
void expectDeclinedAndReadByOiio(const std::string& path) {
  SCOPED_TRACE(path);
  EXPECT_FALSE(readDirectly(path, {}, pixelLimit()).has_value());
  expectSameImage(readLinearImage(path), readLinearImageThroughOiio(path, {}, pixelLimit()));
}

TEST(DirectPng, EightAndSixteenBitGreyRgbAndAlphaReadAsOpenImageIoReadsThem) {
  TempDir dir;
  const int w = 23, h = 17;
  const std::pair<int, int> types[] = {{PNG_COLOR_TYPE_GRAY, 1}, {PNG_COLOR_TYPE_GRAY_ALPHA, 2}, {PNG_COLOR_TYPE_RGB, 3},
                                       {PNG_COLOR_TYPE_RGB_ALPHA, 4}};
  for (const int bits : {8, 16})
    for (const auto& [type, channels] : types) {
      const std::string path = dir / ("t" + std::to_string(type) + "-" + std::to_string(bits) + ".png");
      writePng(path, w, h, type, bits, ramp(w, h, channels, (1 << bits) - 1));
      expectReadAsOiioReads(path);
    }
}

TEST(DirectPng, PaletteTransparencyAndLowBitGreyAreExpandedAsOpenImageIoExpandsThem) {
  TempDir dir;
  const int w = 19, h = 11;
  const auto palette = [](png_structp png, png_infop info) {
    std::vector<png_color> colours;
    for (int i = 0; i < 16; ++i)
      colours.push_back({static_cast<png_byte>(i * 16), static_cast<png_byte>(255 - i * 9), static_cast<png_byte>(i * 5)});
    png_set_PLTE(png, info, colours.data(), static_cast<int>(colours.size()));
  };
  writePng(dir / "palette.png", w, h, PNG_COLOR_TYPE_PALETTE, 4, ramp(w, h, 1, 15), palette);
  expectReadAsOiioReads(dir / "palette.png");
  writePng(dir / "palette-trns.png", w, h, PNG_COLOR_TYPE_PALETTE, 8, ramp(w, h, 1, 15), [&](png_structp png, png_infop info) {
    palette(png, info);
    const png_byte alpha[] = {0, 40, 128, 255, 7};
    png_set_tRNS(png, info, alpha, 5, nullptr);
  });
  expectReadAsOiioReads(dir / "palette-trns.png");
  for (const int bits : {1, 2, 4}) {
    const std::string path = dir / ("grey" + std::to_string(bits) + ".png");
    writePng(path, w, h, PNG_COLOR_TYPE_GRAY, bits, ramp(w, h, 1, (1 << bits) - 1));
    expectReadAsOiioReads(path);
  }
  writePng(dir / "grey-trns.png", w, h, PNG_COLOR_TYPE_GRAY, 8, ramp(w, h, 1, 255), [](png_structp png, png_infop info) {
    png_color_16 key{};
    key.gray = 0;
    png_set_tRNS(png, info, nullptr, 0, &key);
  });
  expectReadAsOiioReads(dir / "grey-trns.png");
}

TEST(DirectPng, GammaSrgbAndIccChunksDecodeAsOpenImageIoReportsThem) {
  TempDir dir;
  const int w = 13, h = 9;
  const std::vector<int> rgb = ramp(w, h, 3, 255);
  const auto gamma = [](double g) { return [g](png_structp png, png_infop info) { png_set_gAMA(png, info, g); }; };
  writePng(dir / "g22.png", w, h, PNG_COLOR_TYPE_RGB, 8, rgb, gamma(1 / 2.2));
  writePng(dir / "g18.png", w, h, PNG_COLOR_TYPE_RGB, 8, rgb, gamma(1 / 1.8));
  writePng(dir / "g10.png", w, h, PNG_COLOR_TYPE_RGB, 8, rgb, gamma(1.0));
  writePng(dir / "srgb.png", w, h, PNG_COLOR_TYPE_RGB, 8, rgb,
           [](png_structp png, png_infop info) { png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL); });
  writePng(dir / "icc.png", w, h, PNG_COLOR_TYPE_RGB, 16, ramp(w, h, 3, 65535), [](png_structp png, png_infop info) {
    cmsHPROFILE profile = cmsCreate_sRGBProfile();
    cmsUInt32Number size = 0;
    cmsSaveProfileToMem(profile, nullptr, &size);
    std::vector<png_byte> data(size);
    cmsSaveProfileToMem(profile, data.data(), &size);
    cmsCloseProfile(profile);
    png_set_iCCP(png, info, "sRGB", PNG_COMPRESSION_TYPE_BASE, data.data(), size);
  });
  for (const char* name : {"g22.png", "g18.png", "g10.png", "srgb.png", "icc.png"}) expectReadAsOiioReads(dir / name);
  EXPECT_EQ(readLinearImage(dir / "g22.png").decoding, "gamma 2.2");  // the chunks mattered
  EXPECT_EQ(readLinearImage(dir / "g10.png").decoding, "linear");
}

TEST(DirectPng, TheSampleAndFilesWrittenByOpenImageIoReadTheSame) {
  expectReadAsOiioReads(testing::samplePath("camera.png"));
  TempDir dir;
  testing::writeImage(dir / "oiio.png", 9, 8, 4, std::vector<float>(9 * 8 * 4, 0.3f), OIIO::TypeDesc::UINT16);
  expectReadAsOiioReads(dir / "oiio.png");
}

TEST(DirectPng, InterlacedExifAndBrokenFilesAreLeftToOpenImageIo) {
  TempDir dir;
  const int w = 12, h = 10;
  writePng(dir / "adam7.png", w, h, PNG_COLOR_TYPE_RGB, 8, ramp(w, h, 3, 255), {}, true);
  expectDeclinedAndReadByOiio(dir / "adam7.png");
  writePng(dir / "exif.png", w, h, PNG_COLOR_TYPE_GRAY, 8, ramp(w, h, 1, 255), [](png_structp png, png_infop info) {
    png_byte exif[] = {'I', 'I', 42, 0, 8, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    png_set_eXIf_1(png, info, sizeof exif, exif);
  });
  expectDeclinedAndReadByOiio(dir / "exif.png");
  // Cut in the pixel data: declined, and the module's error is the one a user gets.
  const std::string whole = testing::readFile(testing::samplePath("camera.png"));
  std::ofstream(dir / "cut.png", std::ios::binary) << whole.substr(0, whole.size() / 2);
  EXPECT_FALSE(readDirectly(dir / "cut.png", {}, pixelLimit()).has_value());
  std::string direct, oiio;
  try { readLinearImage(dir / "cut.png"); } catch (const UserError& e) { direct = e.what(); }
  try { readLinearImageThroughOiio(dir / "cut.png", {}, pixelLimit()); } catch (const UserError& e) { oiio = e.what(); }
  EXPECT_NE(direct, "");
  EXPECT_EQ(direct, oiio);
  // Over the pixel limit: OpenImageIO's message.
  EXPECT_FALSE(readDirectly(testing::samplePath("camera.png"), {}, 1000).has_value());
}

TEST(DirectJpeg, BaselineProgressiveAndGreyReadAsOpenImageIoReadsThem) {
  TempDir dir;
  const int w = 37, h = 29;
  writeJpeg(dir / "rgb.jpg", w, h, 3, bytes(ramp(w, h, 3, 255)));
  writeJpeg(dir / "progressive.jpg", w, h, 3, bytes(ramp(w, h, 3, 255)), true);
  writeJpeg(dir / "grey.jpg", w, h, 1, bytes(ramp(w, h, 1, 255)));
  for (const char* name : {"rgb.jpg", "progressive.jpg", "grey.jpg"}) expectReadAsOiioReads(dir / name);
}

// Most photos carry Exif (a camera's, or what OpenImageIO writes): when it says "as
// shown, sRGB", or nothing of the reading, the file is read here, as OpenImageIO reads it.
TEST(DirectJpeg, ExifThatChangesNothingIsReadAsOpenImageIoReadsIt) {
  TempDir dir;
  const int w = 23, h = 17;
  writeJpeg(dir / "upright.jpg", w, h, 3, bytes(ramp(w, h, 3, 255)), false, exifSegment(1, 0));
  writeJpeg(dir / "srgb.jpg", w, h, 3, bytes(ramp(w, h, 3, 255)), false, exifSegment(1, 1));
  writeJpeg(dir / "colour-space-only.jpg", w, h, 1, bytes(ramp(w, h, 1, 255)), false, exifSegment(0, 1));
  for (const char* name : {"upright.jpg", "srgb.jpg", "colour-space-only.jpg"}) expectReadAsOiioReads(dir / name);
  testing::writeImage(dir / "by-oiio.jpg", w, h, 3, std::vector<float>(static_cast<size_t>(w) * h * 3, 0.25f));
  expectReadAsOiioReads(dir / "by-oiio.jpg");
}

TEST(DirectJpeg, CmykOrientedOddExifAndTruncatedFilesAreLeftToOpenImageIo) {
  TempDir dir;
  const int w = 21, h = 18;
  writeJpeg(dir / "cmyk.jpg", w, h, 4, bytes(ramp(w, h, 4, 255)));
  expectDeclinedAndReadByOiio(dir / "cmyk.jpg");
  writeJpeg(dir / "turned.jpg", w, h, 3, bytes(ramp(w, h, 3, 255)), false, exifSegment(6, 1));
  expectDeclinedAndReadByOiio(dir / "turned.jpg");
  EXPECT_EQ(readLinearImage(dir / "turned.jpg").orientation, 6);
  writeJpeg(dir / "uncalibrated.jpg", w, h, 3, bytes(ramp(w, h, 3, 255)), false, exifSegment(1, 0xffff));
  expectDeclinedAndReadByOiio(dir / "uncalibrated.jpg");
  std::vector<unsigned char> cutExif = exifSegment(1, 1);
  cutExif.resize(cutExif.size() - 10);  // the Exif IFD runs past the segment's end
  writeJpeg(dir / "cut-exif.jpg", w, h, 3, bytes(ramp(w, h, 3, 255)), false, cutExif);
  expectDeclinedAndReadByOiio(dir / "cut-exif.jpg");
  const std::string xmp = "http://ns.adobe.com/xap/1.0/";
  writeJpeg(dir / "xmp.jpg", w, h, 3, bytes(ramp(w, h, 3, 255)), false, {xmp.c_str(), xmp.c_str() + xmp.size() + 1});
  expectDeclinedAndReadByOiio(dir / "xmp.jpg");
  writeJpeg(dir / "whole.jpg", 64, 64, 3, bytes(ramp(64, 64, 3, 255)));
  const std::string whole = testing::readFile(dir / "whole.jpg");
  std::ofstream(dir / "cut.jpg", std::ios::binary) << whole.substr(0, whole.size() / 2);
  EXPECT_FALSE(readDirectly(dir / "cut.jpg", {}, pixelLimit()).has_value());
  EXPECT_THROW(readLinearImage(dir / "cut.jpg"), UserError);
}

// The size alone: from the files the readers take, OpenImageIO's displayed size, even
// cut in the pixel data (no pixel is read); nothing from the files they leave to it (an
// orientation the header does not show, CMYK), other formats, or non-files.
TEST(DirectReaders, SizeIsReadFromTheHeaderOfTheFilesTheyTake) {
  TempDir dir;
  const int w = 64, h = 48;
  std::vector<unsigned char> noise(static_cast<size_t>(w) * h * 3);  // the scans, not the tables, are most of the file
  uint32_t state = 7;
  for (unsigned char& v : noise) v = static_cast<unsigned char>((state = state * 1664525u + 1013904223u) >> 24);
  writeJpeg(dir / "rgb.jpg", w, h, 3, noise);
  writeJpeg(dir / "progressive.jpg", w, h, 3, noise, true);
  writeJpeg(dir / "turned.jpg", w, h, 3, bytes(ramp(w, h, 3, 255)), false, exifSegment(6, 1));
  writeJpeg(dir / "cmyk.jpg", w, h, 4, bytes(ramp(w, h, 4, 255)));
  writePng(dir / "exif.png", w, h, PNG_COLOR_TYPE_GRAY, 8, ramp(w, h, 1, 255), [](png_structp png, png_infop info) {
    png_byte exif[] = {'I', 'I', 42, 0, 8, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    png_set_eXIf_1(png, info, sizeof exif, exif);
  });
  const std::string camera = testing::samplePath("camera.png");
  for (const std::string& path : {camera, dir / "rgb.jpg", dir / "progressive.jpg"}) {
    EXPECT_EQ(readSizeDirectly(path, pixelLimit()), readLinearImageThroughOiio(path, {}, pixelLimit()).displayedSize)
        << path;
    const std::string whole = testing::readFile(path);
    const std::string cut = dir / ("cut-" + std::filesystem::path(path).filename().string());
    std::ofstream(cut, std::ios::binary) << whole.substr(0, whole.size() / 2);
    EXPECT_FALSE(readDirectly(cut, {}, pixelLimit()).has_value()) << cut;
    EXPECT_EQ(readSizeDirectly(cut, pixelLimit()), readSizeDirectly(path, pixelLimit())) << cut;
  }
  for (const std::string name : {"turned.jpg", "cmyk.jpg", "exif.png"})
    EXPECT_FALSE(readSizeDirectly(dir / name, pixelLimit()).has_value()) << name;
  EXPECT_FALSE(readSizeDirectly(camera, 1000).has_value());  // over the pixel limit, as readDirectly
  testing::writeImage(dir / "grey.tif", 4, 4, 1, std::vector<float>(16, 0.5f));
  EXPECT_FALSE(readSizeDirectly(dir / "grey.tif", pixelLimit()).has_value());
  EXPECT_FALSE(readSizeDirectly(dir / "missing.png", pixelLimit()).has_value());
}

TEST(DirectReaders, OtherFormatsAndNonFilesAreNotTaken) {
  TempDir dir;
  testing::writeImage(dir / "grey.tif", 4, 4, 1, std::vector<float>(16, 0.5f));
  EXPECT_FALSE(readDirectly(dir / "grey.tif", {}, pixelLimit()).has_value());
  EXPECT_FALSE(readDirectly(dir / "missing.png", {}, pixelLimit()).has_value());
  EXPECT_FALSE(readDirectly(dir.path().string(), {}, pixelLimit()).has_value());
}

}  // namespace
}  // namespace stipple
