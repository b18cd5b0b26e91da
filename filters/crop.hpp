#pragma once
#include "filters/filter.hpp"

namespace stipple {
// Geometry: a rectangle of the image; moves the sampling domain.
FilterInfo cropFilter();

// The rectangle a crop step keeps of an image of `size` (UserError when it does not
// fit): the reader uses it to read a leading crop directly.
cv::Rect cropRectangle(cv::Size size, const FilterArgs& args);
}  // namespace stipple
