// drawingLight / drawingDarkness: the drawing as a viewer sees it at the map's
// resolution, each ink in its colour and composed in linear light as the PNG
// composes it (issue 10: coloured inks counted as black before).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "pipeline/drawing_output.hpp"
#include "tests/drawing_fixtures.hpp"
#include "tests/test_support.hpp"

namespace stipple {
namespace {

// Two inks of two overlapping dots each, radius 5, on a 20 x 20 map.
Drawing twoInks(const ImportanceMap& first, const ImportanceMap& second) {
  Drawing drawing;
  drawing.width = drawing.height = 20;
  for (const ImportanceMap* map : {&first, &second}) {
    Layer layer;
    layer.map = map;
    layer.points = {{{10, 10}, 0.5f}, {{10.5, 10}, 0.5f}};
    drawing.layers.push_back(layer);
  }
  return drawing;
}

ImportanceMap inkMap(double r, double g, double b) {
  ImportanceMap map = fixtures::constantMap(20, 20, 0.5f);
  map.inkRgb[0] = r, map.inkRgb[1] = g, map.inkRgb[2] = b;
  return map;
}

OutputOptions radiusFive() {
  OutputOptions o;
  o.styleOptions = {"radius=5"};
  return o;
}

TEST(DrawingLight, InksKeepTheirColourAndMultiply) {
  const ImportanceMap cyan = inkMap(0, 1, 1), magenta = inkMap(1, 0, 1);
  const cv::Mat light = drawingLight(twoInks(cyan, magenta), radiusFive());
  ASSERT_EQ(light.type(), CV_32FC3);
  const cv::Vec3f centre = light.at<cv::Vec3f>(10, 10), corner = light.at<cv::Vec3f>(0, 0);
  EXPECT_NEAR(centre[0], 0, 1e-3);  // cyan × magenta = blue
  EXPECT_NEAR(centre[1], 0, 1e-3);
  EXPECT_NEAR(centre[2], 1, 1e-3);
  EXPECT_NEAR(corner[0] + corner[1] + corner[2], 3, 1e-6);  // paper
}

// Darkness is 1 − luminance: blue ink reflects Y = 0.0722, so it is not full darkness.
TEST(DrawingDarkness, ColouredInkIsAsDarkAsItLooks) {
  const ImportanceMap cyan = inkMap(0, 1, 1), magenta = inkMap(1, 0, 1);
  const cv::Mat darkness = drawingDarkness(twoInks(cyan, magenta), radiusFive());
  EXPECT_NEAR(darkness.at<float>(10, 10), 1 - 0.0722, 1e-3);
  const ImportanceMap black = inkMap(0, 0, 0);
  EXPECT_NEAR(drawingDarkness(twoInks(black, black), radiusFive()).at<float>(10, 10), 1, 1e-3);
}

// The same marks, composed the same way: the PNG read back in linear light.
TEST(DrawingLight, IsThePngsLightAtTheMapsResolution) {
  ImportanceMap cyan = fixtures::photoLikeMap(200, 150), yellow = cyan;
  cyan.inkRgb[1] = cyan.inkRgb[2] = 1;
  yellow.inkRgb[0] = yellow.inkRgb[1] = 1;
  yellow.domain.origin = {31, 17};  // its own part of the tiling
  Drawing drawing;
  drawing.width = 200, drawing.height = 150;
  drawing.layers = {fixtures::sampledLayer(cyan, 3000, true), fixtures::sampledLayer(yellow, 3000, true)};
  const std::string path = testing::temporaryPath("light.png");
  writeDrawing(drawing, path, {});
  const cv::Scalar png = cv::mean(fixtures::readLinearLight(path));
  const cv::Scalar light = cv::mean(drawingLight(drawing, {}));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(light[c], png[c], 0.005) << "channel " << c;
  EXPECT_GT(light[1] - light[0], 0.1) << "cyan takes red, yellow takes blue: green is lightest";
}

}  // namespace
}  // namespace stipple
