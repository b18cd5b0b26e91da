// The band reader of streamed runs (openImageBands, io/image_input.hpp): bands read in
// the orders a streamed run reads them give the whole read's pixels, and a file read
// through scanlines decodes each row once a pass (io/row_window.hpp).
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "io/image_input.hpp"
#include "large_tiff.hpp"
#include "test_support.hpp"
#include "util/error.hpp"
#include "util/pixel_limit.hpp"

namespace stipple {
namespace {

using testing::TempDir;

// The band reader gives exactly the rows the whole read gives: a tiled TIFF (bands not
// on tile rows) and a scanline file shown turned (EXIF orientation 6: a band of rows
// is a band of the file's columns).
TEST(ImageBands, RowsEqualTheWholeReadsRows) {
  TempDir dir;
  const std::string tiled = dir / "tiled.tif";
  testing::writeLargeTiff(tiled, 700, 530);
  const std::string turned = dir / "turned.tif";
  {
    std::vector<float> pixels(300 * 200 * 3);
    for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<float>((i * 7919) % 251) / 250.0f;
    auto out = OIIO::ImageOutput::create(turned);
    OIIO::ImageSpec spec(300, 200, 3, OIIO::TypeDesc::UINT16);
    spec.attribute("Orientation", 6);
    ASSERT_TRUE(out->open(turned, spec) && out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) && out->close());
  }
  for (const std::string& path : {tiled, turned}) {
    ReadOptions options;
    options.luminanceWeights = std::array<float, 3>{0.2126f, 0.7152f, 0.0722f};
    const LinearImage whole = readLinearImage(path, options);
    const auto bands = openImageBands(path, options, 97);
    ASSERT_EQ(bands->size(), whole.displayedSize);
    for (int y0 = 0; y0 < whole.displayedSize.height; y0 += 97) {
      const int y1 = std::min(whole.displayedSize.height, y0 + 97);
      const LinearImage band = bands->rows(y0, y1);
      ASSERT_EQ(band.pixels.size(), cv::Size(whole.displayedSize.width, y1 - y0));
      EXPECT_EQ(cv::norm(band.pixels, whole.pixels.rowRange(y0, y1), cv::NORM_INF), 0) << path << " rows " << y0;
    }
  }
  setPixelLimit(250000);  // a band of 97 rows and the row of tiles it touches fit (700 x 353); the picture does not
  EXPECT_THROW(readLinearImage(tiled), UserError);
  EXPECT_NO_THROW(openImageBands(tiled, {}, 97)->rows(0, 97));
  EXPECT_THROW(openImageBands(tiled, {}, 400), UserError);
  setPixelLimit(kDefaultPixelLimit);
}

constexpr int kWidth = 131, kHeight = 300;

// Noise in every channel, different in every row, so that a row given for its neighbour
// shows; `channels` of `format` in the format the extension names.
std::string writeNoise(const TempDir& dir, const std::string& name, int channels,
                       OIIO::TypeDesc format = OIIO::TypeDesc::UINT8,
                       const std::vector<std::pair<std::string, int>>& attributes = {}) {
  std::vector<float> pixels(static_cast<size_t>(kWidth) * kHeight * channels);
  uint64_t state = 88172645463325252ull;
  for (float& v : pixels) {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    v = static_cast<float>(state % 100000) / 99999.0f;
  }
  const std::string path = dir / name;
  testing::writeImage(path, kWidth, kHeight, channels, pixels, format, attributes);
  return path;
}

// The reads of a streamed run, as [y0, y1) pairs: bands of `rows` with `margin` rows above
// and below (the halo and the filters' rows), some bands read again with a margin grown by
// `grown` (the halo's retry), from band `first` on, in `passes` passes.
std::vector<std::pair<int, int>> streamedReads(int rows, int margin, int grown, int first, int passes) {
  std::vector<std::pair<int, int>> reads;
  const auto add = [&](int y0, int y1, int m) {
    reads.emplace_back(std::max(0, y0 - m), std::min(kHeight, y1 + m));
  };
  for (int pass = 0; pass < passes; ++pass)
    for (int b = first; b * rows < kHeight; ++b) {
      const int y0 = b * rows, y1 = std::min(kHeight, y0 + rows);
      add(y0, y1, margin);
      if (grown > 0 && b % 3 == 1) add(y0, y1, margin + grown);
    }
  return reads;
}

// Every read's pixels are the whole read's rows, and a band's pixels are its own: each
// band is overwritten once compared (the filters work in place), before the next read.
void expectWholeReadsRows(const std::string& path, const ReadOptions& options, int bandRows,
                          const std::vector<std::pair<int, int>>& reads) {
  const LinearImage whole = readLinearImage(path, options);
  const auto bands = openImageBands(path, options, bandRows);
  ASSERT_EQ(bands->size(), whole.displayedSize) << path;
  for (const auto& [y0, y1] : reads) {
    LinearImage band = bands->rows(y0, y1);
    ASSERT_EQ(band.pixels.size(), cv::Size(kWidth, y1 - y0)) << path;
    ASSERT_EQ(band.pixels.type(), whole.pixels.type()) << path;
    ASSERT_EQ(cv::norm(band.pixels, whole.pixels.rowRange(y0, y1), cv::NORM_INF), 0)
        << path << ": rows " << y0 << " to " << y1;
    band.pixels.setTo(-1);
  }
}

std::vector<std::string> scanlineFiles(const TempDir& dir) {
  return {writeNoise(dir, "grey8.png", 1),
          writeNoise(dir, "rgb8.png", 3),
          writeNoise(dir, "grey16.png", 1, OIIO::TypeDesc::UINT16),
          writeNoise(dir, "rgba16.png", 4, OIIO::TypeDesc::UINT16),
          writeNoise(dir, "rgb.jpg", 3),
          writeNoise(dir, "grey.jpg", 1),
          writeNoise(dir, "rgb16.tif", 3, OIIO::TypeDesc::UINT16),
          writeNoise(dir, "rgb-float.tif", 3, OIIO::TypeDesc::FLOAT),
          writeNoise(dir, "mirrored.tif", 3, OIIO::TypeDesc::UINT8, {{"Orientation", 2}})};
}

TEST(ImageBands, OverlappingBandsInTheStreamedOrdersGiveTheWholeReadsPixels) {
  TempDir dir;
  ReadOptions grey;
  grey.luminanceWeights = std::array<float, 3>{0.2126f, 0.7152f, 0.0722f};
  for (const std::string& path : scanlineFiles(dir)) {
    // Bands of 40 with 25 rows around them, some read again with 15 more: the window
    // of 110 rows holds every row read again, the retries' too (40 + 2 x 25 + 15 back);
    // colour kept, and reduced to grey while reading.
    expectWholeReadsRows(path, {}, 110, streamedReads(40, 25, 15, 0, 2));
    expectWholeReadsRows(path, grey, 110, streamedReads(40, 25, 15, 0, 2));
    // A band of one row and 9 around it; bands of one row, none around (no overlap).
    expectWholeReadsRows(path, {}, 19, streamedReads(1, 9, 0, 0, 1));
    expectWholeReadsRows(path, {}, 1, streamedReads(1, 0, 0, 0, 1));
    // A tile's run starts at a later band; a retry reaching above the rows kept (60, grown
    // to 70 by then) goes back to the file.
    expectWholeReadsRows(path, {}, 60, streamedReads(20, 25, 40, 4, 2));
    // Reads taller than the rows kept at first (16): the window grows to hold them.
    expectWholeReadsRows(path, {}, 16, streamedReads(64, 16, 0, 0, 1));
  }
}

// Rows the decoder gave for `reads`.
ImageBands::Decoding decodingOf(const std::string& path, int bandRows, const std::vector<std::pair<int, int>>& reads) {
  const auto bands = openImageBands(path, {}, bandRows);
  for (const auto& [y0, y1] : reads) bands->rows(y0, y1);
  return bands->decoding();
}

TEST(ImageBands, AScanlineFileIsDecodedOnceAPass) {
  TempDir dir;
  for (const std::string& path : scanlineFiles(dir)) {
    // Two passes of bands of 40 rows and 25 around, retries with 15 more: each row once a
    // pass, and the decoder goes back once, for the second pass.
    ImageBands::Decoding d = decodingOf(path, 110, streamedReads(40, 25, 15, 0, 2));
    EXPECT_EQ(d.rows, 2 * kHeight) << path;
    EXPECT_EQ(d.restarts, 1) << path;
    EXPECT_EQ(d.keptRows, 40 + 2 * (25 + 15)) << path;  // as many as the tallest read
    // 90 rows kept at first: the first retry, [0, 120) after [15, 105), reaches above
    // them, and the decoder goes back once more (105 rows again); 120 are kept from then
    // on, and the later retries find their rows.
    d = decodingOf(path, 90, streamedReads(40, 25, 15, 0, 2));
    EXPECT_EQ(d.rows, 2 * kHeight + 105) << path;
    EXPECT_EQ(d.restarts, 2) << path;
    EXPECT_EQ(d.keptRows, 120) << path;
    d = decodingOf(path, 19, streamedReads(1, 9, 0, 0, 1));  // --band-rows 1
    EXPECT_EQ(d.rows, kHeight) << path;
    EXPECT_EQ(d.restarts, 0) << path;
  }
  // A read reaching above the rows kept goes back to the file's first row: the window
  // grew to 110 rows for it, too late to hold row 10.
  const std::string png = dir / "grey8.png";
  ImageBands::Decoding d = decodingOf(png, 60, {{0, 80}, {20, 100}, {10, 120}});
  EXPECT_EQ(d.rows, 100 + 120);
  EXPECT_EQ(d.restarts, 1);
  EXPECT_EQ(d.keptRows, 110);
  // A file shown turned reads a band of its columns: every file row, every band, none kept.
  const std::string turned = writeNoise(dir, "turned.tif", 1, OIIO::TypeDesc::UINT8, {{"Orientation", 6}});
  d = decodingOf(turned, 90, {{0, 50}, {40, 90}});
  EXPECT_EQ(d.rows, 2 * kHeight);
  EXPECT_EQ(d.restarts, 1);
  EXPECT_EQ(d.keptRows, 0);
}

}  // namespace
}  // namespace stipple
