#pragma once
// CIEDE2000 colour differences between colours given in linear-light sRGB,
// through Little CMS (its sRGB profile and cmsCIE2000DeltaE): how far a
// blurred drawing's colour is from the image's, as a viewer judges it.
#include <array>

namespace stipple {

using LinearRgb = std::array<double, 3>;  // linear light, [0, 1] per channel

double deltaE2000(const LinearRgb& a, const LinearRgb& b);

}  // namespace stipple
