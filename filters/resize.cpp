#include "filters/resize.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "util/error.hpp"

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

int scaled(int size, double factor) { return std::max(1, static_cast<int>(std::lround(size * factor))); }

// Far beyond any print: a typo such as scale:16 on a 12 MP photo would take 25 GB.
constexpr double kLargestMegapixels = 400;

void applyResize(FilterImage& image, const FilterArgs& args) {
  const double factor = scaleFactor(image.pixels, args);
  const cv::Size size(scaled(image.pixels.cols, factor), scaled(image.pixels.rows, factor));
  if (static_cast<double>(size.width) * size.height > kLargestMegapixels * 1e6)
    throw UserError("filter resize: " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                    " would exceed " + std::to_string(static_cast<int>(kLargestMegapixels)) + " megapixels");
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
           wholeParam("width", "new width in pixels instead of scale", 0, 1, 100000),
           wholeParam("height", "new height in pixels instead of scale", 0, 1, 100000)},
          applyResize};
}

}  // namespace stipple
