#pragma once
// Lloyd relaxation (centroidal Voronoi tessellation) of a point set in a
// rectangle, for uniform or weighted density. Voronoi cells come from
// OpenCV's Delaunay subdivision (cv::Subdiv2D), clipped to the domain.
// Used to learn the correction table (docs/penrose-sampling.md, section 6)
// and as the Lloyd stippling baseline (docs/quality-metrics.md).
#include <cstdint>
#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "core/importance_view.hpp"

namespace stipple {

using Polygon = std::vector<Vec2>;  // convex, counter-clockwise in a y-up sense or clockwise in y-down: either

// ∫ρ, ∫ρx, and ∫ρ|x|² over a region.
struct CellMoments {
  double mass = 0;
  Vec2 first;            // ∫ρ x dA
  double second = 0;     // ∫ρ |x|² dA
  Vec2 centroid() const { return {first.x / mass, first.y / mass}; }
  // ∫ρ |x − p|² dA: the cell's share of the CVT energy.
  double energyAbout(Vec2 p) const { return second - 2 * dot(p, first) + mass * dot(p, p); }
};

struct LloydIteration {
  double meanMovement = 0;  // over the points that were free to move
  double maxMovement = 0;
  double energy = 0;        // CVT energy before the move: Σ ∫ρ|x − p_i|² over cell i
};

class LloydRelaxation {
 public:
  // Uniform density over `domain`.
  explicit LloydRelaxation(Rect domain);
  // Density ρ from a map (constant per pixel, pixel (i, j) covering [i,i+1)x[j,j+1));
  // the domain is the map's rectangle [0, width) x [0, height).
  explicit LloydRelaxation(ImportanceView density);

  // Voronoi cell of every point, clipped to the domain; empty for a point that
  // repeats an earlier one exactly.
  std::vector<Polygon> cells(const std::vector<Vec2>& points) const;
  CellMoments moments(const Polygon& cell) const;
  double energy(const std::vector<Vec2>& points) const;

  // One Lloyd step: every point not marked in `fixed` (may be empty: none
  // fixed) moves to the centroid of its cell; points whose cell has no mass stay.
  LloydIteration step(std::vector<Vec2>& points, const std::vector<uint8_t>& fixed = {}) const;
  // `iterations` steps, one report each.
  std::vector<LloydIteration> relax(std::vector<Vec2>& points, int iterations, const std::vector<uint8_t>& fixed = {}) const;

  const Rect& domain() const { return domain_; }

 private:
  Rect domain_;
  std::optional<ImportanceView> density_;
};

// Sutherland–Hodgman clipping of a convex polygon to a rectangle.
Polygon clipToRect(const Polygon& polygon, Rect r);
// Exact moments of a polygon of constant density 1 (Green's theorem).
CellMoments polygonMoments(const Polygon& polygon);

}  // namespace stipple
