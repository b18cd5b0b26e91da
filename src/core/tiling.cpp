#include "core/tiling.hpp"

namespace stipple {

// Unturned, the tiling's edges, and so its rows of points, ran parallel to
// the image's sides, one row 1.25 px inside the top edge: a band of half the
// mean spacing there held 1.42 times its share of raw points, the bottom
// 0.73. Turned halfway between two of its directions (π/20), every row
// crosses the borders at 9° or more: the worst band over three shapes and
// three counts is within 0.105 of its share (1.0 unturned; 0.15 at -9°, 0.12
// at 7.3°; Sampler.EveryBorderBandHoldsItsShareOfRawPoints).
double tilingTurn() { return kPi / 20; }

Tile rootTile(double referenceSize) {
  Tile root;
  root.type = TileType::F;
  root.scale = 2 * referenceSize;
  // Turned about the origin with the directions (tilingTurn()); it still covers
  // the square with room to spare (the nearest corner 0.09·referenceSize from an edge at a turn of ±9°).
  const Vec2 unturned{-root.scale * (kPhi * kPhi / 2 - 0.25), -root.scale * 0.125};
  const double c = std::cos(tilingTurn()), s = std::sin(tilingTurn());
  root.p1 = {c * unturned.x - s * unturned.y, s * unturned.x + c * unturned.y};
  root.dir = 15;
  return root;
}

double triangleArea(const Tile& t) {
  const TriangleVertices v = vertices(t);
  return 0.5 * std::abs(cross(v.p2 - v.p1, v.p3 - v.p1));
}

}  // namespace stipple
