#pragma once
// A mip-map of maxima: a cheap, conservative upper bound of the importance over
// any rectangle, for the exact pruning of section 5.
#include <algorithm>
#include <bit>
#include <vector>

#include "core/geometry.hpp"
#include "core/importance_view.hpp"

namespace stipple {

class MaxPyramid {
 public:
  explicit MaxPyramid(ImportanceView base);

  // Importance of the pixel containing p; 0 outside the image.
  float valueAt(Vec2 p) const {
    const float* pixel = pixelAt(p);
    return pixel ? *pixel : 0.0f;
  }
  // The pixel containing p, or nullptr outside the image.
  const float* pixelAt(Vec2 p) const {
    if (!(p.x >= 0 && p.y >= 0 && p.x < base_.width && p.y < base_.height)) return nullptr;
    return base_.data + static_cast<std::ptrdiff_t>(p.y) * base_.stride + static_cast<std::ptrdiff_t>(p.x);
  }

  // An upper bound of the importance over the pixels meeting [x0,x1]x[y0,y1],
  // never below the true maximum and never above that of a box containing it;
  // 0 when the box misses the image.
  float maxOver(double x0, double y0, double x1, double y1) const {
    if (!(x1 >= 0 && y1 >= 0 && x0 < base_.width && y0 < base_.height)) return 0;
    // Clamped as doubles first: a far-away tile's corners overflow int.
    const int ix0 = static_cast<int>(std::max(0.0, x0)), iy0 = static_cast<int>(std::max(0.0, y0));
    const int ix1 = static_cast<int>(std::min(base_.width - 1.0, x1));
    const int iy1 = static_cast<int>(std::min(base_.height - 1.0, y1));
    // At level j a span shorter than 2^j meets at most two cells per axis.
    const auto span = static_cast<unsigned>(std::max(ix1 - ix0, iy1 - iy0));
    const int j = std::min(static_cast<int>(std::bit_width(span)), top_);
    const Level& l = levels_[static_cast<size_t>(j)];
    const int cx0 = ix0 >> j, cx1 = ix1 >> j, cy0 = iy0 >> j, cy1 = iy1 >> j;
    const float* row0 = l.data + static_cast<std::ptrdiff_t>(cy0) * l.stride;
    const float* row1 = l.data + static_cast<std::ptrdiff_t>(cy1) * l.stride;
    return std::max(std::max(row0[cx0], row0[cx1]), std::max(row1[cx0], row1[cx1]));
  }

  const ImportanceView& base() const { return base_; }
  int levels() const { return top_ + 1; }
  double sum() const { return sum_; }
  float maximum() const { return base_.empty() ? 0 : levels_.back().data[0]; }

 private:
  struct Level {
    const float* data;
    std::ptrdiff_t stride;
    int width, height;
  };

  ImportanceView base_;
  std::vector<std::vector<float>> storage_;  // levels 1.. : blocks of 2^j x 2^j pixels
  std::vector<Level> levels_;                // level 0 is the base map itself
  int top_ = 0;
  double sum_ = 0;
};

}  // namespace stipple
