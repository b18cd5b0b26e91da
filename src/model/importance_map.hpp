#pragma once
// The importance map handed from the adapters to the core sampler (a view of it: view()).
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/importance_view.hpp"
#include "core/sampling_domain.hpp"

namespace stipple {

// The core's view of a CV_32FC1 matrix (finite and >= 0, as the core requires): the one
// conversion from OpenCV to the core, for maps and for the darkness of compare's inputs.
inline ImportanceView importanceViewOf(const cv::Mat& values) {
  CV_Assert(values.type() == CV_32FC1);
  return {values.ptr<float>(0), values.cols, values.rows, static_cast<std::ptrdiff_t>(values.step1())};
}

struct ImportanceMap {
  cv::Mat values;  // CV_32FC1, finite and >= 0, row 0 at the top (the sampler's precondition)
  // Where the map sits in the fixed tiling (see SamplingDomain). Crop filters
  // move `domain.origin`; resize filters scale it and `domain.referenceSize`.
  SamplingDomain domain;
  std::string name = "ink";  // layer name (e.g. "cyan" in per-channel modes)
  double inkRgb[3] = {0, 0, 0};  // colour that draws this layer

  int width() const { return values.cols; }
  int height() const { return values.rows; }
  ImportanceView view() const { return importanceViewOf(values); }
};

}  // namespace stipple
