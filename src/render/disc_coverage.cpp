#include "render/disc_coverage.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace stipple {

namespace {

// std::floor and std::ceil are library calls on the baseline x86-64 target; this loop
// makes four per sample row.
long floorOf(double v) {
  const long i = static_cast<long>(v);
  return i > v ? i - 1 : i;
}
long ceilOf(double v) { return -floorOf(-v); }

}  // namespace

DiscCoverage::DiscCoverage(int width, int height)
    : width_(width), height_(height), bits_(static_cast<size_t>(width) * static_cast<size_t>(height), 0) {}

// Sample s of a pixel row or column sits at (s + 0.5) / kSamples; in sample units the
// samples are the integers, and the disc covers sample row j where |j + 0.5 - y| <= r.
void DiscCoverage::add(double x, double y, double r) {
  if (!(r > 0)) return;
  constexpr int n = kSamples;
  const double sx = x * n - 0.5, sy = y * n - 0.5, sr = r * n;
  const long rowLast = static_cast<long>(height_) * n - 1, columnLast = static_cast<long>(width_) * n - 1;
  const long top = std::max(0L, ceilOf(sy - sr));
  const long bottom = std::min(rowLast, floorOf(sy + sr));
  for (long j = top; j <= bottom; ++j) {
    const double half = std::sqrt(std::max(0.0, sr * sr - (j - sy) * (j - sy)));
    const long left = std::max(0L, ceilOf(sx - half));
    const long right = std::min(columnLast, floorOf(sx + half));
    if (left > right) continue;
    uint64_t* row = &bits_[static_cast<size_t>(j / n) * width_];
    const int shift = static_cast<int>(j % n) * n;
    for (long px = left / n; px <= right / n; ++px) {
      const int from = px == left / n ? static_cast<int>(left % n) : 0;
      const int to = px == right / n ? static_cast<int>(right % n) : n - 1;
      const uint64_t columns = (0xFFu >> (n - 1 - to)) & (0xFFu << from) & 0xFFu;
      row[px] |= columns << shift;
    }
  }
}

int DiscCoverage::samplesCovered(int x, int y) const {
  return std::popcount(bits_[static_cast<size_t>(y) * width_ + x]);
}

void DiscCoverage::toAlpha(unsigned char* out, int stride) const {
  constexpr int all = kSamples * kSamples;
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x)
      out[static_cast<size_t>(y) * stride + x] = static_cast<unsigned char>((samplesCovered(x, y) * 255 + all / 2) / all);
}

}  // namespace stipple
