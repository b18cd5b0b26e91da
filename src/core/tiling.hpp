#pragma once
// The Penrose tiling of half-rhomb triangles and point tiles, and its production
// rules (docs/penrose-sampling.md, sections 3 and 4).
#include <array>
#include <cstdint>

#include "core/fibonacci.hpp"
#include "core/geometry.hpp"

namespace stipple {

// a, b: point tiles; c, d: thin half-rhombs; e, f: fat half-rhombs.
enum class TileType : uint8_t { A, B, C, D, E, F };

// The whole tiling is turned about the reference frame's origin by this
// angle, in radians (tiling.cpp says why and by how much); rootTile turns the
// root to match.
double tilingTurn();

// u(k) = (-sin(kπ/10 + turn), cos(kπ/10 + turn)), k mod 20: every angle of
// the tiling is the turn plus a multiple of π/10, so a table replaces
// trigonometry. Twice round, so that a direction plus an offset below 20 needs no modulo.
inline const std::array<Vec2, 40> kDirections = [] {
  std::array<Vec2, 40> t{};
  for (int k = 0; k < 40; ++k) {
    const double angle = k * kPi / 10 + tilingTurn();
    t[static_cast<size_t>(k)] = {-std::sin(angle), std::cos(angle)};
  }
  return t;
}();
inline Vec2 direction(int k) { return kDirections[static_cast<size_t>(((k % 20) + 20) % 20)]; }

struct Tile {
  Vec2 p1;              // reference point; for point tiles, the sample position
  double scale = 1;     // s; children have s/φ
  uint64_t value = 0;   // F-code value, accumulated as digits are prepended
  TileType type = TileType::F;
  uint8_t dir = 0;      // direction index, 0..19
  uint8_t level = 0;    // number of subdivisions from the root
  uint16_t recentDigits = 0;  // the last 16 F-code digits, the newest (most significant) at bit 15
};

// The D most significant digits of the 2k-digit F-code of a point whose last
// 16 digits at birth are `birthDigits`, carried `steps` levels down to level k:
// the steps prepend 00 pairs, then come the birth code's newest digits (D <= 16).
constexpr unsigned topDigitsAtFrame(uint16_t birthDigits, int steps, int digits) {
  return 2 * steps >= digits ? 0u : (static_cast<unsigned>(birthDigits) >> (16 - digits)) >> (2 * steps);
}

struct TriangleVertices {
  Vec2 p1, p2, p3;
};

// Vertex p2 and p3 of a triangle (section 3); p1 is the reference point.
inline Vec2 vertexP2(const Tile& t) {
  const bool thin = t.type == TileType::C || t.type == TileType::D;
  return t.p1 + (thin ? t.scale : kPhi * kPhi * t.scale) * kDirections[t.dir];
}
inline Vec2 vertexP3(const Tile& t) {
  const bool thin = t.type == TileType::C || t.type == TileType::D;
  return t.p1 + kPhi * t.scale * kDirections[t.dir + (thin ? 4u : 2u)];
}
inline TriangleVertices vertices(const Tile& t) { return {t.p1, vertexP2(t), vertexP3(t)}; }

constexpr bool isPointTile(TileType t) { return t == TileType::A || t == TileType::B; }

namespace detail {
inline Tile makeChild(const Tile& parent, TileType type, Vec2 p1, int dirOffset, DigitPair digits) {
  Tile child;
  child.type = type;
  child.p1 = p1;
  child.scale = parent.scale / kPhi;
  const int dir = parent.dir + dirOffset;
  child.dir = static_cast<uint8_t>(dir >= 20 ? dir - 20 : dir);
  child.level = static_cast<uint8_t>(parent.level + 1);
  child.value = parent.value + digitPairValue(digits, child.level);
  child.recentDigits = static_cast<uint16_t>((static_cast<unsigned>(digits) << 14) | (parent.recentDigits >> 2u));
  return child;
}
}  // namespace detail

// Writes the children of a triangle tile (c, d, e or f) and returns how many (2 to 4).
// Point children come last, so callers can treat them apart. The table of
// section 4, row by row; "child i.pk" needs child i's vertices, so those
// children are made first. Inline, as is pointChild: the sampler's inner loop
// calls them for every triangle it visits (measured: 10 % fewer instructions).
inline int subdivide(const Tile& parent, const TriangleVertices& v, std::array<Tile, 4>& out) {
  using T = TileType;
  using P = DigitPair;
  switch (parent.type) {
    case T::C:
      out[0] = detail::makeChild(parent, T::F, v.p3, 14, P::Zero);
      out[1] = detail::makeChild(parent, T::C, v.p2, 6, P::TenHigh);
      out[2] = detail::makeChild(parent, T::A, vertexP3(out[0]), 1, P::TenHigh);
      return 3;
    case T::D:
      out[0] = detail::makeChild(parent, T::E, v.p2, 6, P::Zero);
      out[1] = detail::makeChild(parent, T::D, vertexP3(out[0]), 14, P::TenHigh);
      return 2;
    case T::E:
      out[0] = detail::makeChild(parent, T::C, v.p3, 12, P::TenHigh);
      out[1] = detail::makeChild(parent, T::E, v.p2, 8, P::OneLow);
      out[2] = detail::makeChild(parent, T::F, v.p1, 0, P::Zero);
      out[3] = detail::makeChild(parent, T::A, vertexP2(out[0]), 7, P::TenHigh);
      return 4;
    case T::F: {
      out[0] = detail::makeChild(parent, T::F, v.p3, 12, P::OneLow);
      const Vec2 fApex = vertexP3(out[0]);
      out[1] = detail::makeChild(parent, T::E, fApex, 0, P::Zero);
      out[2] = detail::makeChild(parent, T::D, vertexP3(out[1]), 8, P::TenHigh);
      out[3] = detail::makeChild(parent, T::A, fApex, 15, P::OneLow);
      return 4;
    }
    default:
      return 0;  // point tiles are never subdivided: their value never changes
  }
}

// The digit pair a triangle's point child prepends (section 4: c and e "10",
// f "01"); false for d tiles, which have no point child.
constexpr bool pointChildDigits(TileType parent, DigitPair& digits) {
  switch (parent) {
    case TileType::C:
    case TileType::E: digits = DigitPair::TenHigh; return true;
    case TileType::F: digits = DigitPair::OneLow; return true;
    default: return false;
  }
}

// The point child's value, known before its position: the sampler tests it
// against the threshold before computing any geometry.
inline bool pointChildValue(const Tile& parent, uint64_t& value) {
  DigitPair digits{};
  if (!pointChildDigits(parent.type, digits)) return false;
  value = parent.value + digitPairValue(digits, parent.level + 1);
  return true;
}

// Only the point child of a triangle (what subdivide puts last), for
// triangles whose triangle children would be pruned anyway; false for d tiles,
// which have none. It depends on the parent's vertex p3 alone.
inline bool pointChild(const Tile& parent, Vec2 p3, Tile& point) {
  using T = TileType;
  using P = DigitPair;
  Tile helper;
  switch (parent.type) {
    case T::C:
      helper = detail::makeChild(parent, T::F, p3, 14, P::Zero);
      point = detail::makeChild(parent, T::A, vertexP3(helper), 1, P::TenHigh);
      return true;
    case T::E:
      helper = detail::makeChild(parent, T::C, p3, 12, P::TenHigh);
      point = detail::makeChild(parent, T::A, vertexP2(helper), 7, P::TenHigh);
      return true;
    case T::F:
      helper = detail::makeChild(parent, T::F, p3, 12, P::OneLow);
      point = detail::makeChild(parent, T::A, vertexP3(helper), 15, P::OneLow);
      return true;
    default:
      return false;
  }
}

inline int subdivide(const Tile& parent, std::array<Tile, 4>& children) {
  return subdivide(parent, vertices(parent), children);
}
inline bool pointChild(const Tile& parent, Tile& point) { return pointChild(parent, vertexP3(parent), point); }

// The root f tile covering [0, referenceSize]² and so any image of that size
// or smaller whose pixel (0, 0) sits at the origin (section 4, "Root").
Tile rootTile(double referenceSize);
double triangleArea(const Tile& triangle);

// Structural index (section 6): a six-digit code (most significant at bit 5)
// read with Fibonacci weights 13, 8, 5, 3, 2, 1; 0..20. A table of all 64
// codes, inline: localFrame asks for it once per corrected point.
namespace detail {
inline constexpr auto kStructuralIndexOfCode = [] {
  std::array<uint8_t, 64> t{};
  constexpr int kWeights[6] = {1, 2, 3, 5, 8, 13};  // bit 0 .. bit 5
  for (unsigned code = 0; code < 64; ++code)
    for (int bit = 0; bit < 6; ++bit)
      if (code & (1u << bit)) t[code] = static_cast<uint8_t>(t[code] + kWeights[bit]);
  return t;
}();
}  // namespace detail
inline int structuralIndex(uint8_t sixDigitCode) { return detail::kStructuralIndexOfCode[sixDigitCode & 63u]; }

}  // namespace stipple
