#pragma once
// A mip-map of maxima: a cheap, conservative upper bound of the importance over
// any rectangle, for the exact pruning of section 5.
#include <vector>

#include "core/geometry.hpp"
#include "core/importance_view.hpp"

namespace stipple {

class MaxPyramid {
 public:
  explicit MaxPyramid(ImportanceView base);

  // Importance of the pixel containing p; 0 outside the image.
  float valueAt(Vec2 p) const;
  // An upper bound of the importance over the pixels meeting [x0,x1]x[y0,y1]
  // (never below the true maximum); 0 when the box misses the image.
  float maxOver(double x0, double y0, double x1, double y1) const;

  const ImportanceView& base() const { return base_; }
  int levels() const { return static_cast<int>(levels_.size()) + 1; }
  double sum() const { return sum_; }
  float maximum() const;

 private:
  struct Level {
    int width, height;
    std::vector<float> values;
  };
  float cell(int level, int x, int y) const;

  ImportanceView base_;
  std::vector<Level> levels_;  // levels_[j-1] holds blocks of 2^j x 2^j pixels
  double sum_ = 0;
};

}  // namespace stipple
