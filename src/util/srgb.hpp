#pragma once
// The sRGB curve, for image input, the PNG back end and the comparisons alike.

namespace stipple {

// The sRGB transfer function, decoded (IEC 61966-2-1).
float srgbToLinear(float encoded);
// Its inverse, for linear light clamped to [0, 1]: what a PNG stores.
double linearToSrgb(double linear);

}  // namespace stipple
