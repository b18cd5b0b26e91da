#include "core/tiling.hpp"

namespace stipple {

Tile rootTile(double referenceSize) {
  Tile root;
  root.type = TileType::F;
  root.scale = 2 * referenceSize;
  root.p1 = {-root.scale * (kPhi * kPhi / 2 - 0.25), -root.scale * 0.125};
  root.dir = 15;
  return root;
}

double triangleArea(const Tile& t) {
  const TriangleVertices v = vertices(t);
  return 0.5 * std::abs(cross(v.p2 - v.p1, v.p3 - v.p1));
}

}  // namespace stipple
