#include "filters/resize.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "util/error.hpp"
#include "util/pixel_limit.hpp"

namespace stipple {

namespace {

// One factor for both axes: the tiling's reference frame can only scale uniformly.
double scaleFactor(const cv::Mat& pixels, const FilterArgs& args) {
  if (args.given("width") && args.given("height"))
    throw UserError("filter resize: give width or height, not both (the aspect ratio is kept)");
  if (args.given("width")) return args.number("width") / pixels.cols;
  if (args.given("height")) return args.number("height") / pixels.rows;
  return args.number("scale");
}

double scaled(int size, double factor) { return std::max(1.0, std::round(size * factor)); }

void applyResize(FilterImage& image, const FilterArgs& args) {
  const double factor = scaleFactor(image.pixels, args);
  const double width = scaled(image.pixels.cols, factor), height = scaled(image.pixels.rows, factor);
  // The limit of the images read, before the map is made (scale:16 on a 12 MP photo
  // would take 25 GB), and in double: a side past INT_MAX would wrap.
  checkPixelLimit(width, height, "filter resize");
  const cv::Size size(static_cast<int>(width), static_cast<int>(height));
  cv::Mat resized;
  // Area averaging when shrinking keeps the mean importance; bilinear when enlarging.
  cv::resize(image.pixels, resized, size, 0, 0, factor < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  image.pixels = resized;
  image.domain.referenceSize *= factor;
  image.domain.origin = factor * image.domain.origin;
}

}  // namespace

FilterInfo resizeFilter() {
  return {"resize",
          "Scales the image by one factor (aspect kept), and the sampling domain with it, so a crop "
          "before or after still sees the same points. Area averaging when shrinking.",
          FilterStage::Either,
          {numberParam("scale", "size factor", 1, 0.001, 16),
           integerParam("width", "new width in pixels instead of scale", 0, 1, 100000).notSet(),
           integerParam("height", "new height in pixels instead of scale", 0, 1, 100000).notSet()},
          applyResize,
          {.streaming = needsTheWholePicture("it changes the picture's size, of which the bands and the sampling "
                                             "domain are cut; resize the file first")}};
}

}  // namespace stipple
