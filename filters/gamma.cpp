#include "filters/gamma.hpp"

namespace stipple {

namespace {

void applyGamma(FilterImage& image, const FilterArgs& args) { cv::pow(image.pixels, args.number("gamma"), image.pixels); }

}  // namespace

FilterInfo gammaFilter() {
  return {"gamma",
          "Raises the importance to a power: gamma > 1 lightens the mid-tones (fewer dots there), "
          "gamma < 1 darkens them. 0 and 1 stay fixed.",
          FilterStage::Importance,
          {numberParam("gamma", "the exponent", 1, 0.05, 20)},
          applyGamma,
          {.streaming = streamsPointwise()}};
}

}  // namespace stipple
