#pragma once
// The comparison's pictures: each method's rendering and a labelled contact sheet.
#include <string>
#include <vector>

#include "compare/compare_runner.hpp"

namespace stipple {

// <folder>/<method>.png for every row, at the input's resolution.
void writeRenderings(const std::vector<MethodRow>& rows, const std::string& folder);

// The original and every rendering side by side as 1:1 crops of the image's
// centre (at most kSheetTile pixels square, so halftone structure stays
// visible), each labelled with its name and PSNR at the best shift.
inline constexpr int kSheetTile = 256;
void writeContactSheet(const cv::Mat& original, const std::vector<MethodRow>& rows, const std::string& path);

}  // namespace stipple
