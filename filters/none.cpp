#include "filters/none.hpp"

namespace stipple {

FilterInfo noneFilter() {
  return {"none",
          "Turns off every automatic step (the HDR default tone mapping); alone, the importance is exactly "
          "the darkness 1 - linear luminance, clamped to [0, 1].",
          FilterStage::Either, {}, [](FilterImage&, const FilterArgs&) {}, {.turnsDefaultsOff = true, .streaming = streamsPointwise()}};
}

}  // namespace stipple
