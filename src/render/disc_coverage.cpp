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
// A pixel row at a time: the pixels inside the disc's span on all its sample rows are
// set whole (a large dot's inside costs a store a pixel), the rest sample row by row.
void DiscCoverage::add(double x, double y, double r) {
  if (!(r > 0)) return;
  constexpr int n = kSamples;
  const double sx = x * n - 0.5, sy = y * n - 0.5, sr = r * n;
  const long rowLast = static_cast<long>(height_) * n - 1, columnLast = static_cast<long>(width_) * n - 1;
  const long top = std::max(0L, ceilOf(sy - sr));
  const long bottom = std::min(rowLast, floorOf(sy + sr));
  for (long first = top - top % n; first <= bottom; first += n) {
    long left[n], right[n];  // each sample row's span of sample columns (empty: left > right)
    long innerLeft = 0, innerRight = columnLast;  // the span every sample row has
    for (int s = 0; s < n; ++s) {
      const long j = first + s;
      const double half = j < top || j > bottom ? -1 : std::sqrt(std::max(0.0, sr * sr - (j - sy) * (j - sy)));
      left[s] = half < 0 ? 1 : std::max(0L, ceilOf(sx - half));
      right[s] = half < 0 ? 0 : std::min(columnLast, floorOf(sx + half));
      innerLeft = std::max(innerLeft, left[s]), innerRight = std::min(innerRight, right[s]);
    }
    uint64_t* row = &bits_[static_cast<size_t>(first / n) * width_];
    long fullFirst = (innerLeft + n - 1) / n, fullLast = (innerRight + 1) / n - 1;  // pixels wholly inside
    if (innerLeft > innerRight || fullFirst > fullLast) fullFirst = columnLast + 1, fullLast = columnLast;
    for (long px = fullFirst; px <= fullLast; ++px) row[px] = ~uint64_t{0};
    for (int s = 0; s < n; ++s) {
      if (left[s] > right[s]) continue;
      const int shift = s * n;
      for (long px = left[s] / n; px <= right[s] / n; ++px) {
        if (px == fullFirst) px = fullLast + 1;
        if (px > right[s] / n) break;
        const int from = px == left[s] / n ? static_cast<int>(left[s] % n) : 0;
        const int to = px == right[s] / n ? static_cast<int>(right[s] % n) : n - 1;
        const uint64_t columns = (0xFFu >> (n - 1 - to)) & (0xFFu << from) & 0xFFu;
        row[px] |= columns << shift;
      }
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
