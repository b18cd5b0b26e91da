// The explicit list of styles: a static library cannot drop an entry here,
// as it can drop self-registering objects nobody references.
#include "styles/style_list.hpp"

namespace stipple {

std::vector<StyleInfo> styleCatalogue() {
  return {dotsStyle(), squaresStyle(), ellipsesStyle(), strokesStyle(), glyphStyle()};
}

}  // namespace stipple
