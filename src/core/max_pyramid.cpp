#include "core/max_pyramid.hpp"

namespace stipple {

MaxPyramid::MaxPyramid(ImportanceView base) : base_(base) {
  if (base_.empty()) return;
  for (int y = 0; y < base_.height; ++y) {
    double row = 0;
    for (int x = 0; x < base_.width; ++x) row += base_.at(x, y);
    sum_ += row;
  }
  levels_.push_back({base_.data, base_.stride, base_.width, base_.height});
  storage_.reserve(32);
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    const Level fine = levels_.back();
    const int w = (fine.width + 1) / 2, h = (fine.height + 1) / 2;
    std::vector<float>& coarse = storage_.emplace_back(static_cast<size_t>(w) * h);
    for (int y = 0; y < h; ++y) {
      const float* r0 = fine.data + static_cast<std::ptrdiff_t>(2 * y) * fine.stride;
      const float* r1 = 2 * y + 1 < fine.height ? r0 + fine.stride : r0;
      for (int x = 0; x < w; ++x) {
        const int x1 = std::min(2 * x + 1, fine.width - 1);
        coarse[static_cast<size_t>(y) * w + x] = std::max(std::max(r0[2 * x], r0[x1]), std::max(r1[2 * x], r1[x1]));
      }
    }
    levels_.push_back({coarse.data(), w, w, h});
  }
  top_ = static_cast<int>(levels_.size()) - 1;
}

}  // namespace stipple
