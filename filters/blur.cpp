#include "filters/blur.hpp"

#include <opencv2/imgproc.hpp>

namespace stipple {

namespace {

// Mirrored borders: no dark or light rim appears at the image edge.
void applyBlur(FilterImage& image, const FilterArgs& args) {
  const double sigma = args.number("sigma");
  cv::GaussianBlur(image.pixels, image.pixels, cv::Size(0, 0), sigma, sigma, cv::BORDER_REFLECT);
}

}  // namespace

FilterInfo blurFilter() {
  return {"blur",
          "Gaussian blur of the importance (mirrored borders); keeps the mean, so the number of dots per "
          "area stays the same on average.",
          FilterStage::Importance,
          {numberParam("sigma", "standard deviation in pixels", 1, 0.1, 500)},
          applyBlur};
}

}  // namespace stipple
