#include "filters/brightness.hpp"

namespace stipple {

namespace {

// Brighter picture = less darkness: I - amount, clipped to [0, 1].
void applyBrightness(FilterImage& image, const FilterArgs& args) {
  mapAffineClipped(image.pixels, 1, -args.number("amount"));
}

}  // namespace

FilterInfo brightnessFilter() {
  return {"brightness",
          "Brightens (amount > 0) or darkens (amount < 0) the picture: importance - amount, clipped to [0, 1].",
          FilterStage::Importance,
          {numberParam("amount", "added to the brightness, in units of full white", 0, -1, 1)},
          applyBrightness,
          {.streaming = streamsPointwise()}};
}

}  // namespace stipple
