#include "filters/levels.hpp"

#include "util/error.hpp"

namespace stipple {

namespace {

void applyLevels(FilterImage& image, const FilterArgs& args) {
  const double black = args.number("black"), white = args.number("white");
  if (white <= black) throw UserError("filter levels: white must be above black");
  mapAffineClipped(image.pixels, 1 / (white - black), -black / (white - black));
}

}  // namespace

FilterInfo levelsFilter() {
  return {"levels",
          "Stretches importance [black, white] to [0, 1] and clips outside it: importance at or below "
          "black gets no dots, at or above white the most. levels=black:0,white:1 just clips to [0, 1].",
          FilterStage::Importance,
          {numberParam("black", "importance mapped to 0", 0, 0, 1), numberParam("white", "importance mapped to 1", 1, 0, 1)},
          applyLevels,
          {.streaming = streamsPointwise()}};
}

}  // namespace stipple
