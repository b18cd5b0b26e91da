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
const std::array<Vec2, 20>& directionTable();
inline Vec2 direction(int k) { return directionTable()[static_cast<size_t>(((k % 20) + 20) % 20)]; }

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

TriangleVertices vertices(const Tile& triangle);

constexpr bool isPointTile(TileType t) { return t == TileType::A || t == TileType::B; }

// Writes the children of a triangle tile (c, d, e or f) and returns how many (2 to 4).
// Point children come last, so callers can treat them apart.
int subdivide(const Tile& parent, std::array<Tile, 4>& children);

// The root f tile covering [0, referenceSize]² and so any image of that size
// or smaller whose pixel (0, 0) sits at the origin (section 4, "Root").
Tile rootTile(double referenceSize);
double triangleArea(const Tile& triangle);

// Structural index (section 6): the six-digit code in `recentDigits` read with
// Fibonacci weights 13, 8, 5, 3, 2, 1; 0..20.
int structuralIndex(uint8_t recentDigits);

}  // namespace stipple
