#include "filters/blur.hpp"

namespace stipple {

namespace {

void applyBlur(FilterImage& image, const FilterArgs& args) { blurMirrored(image.pixels, image.pixels, args.number("sigma")); }

int blurReach(const FilterArgs& args) { return gaussianReach(args.number("sigma")); }

}  // namespace

FilterInfo blurFilter() {
  return {"blur",
          "Gaussian blur of the importance (mirrored borders); keeps the mean, so the number of dots per "
          "area stays the same on average.",
          FilterStage::Importance,
          {numberParam("sigma", "standard deviation in pixels", 1, 0.1, 500)},
          applyBlur,
          {.streaming = streamsWithRowsAround(blurReach, "the rows the kernel reaches, about 4 sigma,")}};
}

}  // namespace stipple
