#include "filters/dog.hpp"

#include <opencv2/imgproc.hpp>

namespace stipple {

namespace {

// |G_sigma * I - G_(ratio sigma) * I| * gain: a band-pass edge map (line-like stipples).
void applyDog(FilterImage& image, const FilterArgs& args) {
  const double sigma = args.number("sigma"), wide = sigma * args.number("ratio");
  cv::Mat broad;  // the one extra full-size buffer: the narrow blur is done in place
  blurMirrored(image.pixels, broad, wide);
  blurMirrored(image.pixels, image.pixels, sigma);
  cv::absdiff(image.pixels, broad, image.pixels);
  image.pixels *= args.number("gain");
}

// The outer blur reaches farther than the inner one.
int dogReach(const FilterArgs& args) { return gaussianReach(args.number("sigma") * args.number("ratio")); }

}  // namespace

FilterInfo dogFilter() {
  return {"dog",
          "Difference of Gaussians: replaces the importance by its edges, gain * |blur_sigma - "
          "blur_(ratio*sigma)|; flat areas get no dots.",
          FilterStage::Importance,
          {numberParam("sigma", "inner blur, pixels", 1, 0.1, 200),
           numberParam("ratio", "outer blur / inner blur", 1.6, 1.01, 20),
           numberParam("gain", "multiplies the edge strength", 4, 0.01, 1000)},
          applyDog,
          {.streaming = streamsWithRowsAround(dogReach, "the rows the outer blur's kernel reaches, about 4 ratio sigma,")}};
}

}  // namespace stipple
