#pragma once
// Uniform random (white-noise) point sets for the tests, reproducible by seed.
#include <random>
#include <vector>

#include "core/geometry.hpp"

namespace stipple {

inline std::vector<Vec2> whiteNoise(size_t n, Rect r, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(r.x0, r.x1), uy(r.y0, r.y1);
  std::vector<Vec2> points(n);
  for (Vec2& p : points) p = {ux(rng), uy(rng)};
  return points;
}

}  // namespace stipple
