// PNG: dimensions follow --width and --dpi; antialiased; the picture keeps the
// image's darkness, as seen through an eye filter.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <opencv2/imgproc.hpp>

#include "compare/colour_difference.hpp"
#include "io/image_input.hpp"
#include "model_cv/importance_mat.hpp"
#include "tests/drawing_fixtures.hpp"
#include "tests/test_support.hpp"
#include "util/error.hpp"

namespace stipple {
namespace {

cv::Size pngSize(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  return in ? cv::Size(in->spec().width, in->spec().height) : cv::Size();
}

class PngOutput : public ::testing::Test {
 protected:
  ImportanceMap map = fixtures::photoLikeMap(400, 300);
  Drawing drawing = fixtures::drawingOf(map, 6000);
  std::string path = testing::temporaryPath("out.png");
};

TEST_F(PngOutput, DefaultIsTheMapsPixelSize) {
  writeDrawing(drawing, path, {});
  EXPECT_EQ(pngSize(path), cv::Size(400, 300));
}

// --png-level: the same pixels at every zlib level, and the file the size the level chose.
TEST_F(PngOutput, TheCompressionLevelChangesTheBytesNotThePixels) {
  std::vector<uintmax_t> bytes;
  cv::Mat first;
  for (int level : {0, 1, 9}) {
    OutputOptions o;
    o.pngLevel = level;
    writeDrawing(drawing, path, o);
    bytes.push_back(std::filesystem::file_size(path));
    const cv::Mat pixels = fixtures::readDarkness(path);
    if (first.empty()) first = pixels;
    EXPECT_EQ(cv::norm(pixels, first, cv::NORM_INF), 0) << level;
  }
  EXPECT_GT(bytes[0], bytes[1]);  // stored is largest
  EXPECT_GT(bytes[1], bytes[2]);  // level 9 smallest
  EXPECT_EQ(OutputOptions{}.pngLevel, 1);
}

TEST_F(PngOutput, SizeIsPhysicalWidthTimesDpi) {
  OutputOptions o;
  o.widthMm = 50.8;  // 2 in
  o.dpi = 300;
  writeDrawing(drawing, path, o);
  EXPECT_EQ(pngSize(path), cv::Size(600, 450));
  o.widthMm.reset();
  o.dpi = 192;  // --dpi alone: the unsized drawing is the map's pixels at 96 dpi, drawn at 192 dpi
  writeDrawing(drawing, path, o);
  EXPECT_EQ(pngSize(path), cv::Size(800, 600));
  o.heightMm = 25.4;  // 1 in high at 192 dpi
  writeDrawing(drawing, path, o);
  EXPECT_EQ(pngSize(path), cv::Size(256, 192));
}

TEST_F(PngOutput, PageAtTheDpiWithTheDrawingCentredInsideTheMargins) {
  const ImportanceMap square = fixtures::constantMap(300, 300, 0.5f);
  OutputOptions o;
  o.page = parsePageSize("A5", 96);  // 148 x 210 mm
  o.marginMm = 4;                    // a 140 x 140 mm drawing, 35 mm from the top
  o.dpi = 127;                       // 5 px per mm
  o.styleOptions = {"radius=10"};
  writeDrawing(fixtures::cornerDots(square), path, o);
  ASSERT_EQ(pngSize(path), cv::Size(740, 1050));
  const cv::Rect ink = fixtures::inkBox(fixtures::readDarkness(path));
  EXPECT_NEAR(ink.x, 4 * 5, 1);
  EXPECT_NEAR(ink.width, 140 * 5, 1);
  EXPECT_NEAR(ink.y, 35 * 5, 1);
  EXPECT_NEAR(ink.height, 140 * 5, 1);
}

TEST_F(PngOutput, MarginsWithoutAPageAddToTheDrawing) {
  OutputOptions o;
  o.widthMm = 50.8;  // 2 in, at 100 dpi 200 px; the margins add 2 x 0.5 in
  o.marginMm = 12.7;
  o.dpi = 100;
  writeDrawing(drawing, path, o);
  EXPECT_EQ(pngSize(path), cv::Size(300, 250));
}

TEST_F(PngOutput, HugeImagesAreRefusedBeforeAnythingIsWritten) {
  std::filesystem::remove(path);  // another test of this process may have written it
  OutputOptions o;
  o.widthMm = 1000;
  o.dpi = 1200;  // 47244 px: wider than a Cairo surface
  EXPECT_THROW(writeDrawing(drawing, path, o), UserError);
  o.dpi = 600;   // 23622 x 17717: under 32767 a side, but 418 million pixels
  try {
    writeDrawing(drawing, path, o);
    ADD_FAILURE() << "accepted";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("too large"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST_F(PngOutput, AntialiasedAndKeepsTheDarkness) {
  writeDrawing(drawing, path, {});
  const cv::Mat darkness = fixtures::readDarkness(path);
  cv::Mat partial = (darkness > 0.05f) & (darkness < 0.95f);
  EXPECT_GT(cv::countNonZero(partial), darkness.total() / 20) << "edges are antialiased";
  // Eye filter (docs/quality-metrics.md): Gaussian σ = 3 px at this dot spacing (≈ 4 px).
  cv::Mat seen, wanted;
  cv::GaussianBlur(darkness, seen, cv::Size(0, 0), 3);
  cv::GaussianBlur(matOf(map), wanted, cv::Size(0, 0), 3);
  const cv::Rect inner(16, 16, 400 - 32, 300 - 32);  // the borders lose ink to the blur
  EXPECT_NEAR(cv::mean(seen(inner))[0], cv::mean(wanted(inner))[0], 0.03);
  cv::Mat error;
  cv::absdiff(seen(inner), wanted(inner), error);
  EXPECT_LT(cv::mean(error)[0], 0.06);
}

// The overlap compensation is measured for dots; elongated marks (ellipses,
// strokes) and importance-scaled ones (glyph, modulate=0.7) overlap more and
// come out lighter (docs/styles.md gives the measured values).
TEST_F(PngOutput, EveryStyleKeepsTheMeanDarkness) {
  const double wanted = cv::mean(matOf(map))[0];
  const std::pair<const char*, double> tolerances[] = {
      {"dots", 0.02}, {"squares", 0.02}, {"ellipses", 0.03}, {"strokes", 0.05}, {"glyph", 0.07}};
  for (const auto& [style, tolerance] : tolerances) {
    OutputOptions o;
    o.style = style;
    o.dpi = 2 * 96.0;  // two output pixels per map pixel: small marks are resolved
    writeDrawing(drawing, path, o);
    const double rendered = cv::mean(fixtures::readDarkness(path))[0];
    EXPECT_NEAR(rendered, wanted, tolerance) << style;
  }
}

TEST_F(PngOutput, CalibrationBringsEveryStyleToTheMeanDarkness) {
  const double wanted = cv::mean(matOf(map))[0];
  for (const char* style : {"ellipses", "strokes", "glyph"}) {
    OutputOptions o;
    o.style = style;
    o.styleOptions = {"calibrate=3"};
    o.dpi = 2 * 96.0;
    writeDrawing(drawing, path, o);
    const double rendered = cv::mean(fixtures::readDarkness(path))[0];
    EXPECT_NEAR(rendered, wanted, 0.015) << style;
  }
}

TEST_F(PngOutput, InvertDrawsWhiteMarksOnBlack) {
  drawing.invert = true;
  writeDrawing(drawing, path, {});
  const double brightness = 1 - cv::mean(fixtures::readDarkness(path))[0];
  EXPECT_NEAR(brightness, cv::mean(matOf(map))[0], 0.04);
}

TEST(PngColour, InkLayersMixLikeInksOnPaper) {
  ImportanceMap cyan = fixtures::constantMap(20, 20, 0.5f), magenta = cyan;
  cyan.inkRgb[1] = cyan.inkRgb[2] = 1;
  magenta.inkRgb[0] = magenta.inkRgb[2] = 1;
  Drawing drawing;
  drawing.width = drawing.height = 20;
  for (const ImportanceMap* map : {&cyan, &magenta}) {
    Layer layer;
    layer.map = map;
    layer.points = {{{10, 10}, 0.5f}, {{10.5, 10}, 0.5f}};  // overlapping dots of one ink stay that ink
    drawing.layers.push_back(layer);
  }
  OutputOptions o;
  o.styleOptions = {"radius=5"};
  const std::string path = testing::temporaryPath("cm.png");
  writeDrawing(drawing, path, o);
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in);
  std::vector<float> rgb(20 * 20 * in->spec().nchannels);
  ASSERT_TRUE(in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::FLOAT, rgb.data()));
  const float* centre = &rgb[(10 * 20 + 10) * in->spec().nchannels];
  EXPECT_NEAR(centre[0], 0, 0.01);  // cyan × magenta = blue
  EXPECT_NEAR(centre[1], 0, 0.01);
  EXPECT_NEAR(centre[2], 1, 0.01);
  const float* corner = &rgb[0];
  EXPECT_NEAR(corner[0] + corner[1] + corner[2], 3, 0.01);  // paper
}

// A flat sRGB 120 patch (linear 0.188): the PNG's pixels are the sRGB encoding
// of the light the drawing reflects, so its blurred linear reflectance is the
// patch's. Cairo blending the encoded values gave 0.065 (ΔE2000 9.7 to 18.2).
TEST(PngTone, FlatGreyReflectsThePatchsLightInLinearLight) {
  const double reflectance = srgbToLinear(120 / 255.0f);
  const ImportanceMap map = fixtures::constantMap(300, 300, static_cast<float>(1 - reflectance));
  for (size_t count : {2000u, 6000u, 20000u}) {
    const std::string path = testing::temporaryPath("grey120.png");
    writeDrawing(fixtures::drawingOf(map, count, true), path, {});
    cv::Mat light = fixtures::readLinearLight(path), seen;
    ASSERT_EQ(light.type(), CV_32FC1) << "black ink makes a grey PNG";
    const double sigma = 2 * std::sqrt(300.0 * 300 / static_cast<double>(count));  // two dot spacings
    cv::GaussianBlur(light, seen, cv::Size(0, 0), sigma, sigma, cv::BORDER_REFLECT);
    const double mean = cv::mean(seen)[0];
    double worst = 0;
    cv::minMaxLoc(cv::abs(seen - reflectance), nullptr, &worst);
    const double dE = deltaE2000({mean, mean, mean}, {reflectance, reflectance, reflectance});
    std::printf("%zu dots: mean linear %.4f (target %.4f), worst blurred pixel off by %.4f, dE2000 %.2f\n", count,
                mean, reflectance, worst, dE);
    EXPECT_NEAR(mean, reflectance, 0.02) << count << " dots";
    EXPECT_LT(dE, 2.5) << count << " dots";
  }
}

// One black dot covering half of a pixel's area: the pixel shows half the
// light, sRGB 188, not the encoded half (128) that reads as linear 0.21.
TEST(PngTone, HalfCoveredPixelIsHalfTheLight) {
  Drawing d;
  d.width = d.height = 1;
  Layer& layer = d.layers.emplace_back();
  layer.points = {{{-999.5, 0.5}, 1}};  // a huge dot whose edge is the pixel's vertical centre line
  OutputOptions o;
  o.styleOptions = {"radius=1000"};
  const std::string path = testing::temporaryPath("half.png");
  writeDrawing(d, path, o);
  const cv::Mat light = fixtures::readLinearLight(path);
  ASSERT_EQ(light.total(), 1u);
  EXPECT_NEAR(light.at<float>(0, 0), 0.5, 0.01);
}

// Pen-plotter dots are filled with concentric loops a pen width apart: the
// stroked paths put down the ink of the filled drawing (one loop per dot, a
// hollow ring, drew 26 % less). 200 mm wide, pen 0.3 mm: dots 0.4-1.2 mm across.
TEST(PngPlotter, FilledPenDotsCarryTheInkOfTheDrawing) {
  const fixtures::PlottedPhoto& plot = fixtures::plottedPhotoLike(testing::temporaryPath("plotted.png"));
  const double plotted = cv::mean(plot.darkness)[0];
  OutputOptions o = plot.options;
  o.plotter = false;
  const std::string path = testing::temporaryPath("plotter.png");
  writeDrawing(plot.drawing, path, o);
  const double filled = cv::mean(fixtures::readDarkness(path))[0];
  o.plotter = true;
  o.styleOptions = {"pendots=loop"};
  writeDrawing(plot.drawing, path, o);
  const double rings = cv::mean(fixtures::readDarkness(path))[0];
  std::printf("ink coverage: filled drawing %.4f, plotted (filled dots) %.4f, plotted rings %.4f\n", filled, plotted,
              rings);
  EXPECT_NEAR(plotted, filled, 0.03);
  EXPECT_LT(rings, plotted - 0.03) << "a single loop leaves the dot's centre bare";
}

}  // namespace
}  // namespace stipple
