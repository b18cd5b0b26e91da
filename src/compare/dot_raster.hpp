#pragma once
// Stipples back to darkness images, so that they can be compared with the
// original and with binary halftones pixel by pixel.
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.hpp"

namespace stipple {

// The radius at which `count` round dots cover as much area as the map's
// darkness: count · π r² = ∫ darkness (0 when there is nothing to cover).
double coverageMatchedRadius(double darknessIntegral, size_t count);

// Black round dots of `radius` pixels at `centres` (pixel coordinates, pixel
// (i, j) covering [i, i+1) x [j, j+1)), antialiased by Cairo, as darkness
// (CV_32FC1 in [0, 1], 1 = fully covered); overlaps do not add up past 1.
cv::Mat rasteriseDots(const std::vector<Vec2>& centres, double radius, int width, int height);

}  // namespace stipple
