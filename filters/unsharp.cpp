#include "filters/unsharp.hpp"

#include <cmath>

namespace stipple {

namespace {

// I + amount * (I - G_sigma * I); overshoots below 0 are clipped (importance cannot be
// negative), overshoots above 1 are kept: they only mean more dots at the edge.
void applyUnsharp(FilterImage& image, const FilterArgs& args) {
  const double sigma = args.number("sigma"), amount = args.number("amount");
  cv::Mat blurred;
  blurMirrored(image.pixels, blurred, sigma);
  cv::addWeighted(image.pixels, 1 + amount, blurred, -amount, 0, image.pixels);
  clampValues(image.pixels, 0, HUGE_VALF);
}

int unsharpReach(const FilterArgs& args) { return gaussianReach(args.number("sigma")); }

}  // namespace

FilterInfo unsharpFilter() {
  return {"unsharp",
          "Unsharp mask for edge emphasis: I + amount * (I - blur_sigma(I)), clipped below at 0.",
          FilterStage::Importance,
          {numberParam("sigma", "radius of the blur, pixels", 2, 0.1, 500), numberParam("amount", "strength", 1, 0, 20)},
          applyUnsharp,
          {.streaming = streamsWithRowsAround(unsharpReach, "the rows the blur's kernel reaches, about 4 sigma,")}};
}

}  // namespace stipple
