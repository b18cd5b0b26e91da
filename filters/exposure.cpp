#include "filters/exposure.hpp"

#include <cmath>

namespace stipple {

namespace {

void applyExposure(FilterImage& image, const FilterArgs& args) {
  image.pixels *= std::exp2(args.number("stops"));
}

}  // namespace

FilterInfo exposureFilter() {
  return {"exposure",
          "Plain exposure: multiplies linear light by 2^stops; light above 1 is clipped to white when the "
          "darkness is formed. Naming it turns off the automatic HDR tone mapping.",
          FilterStage::Light,
          {numberParam("stops", "exposure change in photographic stops", 0, -30, 30)},
          applyExposure,
          {.mapsTone = true, .streaming = streamsPointwise()}};
}

}  // namespace stipple
