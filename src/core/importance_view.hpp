#pragma once
#include <cstddef>

namespace stipple {

// A read-only view of an importance map: finite, non-negative floats, row-major,
// row 0 at the top. Pixel (i, j) covers [i, i+1) x [j, j+1) of image space.
// The adapters (src/io, filters/) guarantee finiteness and non-negativity.
struct ImportanceView {
  const float* data = nullptr;
  int width = 0;
  int height = 0;
  std::ptrdiff_t stride = 0;  // floats between rows

  float at(int x, int y) const { return data[static_cast<std::ptrdiff_t>(y) * stride + x]; }
  bool empty() const { return width <= 0 || height <= 0; }
};

}  // namespace stipple
