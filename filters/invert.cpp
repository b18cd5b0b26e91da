#include "filters/invert.hpp"

namespace stipple {

namespace {

void applyInvert(FilterImage& image, const FilterArgs&) {
  cv::min(image.pixels, 1.0, image.pixels);
  cv::subtract(1.0, image.pixels, image.pixels);
}

}  // namespace

FilterInfo invertFilter() {
  return {"invert",
          "1 - importance (importance first clipped to 1): light areas get the dots, for white dots on "
          "black. --invert appends it last.",
          FilterStage::Importance, {}, applyInvert, {.streaming = streamsPointwise()}};
}

}  // namespace stipple
