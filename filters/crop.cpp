#include "filters/crop.hpp"

#include <string>

#include "util/error.hpp"

namespace stipple {

cv::Rect cropRectangle(cv::Size pixels, const FilterArgs& args) {
  const int x = args.integer("x"), y = args.integer("y");
  if (x >= pixels.width || y >= pixels.height)
    throw UserError("filter crop: corner " + std::to_string(x) + "," + std::to_string(y) + " is outside the " +
                    std::to_string(pixels.width) + "x" + std::to_string(pixels.height) + " image");
  const int width = args.given("width") ? args.integer("width") : pixels.width - x;
  const int height = args.given("height") ? args.integer("height") : pixels.height - y;
  if (x + width > pixels.width || y + height > pixels.height)
    throw UserError("filter crop: " + std::to_string(width) + "x" + std::to_string(height) + " at " +
                    std::to_string(x) + "," + std::to_string(y) + " does not fit the " +
                    std::to_string(pixels.width) + "x" + std::to_string(pixels.height) + " image");
  return {x, y, width, height};
}

namespace {

// A view, not a copy: later filters work on the crop only.
void applyCrop(FilterImage& image, const FilterArgs& args) {
  const cv::Rect r = cropRectangle(image.pixels.size(), args);
  image.pixels = image.pixels(r);
  image.domain.origin = image.domain.origin + Vec2{static_cast<double>(r.x), static_cast<double>(r.y)};
}

}  // namespace

FilterInfo cropFilter() {
  return {"crop",
          "Keeps a rectangle of the image. The sampling domain moves with it, so the crop gets exactly the "
          "points the full image has inside it. Width and height default to the rest of the image.",
          FilterStage::Either,
          {integerParam("x", "left edge, pixels", 0, 0, 1e6),
           integerParam("y", "top edge, pixels", 0, 0, 1e6),
           integerParam("width", "pixels", 0, 1, 1e6).notSet(),
           integerParam("height", "pixels", 0, 1, 1e6).notSet()},
          applyCrop,
          {.readerRegion = cropRectangle,
           .streaming = needsTheWholePicture("it moves the picture's frame, of which the bands and the sampling "
                                             "domain are cut; crop the file first")}};
}

}  // namespace stipple
