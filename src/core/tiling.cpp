#include "core/tiling.hpp"

namespace stipple {

namespace {

Tile makeChild(const Tile& parent, TileType type, Vec2 p1, int dirOffset, DigitPair digits) {
  Tile child;
  child.type = type;
  child.p1 = p1;
  child.scale = parent.scale / kPhi;
  const int dir = parent.dir + dirOffset;
  child.dir = static_cast<uint8_t>(dir >= 20 ? dir - 20 : dir);
  child.level = static_cast<uint8_t>(parent.level + 1);
  child.value = parent.value + digitPairValue(digits, child.level);
  child.recentDigits = static_cast<uint8_t>((static_cast<unsigned>(digits) << 4) | (parent.recentDigits >> 2));
  return child;
}

}  // namespace

// The table of section 4, row by row. "child i.pk" needs child i's vertices,
// so those children are made first.
int subdivide(const Tile& parent, const TriangleVertices& v, std::array<Tile, 4>& out) {
  using T = TileType;
  using P = DigitPair;
  switch (parent.type) {
    case T::C:
      out[0] = makeChild(parent, T::F, v.p3, 14, P::Zero);
      out[1] = makeChild(parent, T::C, v.p2, 6, P::TenHigh);
      out[2] = makeChild(parent, T::A, vertexP3(out[0]), 1, P::TenHigh);
      return 3;
    case T::D:
      out[0] = makeChild(parent, T::E, v.p2, 6, P::Zero);
      out[1] = makeChild(parent, T::D, vertexP3(out[0]), 14, P::TenHigh);
      return 2;
    case T::E:
      out[0] = makeChild(parent, T::C, v.p3, 12, P::TenHigh);
      out[1] = makeChild(parent, T::E, v.p2, 8, P::OneLow);
      out[2] = makeChild(parent, T::F, v.p1, 0, P::Zero);
      out[3] = makeChild(parent, T::A, vertexP2(out[0]), 7, P::TenHigh);
      return 4;
    case T::F: {
      out[0] = makeChild(parent, T::F, v.p3, 12, P::OneLow);
      const Vec2 fApex = vertexP3(out[0]);
      out[1] = makeChild(parent, T::E, fApex, 0, P::Zero);
      out[2] = makeChild(parent, T::D, vertexP3(out[1]), 8, P::TenHigh);
      out[3] = makeChild(parent, T::A, fApex, 15, P::OneLow);
      return 4;
    }
    default:
      return 0;  // point tiles are never subdivided: their value never changes
  }
}

bool pointChild(const Tile& parent, const TriangleVertices& v, Tile& point) {
  using T = TileType;
  using P = DigitPair;
  Tile helper;
  switch (parent.type) {
    case T::C:
      helper = makeChild(parent, T::F, v.p3, 14, P::Zero);
      point = makeChild(parent, T::A, vertexP3(helper), 1, P::TenHigh);
      return true;
    case T::E:
      helper = makeChild(parent, T::C, v.p3, 12, P::TenHigh);
      point = makeChild(parent, T::A, vertexP2(helper), 7, P::TenHigh);
      return true;
    case T::F:
      helper = makeChild(parent, T::F, v.p3, 12, P::OneLow);
      point = makeChild(parent, T::A, vertexP3(helper), 15, P::OneLow);
      return true;
    default:
      return false;
  }
}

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

int structuralIndex(uint8_t recentDigits) {
  static constexpr int kWeights[6] = {1, 2, 3, 5, 8, 13};  // bit 0 .. bit 5
  int index = 0;
  for (int bit = 0; bit < 6; ++bit)
    if (recentDigits & (1u << bit)) index += kWeights[bit];
  return index;
}

}  // namespace stipple
