#pragma once
// The importance map handed from the adapters to the core sampler (a view of it: view()).
// The standard library and the core only: the adapters' OpenCV views of a map are in
// model_cv/importance_mat.hpp.
#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/importance_view.hpp"
#include "core/sampling_domain.hpp"

namespace stipple {

// Row-major floats, row 0 at the top, `stride` floats from one row to the next. Copies
// share the pixels (a layer and its copies look at one map of up to hundreds of MB, as
// they did when the map was a cv::Mat). The buffer is one this type allocates, or one an
// adapter hands over with its owner (model_cv/importance_mat.hpp adopts a cv::Mat's
// without a copy); a null owner borrows pixels that must outlive the image.
class FloatImage {
 public:
  FloatImage() = default;
  // A new packed buffer, every pixel `fill`.
  FloatImage(int width, int height, float fill = 0)
      : width_(width), height_(height), stride_(width) {
    auto pixels = std::make_shared<std::vector<float>>(static_cast<size_t>(width) * static_cast<size_t>(height), fill);
    data_ = pixels->data();
    owner_ = std::move(pixels);
  }
  FloatImage(float* data, int width, int height, std::ptrdiff_t stride, std::shared_ptr<void> owner)
      : data_(data), width_(width), height_(height), stride_(stride), owner_(std::move(owner)) {}

  int width() const { return width_; }
  int height() const { return height_; }
  std::ptrdiff_t stride() const { return stride_; }  // floats between rows
  bool empty() const { return data_ == nullptr || width_ <= 0 || height_ <= 0; }
  float* row(int y) { return data_ + static_cast<std::ptrdiff_t>(y) * stride_; }
  const float* row(int y) const { return data_ + static_cast<std::ptrdiff_t>(y) * stride_; }
  float& at(int x, int y) { return row(y)[x]; }
  float at(int x, int y) const { return row(y)[x]; }
  float* data() { return data_; }
  const float* data() const { return data_; }
  ImportanceView view() const { return {data_, width_, height_, stride_}; }

 private:
  float* data_ = nullptr;
  int width_ = 0, height_ = 0;
  std::ptrdiff_t stride_ = 0;
  std::shared_ptr<void> owner_;
};

struct ImportanceMap {
  FloatImage values;  // finite and >= 0, row 0 at the top (the sampler's precondition)
  // Where the map sits in the fixed tiling (see SamplingDomain). Crop filters
  // move `domain.origin`; resize filters scale it and `domain.referenceSize`.
  SamplingDomain domain;
  std::string name = "ink";  // layer name (e.g. "cyan" in per-channel modes)
  double inkRgb[3] = {0, 0, 0};  // colour that draws this layer

  int width() const { return values.width(); }
  int height() const { return values.height(); }
  ImportanceView view() const { return values.view(); }
};

}  // namespace stipple
