#pragma once
// Points bucketed by a uniform grid of square cells (a counting sort): the
// neighbour searches of the metrics and of the pair rule.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"

namespace stipple {

class PointGrid {
 public:
  // The `count` points position(i) in cells of side `cell` from bounds' corner;
  // a point outside `bounds` goes to the nearest edge cell. 4 bytes a point and a cell.
  template <class Position>
  PointGrid(size_t count, Position&& position, Rect bounds, double cell) : x0_(bounds.x0), y0_(bounds.y0), cell_(cell) {
    columns_ = std::max(1, static_cast<int>(std::ceil(bounds.width() / cell_)));
    rows_ = std::max(1, static_cast<int>(std::ceil(bounds.height() / cell_)));
    start_.assign(static_cast<size_t>(columns_) * static_cast<size_t>(rows_) + 1, 0);
    for (size_t i = 0; i < count; ++i) ++start_[cellOf(position(i)) + 1];
    for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    order_.resize(count);
    for (size_t i = 0; i < count; ++i) order_[start_[cellOf(position(i))]++] = static_cast<uint32_t>(i);
    // Each cell's start moved to its end: shift back by one cell.
    for (size_t c = start_.size() - 1; c > 0; --c) start_[c] = start_[c - 1];
    start_[0] = 0;
  }

  int columns() const { return columns_; }
  int rows() const { return rows_; }
  double cell() const { return cell_; }
  // The cell's column and row of a position (clamped to the grid).
  int column(double x) const { return clampedCell((x - x0_) / cell_, columns_); }
  int row(double y) const { return clampedCell((y - y0_) / cell_, rows_); }

  // Calls visit(j) for every point j in cell (x, y); none outside the grid.
  template <class Visit>
  void forEachInCell(int x, int y, Visit&& visit) const {
    if (x < 0 || y < 0 || x >= columns_ || y >= rows_) return;
    const size_t c = static_cast<size_t>(y) * static_cast<size_t>(columns_) + static_cast<size_t>(x);
    for (uint32_t k = start_[c]; k < start_[c + 1]; ++k) visit(order_[k]);
  }

  // Calls visit(j) for every point in the cells that the disc of `radius` about p touches.
  template <class Visit>
  void forEachNear(Vec2 p, double radius, Visit&& visit) const {
    const int cx0 = column(p.x - radius), cx1 = column(p.x + radius);
    for (int cy = row(p.y - radius); cy <= row(p.y + radius); ++cy) {
      const size_t first = static_cast<size_t>(cy) * static_cast<size_t>(columns_);
      for (uint32_t k = start_[first + static_cast<size_t>(cx0)]; k < start_[first + static_cast<size_t>(cx1) + 1]; ++k)
        visit(order_[k]);
    }
  }

 private:
  static int clampedCell(double at, int cells) {
    return static_cast<int>(std::clamp(at, 0.0, static_cast<double>(cells - 1)));
  }
  size_t cellOf(Vec2 p) const {
    return static_cast<size_t>(row(p.y)) * static_cast<size_t>(columns_) + static_cast<size_t>(column(p.x));
  }

  double x0_, y0_, cell_;
  int columns_ = 1, rows_ = 1;
  std::vector<uint32_t> start_;  // first index in order_ of each cell (cells + 1 entries)
  std::vector<uint32_t> order_;  // point indices grouped by cell
};

}  // namespace stipple
