#pragma once
// The edge between the model's plain buffers and OpenCV, for the adapters that run
// OpenCV on a map: a cv::Mat header on a map's pixels, a map adopting a cv::Mat's
// pixels, and the core's view of a matrix. None of them copies a pixel.
#include <memory>
#include <opencv2/core.hpp>
#include <utility>

#include "model/importance_map.hpp"

namespace stipple {

// The core's view of a CV_32FC1 matrix (finite and >= 0, as the core requires): the one
// conversion from OpenCV to the core, for maps and for the darkness of compare's inputs.
inline ImportanceView importanceViewOf(const cv::Mat& values) {
  CV_Assert(values.type() == CV_32FC1);
  return {values.ptr<float>(0), values.cols, values.rows, static_cast<std::ptrdiff_t>(values.step1())};
}

// A CV_32FC1 header on the image's pixels: writes go to the image, and the header is
// valid while the image (or a copy of it) lives. A const image's header is for reading.
inline cv::Mat matOf(const FloatImage& image) {
  if (image.empty()) return {};
  return cv::Mat(image.height(), image.width(), CV_32FC1, const_cast<float*>(image.data()),
                 static_cast<size_t>(image.stride()) * sizeof(float));
}
inline cv::Mat matOf(const ImportanceMap& map) { return matOf(map.values); }
// Not of a temporary: the header would outlive the pixels (keep the map in a variable).
cv::Mat matOf(const FloatImage&&) = delete;
cv::Mat matOf(const ImportanceMap&&) = delete;

// ∫I over the map's pixels: the one sum behind the points per ink and the tone
// rule's mark area, so that a layer styled whole and styled by pieces agree.
inline double importanceSum(const ImportanceMap& map) { return cv::sum(matOf(map))[0]; }

// The matrix's pixels as an image, shared with it (the image keeps the matrix's
// reference count): a filter's result becomes the map without a copy.
inline FloatImage floatImageOf(cv::Mat values) {
  if (values.empty()) return {};
  CV_Assert(values.type() == CV_32FC1);
  auto owner = std::make_shared<cv::Mat>(std::move(values));
  return FloatImage(owner->ptr<float>(0), owner->cols, owner->rows, static_cast<std::ptrdiff_t>(owner->step1()), owner);
}

}  // namespace stipple
