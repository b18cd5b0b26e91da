#include "lights/environment_lights.hpp"

#include <opencv2/flann.hpp>
#include <opencv2/flann/kdtree_single_index.h>

#include <chrono>
#include <cmath>

#include "model_cv/importance_mat.hpp"
#include "pipeline/stipple_job.hpp"

namespace stipple {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double rowSolidAngle(int row, int width, int height) {
  return (2 * kPi / width) * (kPi / height) * std::sin(kPi * (row + 0.5) / height);
}

// Luminance times the pixel's solid angle (∝ sin θ): what a light must carry.
cv::Mat solidAngleWeightedLuminance(const cv::Mat& radiance) {
  cv::Mat importance(radiance.rows, radiance.cols, CV_32FC1);
  for (int v = 0; v < radiance.rows; ++v) {
    const auto* rgb = radiance.ptr<cv::Vec3f>(v);
    auto* out = importance.ptr<float>(v);
    const double weight = std::sin(kPi * (v + 0.5) / radiance.rows);
    for (int u = 0; u < radiance.cols; ++u) {
      const double y = 0.2126 * rgb[u][0] + 0.7152 * rgb[u][1] + 0.0722 * rgb[u][2];
      out[u] = static_cast<float>(std::max(0.0, y) * weight);
    }
  }
  return importance;
}

cv::Mat unitVectors(const std::vector<EnvironmentLight>& lights) {
  cv::Mat m(static_cast<int>(lights.size()), 3, CV_32F);
  for (int i = 0; i < m.rows; ++i) {
    const Direction& d = lights[static_cast<size_t>(i)].direction;
    m.at<float>(i, 0) = static_cast<float>(d.x);
    m.at<float>(i, 1) = static_cast<float>(d.y);
    m.at<float>(i, 2) = static_cast<float>(d.z);
  }
  return m;
}

// Every pixel's radiance · solid angle goes to its nearest light on the sphere
// (its spherical Voronoi cell), so the lights' powers add up to the map's.
void integrateVoronoiCells(const cv::Mat& radiance, std::vector<EnvironmentLight>& lights) {
  const cv::Mat centres = unitVectors(lights);
  // One kd-tree searched without a check limit: exact nearest neighbours
  // (the randomised forest of cv::flann::Index is only approximate).
  cv::flann::GenericIndex<cvflann::L2<float>> index(centres, cvflann::KDTreeSingleIndexParams(8));
  const int w = radiance.cols, h = radiance.rows;
  cv::Mat queries(w, 3, CV_32F), nearest(w, 1, CV_32S), distances(w, 1, CV_32F);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const Direction d = latLongDirection(u + 0.5, v + 0.5, w, h);
      queries.at<float>(u, 0) = static_cast<float>(d.x);
      queries.at<float>(u, 1) = static_cast<float>(d.y);
      queries.at<float>(u, 2) = static_cast<float>(d.z);
    }
    index.knnSearch(queries, nearest, distances, 1, cvflann::SearchParams(cvflann::FLANN_CHECKS_UNLIMITED));
    const double omega = rowSolidAngle(v, w, h);
    const auto* rgb = radiance.ptr<cv::Vec3f>(v);
    for (int u = 0; u < w; ++u) {
      EnvironmentLight& light = lights[static_cast<size_t>(nearest.at<int>(u, 0))];
      for (int c = 0; c < 3; ++c) light.rgb[c] += std::max(0.0f, rgb[u][c]) * omega;
      light.solidAngle += omega;
    }
  }
}

}  // namespace

Direction latLongDirection(double u, double v, int width, int height) {
  const double phi = 2 * kPi * u / width, theta = kPi * v / height;
  return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

ImportanceMap lightImportance(const cv::Mat& radiance) {
  ImportanceMap map;
  map.values = floatImageOf(solidAngleWeightedLuminance(radiance));
  map.domain = SamplingDomain::forImage(map.width(), map.height());
  map.name = "light";
  return map;
}

StippleJob lightsPlacement(const LightsOptions& options) {
  StippleJob job;
  job.points = options.count;
  job.correction = options.correction;
  job.relaxIterations = 0;  // Lloyd would move the lights in the map's pixels, not on the sphere
  job.samplerThreads = options.threads;
  return job;
}

LightsResult environmentLights(const cv::Mat& radiance, const LightsOptions& options) {
  CV_Assert(radiance.type() == CV_32FC3);
  LightsResult result;
  auto start = std::chrono::steady_clock::now();
  const ImportanceMap map = lightImportance(radiance);
  StippleReport report;
  const Layer layer = sampleLayer(map, options.count, lightsPlacement(options), report);
  for (const Stipple& s : layer.points)
    result.lights.push_back({latLongDirection(s.position.x, s.position.y, map.width(), map.height()), s.position,
                             {0, 0, 0}, 0});
  result.samplingSeconds = secondsSince(start);

  start = std::chrono::steady_clock::now();
  if (!result.lights.empty()) integrateVoronoiCells(radiance, result.lights);
  for (int v = 0; v < radiance.rows; ++v) {
    const double omega = rowSolidAngle(v, radiance.cols, radiance.rows);
    const auto* rgb = radiance.ptr<cv::Vec3f>(v);
    for (int u = 0; u < radiance.cols; ++u)
      for (int c = 0; c < 3; ++c) result.totalRgb[c] += std::max(0.0f, rgb[u][c]) * omega;
  }
  result.integrationSeconds = secondsSince(start);
  return result;
}

}  // namespace stipple
