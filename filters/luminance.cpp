#include "filters/luminance.hpp"

#include "util/error.hpp"

namespace stipple {

std::array<float, 3> luminanceWeights(const FilterArgs& args) {
  const double r = args.number("r"), g = args.number("g"), b = args.number("b");
  const double sum = r + g + b;
  if (sum <= 0) throw UserError("filter luminance: the weights r, g, b must not all be 0");
  return {static_cast<float>(r / sum), static_cast<float>(g / sum), static_cast<float>(b / sum)};
}

namespace {

// Weights are normalised to sum 1 so that white stays white (darkness 0).
void applyLuminance(FilterImage& image, const FilterArgs& args) {
  const std::array<float, 3> w = luminanceWeights(args);
  if (image.pixels.channels() == 1) return;  // grey already (or reduced by the reader with these weights)
  cv::Mat y;
  cv::transform(image.pixels, y, cv::Matx13f(w[0], w[1], w[2]));
  image.pixels = y;
}

}  // namespace

FilterInfo luminanceFilter() {
  return {"luminance",
          "Reduces linear RGB to one channel with the given weights (normalised to sum 1); the default "
          "weights are Rec. 709 / sRGB. Use e.g. r:1,g:0,b:0 to stipple the red record.",
          FilterStage::Light,
          {numberParam("r", "weight of red", 0.2126, 0, 1),
           numberParam("g", "weight of green", 0.7152, 0, 1),
           numberParam("b", "weight of blue", 0.0722, 0, 1)},
          applyLuminance,
          {.readerWeights = luminanceWeights, .streaming = streamsPointwise()}};
}

}  // namespace stipple
