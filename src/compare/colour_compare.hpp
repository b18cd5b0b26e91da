#pragma once
// `stipple compare` on a colour image: colour methods beside the grey ones.
// The image is separated into ink maps as the main command's --color rgb and
// --color cmyk separate it; each ink is halftoned by Floyd–Steinberg (one
// binary layer per ink) or stippled as `stipple IMAGE --color MODE -n N`
// places and draws its points. Every result is composed in linear light as
// inks on paper, and measured against the image through the eye filter.
#include <cstddef>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "model/importance_map.hpp"

namespace stipple {

struct ColourInput {
  cv::Mat light;                           // CV_32FC3: the image in linear light, R G B in [0, 1]
  std::vector<ImportanceMap> rgbInks;      // cyan, magenta, yellow: 1 − R, 1 − G, 1 − B
  std::vector<ImportanceMap> cmykInks;     // with grey-component replacement (io/importance_source.cpp)
  size_t points = 0;                       // the stipples' dots, all inks together
};

// The image's ink maps, or nothing (light empty) when it has no colour: every
// pixel has R = G = B. `points` 0: as many dots as give each ink's map dots
// of radius 1.5 px (the grey comparison's rule, over all inks).
ColourInput loadColourInput(const std::string& path, const std::vector<std::string>& filters, size_t points);

struct ColourError {
  double psnr = 0;        // 10 log10(1 / MSE) over the three linear RGB channels of the blurred pair
  double meanDeltaE = 0;  // mean CIEDE2000 per pixel of the blurred pair
  double toneDeltaE = 0;  // CIEDE2000 of the two images' mean colours (unblurred)
};
// `rendering` against `reference`, both CV_32FC3 linear light, blurred by the eye filter of `sigma` px.
ColourError compareColours(const cv::Mat& reference, const cv::Mat& rendering, double sigma);

struct ColourRow {
  std::string name, parameters;
  size_t marks = 0;       // ink pixels or dots, all inks together
  double medianSeconds = 0;
  ColourError error;
  cv::Mat light;          // the rendering, CV_32FC3 linear light
};

// The colour methods, in report order: fs-rgb, fs-cmyk, stipple-rgb,
// stipple-cmyk. Each runs `runs` times (the median time: the halftone or the
// placing of every ink's points; not the drawing or the measures).
std::vector<ColourRow> runColourComparison(const ColourInput& input, double sigma, int runs);

// The light of binary ink layers (CV_32FC1, 0 or 1, one per map, in the maps'
// order) composed as inks on paper: Π (1 − h(1 − r_ink)) per channel.
cv::Mat composedHalftones(const std::vector<cv::Mat>& halftones, const std::vector<ImportanceMap>& inks);

std::string colourResultsCsv(const std::vector<ColourRow>& rows);
std::string colourResultsTable(const std::vector<ColourRow>& rows);

}  // namespace stipple
