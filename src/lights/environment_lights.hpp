#pragma once
// The paper's case study (section 5): an HDR environment map reduced to a few
// hundred point lights, by sampling its solid-angle-weighted luminance.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/correction_table.hpp"
#include "core/geometry.hpp"
#include "model/importance_map.hpp"
#include "pipeline/stipple_job.hpp"

namespace stipple {

// Latitude-longitude (equirectangular) maps: column u -> azimuth φ = 2π(u+½)/W,
// row v -> polar angle θ = π(v+½)/H from +y (up). Direction
// (sin θ cos φ, cos θ, sin θ sin φ).
struct Direction {
  double x, y, z;
};
Direction latLongDirection(double u, double v, int width, int height);

struct EnvironmentLight {
  Direction direction;
  Vec2 pixel;             // where it was sampled, in map pixels
  double rgb[3];          // power: Σ radiance · solid angle over its Voronoi cell on the sphere
  double solidAngle;      // of that cell, in steradians
};

struct LightsOptions {
  size_t count = 300;
  const CorrectionTable* correction = &defaultCorrectionTable();  // relaxation table; nullptr: raw samples
  unsigned threads = 1;
};

struct LightsResult {
  std::vector<EnvironmentLight> lights;
  double totalRgb[3] = {0, 0, 0};  // of the whole map: the lights' powers add up to it
  double samplingSeconds = 0;      // importance + sampling, as the paper times it
  double integrationSeconds = 0;   // assigning every pixel's power to its nearest light
};

// The importance the lights are sampled from: luminance times the pixel's solid
// angle (∝ sin θ), as a map of the whole sphere for the sample stage.
ImportanceMap lightImportance(const cv::Mat& radiance);

// The main job's placement settings for the lights: exactly options.count points, the
// table, no Lloyd stage, the sampler's threads (pipeline/stipple_job.hpp).
StippleJob lightsPlacement(const LightsOptions& options);

// `radiance` is linear RGB (CV_32FC3), as read from an HDR file. The stages: the
// importance (lightImportance), then the main job's sample and relax stage
// (sampleLayer with lightsPlacement), then each pixel's power to its nearest light.
LightsResult environmentLights(const cv::Mat& radiance, const LightsOptions& options);

}  // namespace stipple
