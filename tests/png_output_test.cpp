// PNG: dimensions follow --width and --dpi; antialiased; the picture keeps the
// image's darkness, as seen through an eye filter.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <opencv2/imgproc.hpp>

#include "tests/drawing_fixtures.hpp"

namespace stipple {
namespace {

cv::Size pngSize(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  return in ? cv::Size(in->spec().width, in->spec().height) : cv::Size();
}

class PngOutput : public testing::Test {
 protected:
  ImportanceMap map = fixtures::photoLikeMap(400, 300);
  Drawing drawing = fixtures::drawingOf(map, 6000);
  std::string path = fixtures::temporaryPath("out.png");
};

TEST_F(PngOutput, DefaultIsTheMapsPixelSize) {
  writeDrawing(drawing, path, {});
  EXPECT_EQ(pngSize(path), cv::Size(400, 300));
}

TEST_F(PngOutput, SizeIsPhysicalWidthTimesDpi) {
  OutputOptions o;
  o.widthMm = 50.8;  // 2 in
  o.dpi = 300;
  writeDrawing(drawing, path, o);
  EXPECT_EQ(pngSize(path), cv::Size(600, 450));
  o.widthMm.reset();
  o.dpi = 192;  // map pixels at 192 dpi on a page of the same inches as at 96 dpi? no: the page follows the dpi
  writeDrawing(drawing, path, o);
  EXPECT_EQ(pngSize(path), cv::Size(400, 300));
  o.heightMm = 25.4;  // 1 in high at 192 dpi
  writeDrawing(drawing, path, o);
  EXPECT_EQ(pngSize(path), cv::Size(256, 192));
}

TEST_F(PngOutput, AntialiasedAndKeepsTheDarkness) {
  writeDrawing(drawing, path, {});
  const cv::Mat darkness = fixtures::readDarkness(path);
  cv::Mat partial = (darkness > 0.05f) & (darkness < 0.95f);
  EXPECT_GT(cv::countNonZero(partial), darkness.total() / 20) << "edges are antialiased";
  // Eye filter (docs/quality-metrics.md): Gaussian σ = 3 px at this dot spacing (≈ 4 px).
  cv::Mat seen, wanted;
  cv::GaussianBlur(darkness, seen, cv::Size(0, 0), 3);
  cv::GaussianBlur(map.values, wanted, cv::Size(0, 0), 3);
  const cv::Rect inner(16, 16, 400 - 32, 300 - 32);  // the borders lose ink to the blur
  EXPECT_NEAR(cv::mean(seen(inner))[0], cv::mean(wanted(inner))[0], 0.03);
  cv::Mat error;
  cv::absdiff(seen(inner), wanted(inner), error);
  EXPECT_LT(cv::mean(error)[0], 0.06);
}

TEST_F(PngOutput, InvertDrawsWhiteMarksOnBlack) {
  drawing.invert = true;
  writeDrawing(drawing, path, {});
  const double brightness = 1 - cv::mean(fixtures::readDarkness(path))[0];
  EXPECT_NEAR(brightness, cv::mean(map.values)[0], 0.04);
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
  const std::string path = fixtures::temporaryPath("cm.png");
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

}  // namespace
}  // namespace stipple
