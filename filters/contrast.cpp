#include "filters/contrast.hpp"

namespace stipple {

namespace {

void applyContrast(FilterImage& image, const FilterArgs& args) {
  const double factor = args.number("factor"), pivot = args.number("pivot");
  mapAffineClipped(image.pixels, factor, pivot * (1 - factor));  // (I - pivot) * factor + pivot
}

}  // namespace

FilterInfo contrastFilter() {
  return {"contrast",
          "Scales the importance about a pivot: (I - pivot) * factor + pivot, clipped to [0, 1]; "
          "factor > 1 adds contrast.",
          FilterStage::Importance,
          {numberParam("factor", "contrast factor", 1, 0, 10), numberParam("pivot", "importance that stays fixed", 0.5, 0, 1)},
          applyContrast,
          {.streaming = streamsPointwise()}};
}

}  // namespace stipple
