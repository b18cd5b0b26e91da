#include "core/max_pyramid.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace stipple {

MaxPyramid::MaxPyramid(ImportanceView base) : base_(base) {
  if (base_.empty()) return;
  for (int y = 0; y < base_.height; ++y) {
    double row = 0;
    for (int x = 0; x < base_.width; ++x) row += base_.at(x, y);
    sum_ += row;
  }
  int w = base_.width, h = base_.height, level = 0;
  while (w > 1 || h > 1) {
    const int nw = (w + 1) / 2, nh = (h + 1) / 2;
    Level next{nw, nh, std::vector<float>(static_cast<size_t>(nw) * nh)};
    for (int y = 0; y < nh; ++y)
      for (int x = 0; x < nw; ++x) {
        float m = 0;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const int sx = 2 * x + dx, sy = 2 * y + dy;
            if (sx < w && sy < h) m = std::max(m, cell(level, sx, sy));
          }
        next.values[static_cast<size_t>(y) * nw + x] = m;
      }
    levels_.push_back(std::move(next));
    w = nw;
    h = nh;
    ++level;
  }
}

float MaxPyramid::cell(int level, int x, int y) const {
  if (level == 0) return base_.at(x, y);
  const Level& l = levels_[static_cast<size_t>(level - 1)];
  return l.values[static_cast<size_t>(y) * l.width + x];
}

float MaxPyramid::valueAt(Vec2 p) const {
  if (!(p.x >= 0 && p.y >= 0 && p.x < base_.width && p.y < base_.height)) return 0;
  return base_.at(static_cast<int>(p.x), static_cast<int>(p.y));
}

float MaxPyramid::maxOver(double x0, double y0, double x1, double y1) const {
  if (base_.empty() || x1 < 0 || y1 < 0 || x0 >= base_.width || y0 >= base_.height) return 0;
  const int ix0 = std::max(0, static_cast<int>(x0)), iy0 = std::max(0, static_cast<int>(y0));
  const int ix1 = std::min(base_.width - 1, static_cast<int>(x1));
  const int iy1 = std::min(base_.height - 1, static_cast<int>(y1));
  // At level j a span shorter than 2^j meets at most two cells per axis.
  const unsigned span = static_cast<unsigned>(std::max(ix1 - ix0, iy1 - iy0));
  const int j = std::min(static_cast<int>(std::bit_width(span)), levels() - 1);
  const int cx0 = ix0 >> j, cx1 = ix1 >> j, cy0 = iy0 >> j, cy1 = iy1 >> j;
  float m = 0;
  for (int y = cy0; y <= cy1; ++y)
    for (int x = cx0; x <= cx1; ++x) m = std::max(m, cell(j, x, y));
  return m;
}

float MaxPyramid::maximum() const {
  if (base_.empty()) return 0;
  return cell(levels() - 1, 0, 0);
}

}  // namespace stipple
