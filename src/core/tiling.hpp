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

// u(k) = (-sin(kπ/10), cos(kπ/10)), k mod 20: every angle of the tiling is a
// multiple of π/10, so a table replaces trigonometry.
// Twice round, so that a direction plus an offset below 20 needs no modulo.
inline const std::array<Vec2, 40> kDirections = [] {
  std::array<Vec2, 40> t{};
  for (int k = 0; k < 40; ++k) t[static_cast<size_t>(k)] = {-std::sin(k * kPi / 10), std::cos(k * kPi / 10)};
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
  uint8_t recentDigits = 0;  // last six F-code digits, most significant at bit 5
};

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

// Writes the children of a triangle tile (c, d, e or f) and returns how many (2 to 4).
// Point children come last, so callers can treat them apart.
int subdivide(const Tile& parent, const TriangleVertices& parentVertices, std::array<Tile, 4>& children);
inline int subdivide(const Tile& parent, std::array<Tile, 4>& children) {
  return subdivide(parent, vertices(parent), children);
}

// Only the point child of a triangle (what subdivide puts last), for
// triangles whose triangle children would be pruned anyway; false for d tiles,
// which have none.
bool pointChild(const Tile& parent, const TriangleVertices& parentVertices, Tile& point);

// The root f tile covering [0, referenceSize]² and so any image of that size
// or smaller whose pixel (0, 0) sits at the origin (section 4, "Root").
Tile rootTile(double referenceSize);
double triangleArea(const Tile& triangle);

// Structural index (section 6): the six-digit code in `recentDigits` read with
// Fibonacci weights 13, 8, 5, 3, 2, 1; 0..20.
int structuralIndex(uint8_t recentDigits);

}  // namespace stipple
