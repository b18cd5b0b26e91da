// The explicit list of filters: adding one means adding a line here (no static
// self-registration, which a static library can silently drop).
#include "filters/blur.hpp"
#include "filters/brightness.hpp"
#include "filters/contrast.hpp"
#include "filters/crop.hpp"
#include "filters/dog.hpp"
#include "filters/exposure.hpp"
#include "filters/filter.hpp"
#include "filters/gamma.hpp"
#include "filters/invert.hpp"
#include "filters/levels.hpp"
#include "filters/luminance.hpp"
#include "filters/none.hpp"
#include "filters/resize.hpp"
#include "filters/tonemap.hpp"
#include "filters/unsharp.hpp"

namespace stipple {

const std::vector<FilterInfo>& filterCatalogue() {
  static const std::vector<FilterInfo> catalogue{
      noneFilter(),
      // light stage
      luminanceFilter(), exposureFilter(), tonemapFilter(),
      // importance stage
      gammaFilter(), brightnessFilter(), contrastFilter(), levelsFilter(), invertFilter(), blurFilter(),
      unsharpFilter(), dogFilter(),
      // geometry, either stage
      resizeFilter(), cropFilter()};
  return catalogue;
}

}  // namespace stipple
