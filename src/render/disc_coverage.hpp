#pragma once
// Coverage of many discs on a pixel grid, for PNGs of dots (render/cairo_render.cpp): each
// pixel holds 8 x 8 sample points (one bit each), a disc sets the bits of the samples inside
// it, and a pixel's coverage is the share of its bits set. Overlapping discs are their union, exactly
// at the samples, and the mean area is right for any position (the samples are a grid),
// so the tone in linear light is that of the exact drawing; one pass, no scan converter.
// Internal to src/render.
#include <cstdint>
#include <vector>

namespace stipple {

class DiscCoverage {
 public:
  DiscCoverage(int width, int height);
  // A disc centred at (x, y) pixels of radius r pixels; the parts off the grid are dropped.
  void add(double x, double y, double r);
  // The coverage of pixel (x, y): the share of its 64 samples inside a disc, in 0..64.
  int samplesCovered(int x, int y) const;
  // Coverage as bytes 0..255 into a row-major buffer with `stride` bytes per row.
  void toAlpha(unsigned char* out, int stride) const;
  int width() const { return width_; }
  int height() const { return height_; }

  static constexpr int kSamples = 8;  // per pixel side

 private:
  int width_, height_;
  std::vector<uint64_t> bits_;  // one word per pixel; bit 8 * row + column
};

}  // namespace stipple
