#pragma once
#include <array>

#include "filters/filter.hpp"

namespace stipple {
// Light: RGB to one channel with chosen weights.
FilterInfo luminanceFilter();

// Rec. 709 / sRGB weights for linear light.
inline constexpr std::array<float, 3> kRec709Weights{0.2126f, 0.7152f, 0.0722f};

// The step's weights, normalised to sum 1; UserError when they are all 0.
std::array<float, 3> luminanceWeights(const FilterArgs& args);
}  // namespace stipple
