#include "filters/dog.hpp"

#include <opencv2/imgproc.hpp>

namespace stipple {

namespace {

// |G_sigma * I - G_(ratio sigma) * I| * gain: a band-pass edge map (line-like stipples).
void applyDog(FilterImage& image, const FilterArgs& args) {
  const double sigma = args.number("sigma"), wide = sigma * args.number("ratio");
  cv::Mat broad;  // the one extra full-size buffer: the narrow blur is done in place
  cv::GaussianBlur(image.pixels, broad, cv::Size(0, 0), wide, wide, cv::BORDER_REFLECT);
  cv::GaussianBlur(image.pixels, image.pixels, cv::Size(0, 0), sigma, sigma, cv::BORDER_REFLECT);
  cv::absdiff(image.pixels, broad, image.pixels);
  image.pixels *= args.number("gain");
}

}  // namespace

FilterInfo dogFilter() {
  return {"dog",
          "Difference of Gaussians: replaces the importance by its edges, gain * |blur_sigma - "
          "blur_(ratio*sigma)|; flat areas get no dots.",
          FilterStage::Importance,
          {numberParam("sigma", "inner blur, pixels", 1, 0.1, 200),
           numberParam("ratio", "outer blur / inner blur", 1.6, 1.01, 20),
           numberParam("gain", "multiplies the edge strength", 4, 0.01, 1000)},
          applyDog};
}

}  // namespace stipple
