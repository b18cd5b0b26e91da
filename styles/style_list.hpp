#pragma once
// The styles' declarations, one per file in styles/, for the explicit list in registry.cpp.
#include "styles/style.hpp"

namespace stipple {

StyleInfo dotsStyle();      // styles/dots.cpp
StyleInfo squaresStyle();   // styles/squares.cpp
StyleInfo ellipsesStyle();  // styles/ellipses.cpp
StyleInfo strokesStyle();   // styles/strokes.cpp
StyleInfo glyphStyle();     // styles/glyph.cpp

}  // namespace stipple
