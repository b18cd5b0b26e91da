#include "styles/shared_params.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "model_cv/importance_mat.hpp"

namespace stipple {

std::vector<ParamSpec> withSharedParams(std::vector<ParamSpec> own, double modulateDefault, double calibrateDefault) {
  std::vector<ParamSpec> shared = {
      numberParam("size", "mark area as a multiple of the tone-reproducing area", 1, 0.01, 100),
      numberParam("modulate", "0: equal marks; 1: mark area proportional to importance (same total ink)",
                  modulateDefault, 0, 1).needsWholeDrawing(),
      numberParam("min", "radius (map px) of the equal-area circle at importance 0; with max, replaces the tone rule",
                  0, 0, 1000),
      numberParam("max", "radius (map px) of the equal-area circle at importance 1; 0: use the tone rule", 0, 0, 1000),
      numberParam("overlap", "1: enlarge marks where the tone needs them to overlap (dark areas); 0: plain area rule",
                  1, 0, 1),
      numberParam("border", "1: grow marks the page border cuts, so that the border rows keep their tone; 0: plain area rule",
                  1, 0, 1),
      numberParam("calibrate",
                  "rounds of tone calibration: render, compare with the image through an eye filter, resize marks",
                  calibrateDefault, 0, 5).needsWholeDrawing(),
      textParam("ink", "colour of a one-layer drawing: #rrggbb or a name (black, red, ...); default: the layer's ink"),
      numberParam("pen", "pen width in mm for --plotter output", 0.3, 0.01, 10),
      choiceParam("pendots",
                  "--plotter dots: auto (filled with concentric loops a pen width apart; a tick if narrower than the "
                  "pen), loop (one closed path inside the dot: a ring) or tick (short pen-down mark)",
                  {"auto", "loop", "tick"}),
  };
  for (ParamSpec& p : shared) p.shared = true;
  return joined(std::move(own), shared);
}

std::vector<ParamSpec> joined(std::vector<ParamSpec> a, const std::vector<ParamSpec>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

double inkDarkness(double importance) { return std::clamp(importance, 0.0, 1.0); }

namespace {

// Area per mark that reproduces the map's tone when marks do not overlap, for
// a point where the importance is 1 or less. The points' density follows the
// importance itself, N · I / ∫I, so this area is ∫I / N; where I > 1 it is
// scaled by 1 / I (densityFactor), so the ink there is full darkness, not more.
double toneArea(const StyleInput& input) {
  if (const auto& totals = input.layer.totals) return totals->points ? totals->importanceSum / static_cast<double>(totals->points) : 0;
  const size_t n = input.layer.points.size();
  if (n == 0) return 0;
  if (!input.layer.map) return kPi * 0.25;  // no map: one-pixel dots
  return importanceSum(*input.layer.map) / static_cast<double>(n);
}

// Where a filter overshoots (I > 1) points are denser than full darkness needs.
double densityFactor(double importance) { return importance > 1 ? 1 / importance : 1; }

// Coverage C(x) of stipple dots against x = density · dot area, measured by
// rendering constant patches (800² px, 5000 and 20000 points, averaged;
// printed by BM_CoverageOfDots in bench/tone_calibration_bench.cpp, checked by
// tests/tone_reproduction_test.cpp), as the PNG draws dots: the exact union at
// 8 x 8 samples a pixel (Cairo's fills, measured before, lost ink on small
// dots: 0.0975 for 0.1; the 0.1004 is the border rule's growth). Equal dots of
// the plain area rule cover C(t) where the darkness is t, less than t once they
// overlap; how much less depends on the points: raw Penrose samples overlap
// more than relaxed ones.
constexpr double kCoverageX[] = {0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4, 1.6, 1.8};
constexpr double kCoverageRaw[] = {0,      0.1004, 0.2010, 0.3016, 0.4018, 0.4960, 0.5860, 0.6629,
                                   0.7288, 0.7874, 0.8399, 0.8843, 0.9152, 0.9632, 0.9938, 0.9993};
constexpr double kCoverageRelaxed[] = {0,      0.1004, 0.2010, 0.3018, 0.4025, 0.5029, 0.6027, 0.7014,
                                       0.7972, 0.8739, 0.9267, 0.9603, 0.9790, 0.9937, 0.9977, 0.9988};

// Area factor C⁻¹(t) / t that makes the local coverage t instead of C(t).
double overlapFactor(double t, bool relaxed) {
  const double* c = relaxed ? kCoverageRelaxed : kCoverageRaw;
  constexpr size_t n = std::size(kCoverageX);
  if (t <= c[1]) return kCoverageX[1] / c[1];
  for (size_t i = 1; i < n; ++i)
    if (t <= c[i]) {
      const double f = (t - c[i - 1]) / (c[i] - c[i - 1]);
      return (kCoverageX[i - 1] + f * (kCoverageX[i] - kCoverageX[i - 1])) / t;
    }
  return kCoverageX[n - 1] / t;
}

// A point of a relaxed layer that kept only part of the table's move (where the
// importance changes: the damping and the pair rule) overlaps between a raw
// and a relaxed point: the two measured factors, mixed by the share it kept.
// On twelve photos at --relax 0 this took the tone bias from -0.009..-0.030
// to -0.009..+0.005 (docs/relaxation.md, section 8, "Tone where the table is damped").
double overlapFactorOf(const Stipple& point, double t, bool relaxed) {
  if (!relaxed || point.tableShare >= 1) return overlapFactor(t, relaxed);
  const double share = std::max(0.0f, point.tableShare);
  return share * overlapFactor(t, true) + (1 - share) * overlapFactor(t, false);
}

// Share of a disc of radius `s` about `p` inside the frame [0, w] x [0, h]:
// one minus the circular segments beyond each side (at a corner, where two
// segments overlap, a little less than the truth).
double insideFraction(Vec2 p, double s, int w, int h) {
  const auto beyond = [s](double d) {  // segment of the disc beyond a side at distance d from the centre
    if (d >= s) return 0.0;
    d = std::max(d, -s);
    return s * s * std::acos(d / s) - d * std::sqrt(s * s - d * d);
  };
  const double cut = beyond(p.x) + beyond(p.y) + beyond(w - p.x) + beyond(h - p.y);
  return std::max(1 - cut / (kPi * s * s), 0.25);  // a quarter: the disc on a corner
}

// Area factor of a mark whose disc the frame's border cuts, for a fraction f
// inside: 1 / f for its own ink cut off, and 1 / f again because only that
// share of the neighbours whose ink would overlap its part of the page exist
// (none lie beyond the border). Without it the last rows drew 0.12-0.21 light
// with the table alone (docs/relaxation.md). f is taken for the grown disc: a
// few fixed-point steps; at most 4 (twice the radius).
double borderFactor(Vec2 p, double area, int w, int h) {
  const double r = std::sqrt(area / kPi);
  if (r <= 0 || (p.x >= r && p.y >= r && w - p.x >= r && h - p.y >= r)) return 1;
  double factor = 1;
  for (int step = 0; step < 12; ++step) {
    const double f = insideFraction(p, r * std::sqrt(factor), w, h);
    factor = std::min(1 / (f * f), 4.0);
  }
  return factor;
}

std::vector<double> inkDarknessAtPoints(const Layer& layer) {
  std::vector<double> t;
  t.reserve(layer.points.size());
  for (const Stipple& s : layer.points) t.push_back(inkDarkness(s.importance));
  return t;
}

}  // namespace

std::vector<double> markAreas(const StyleInput& input, const StyleOptions& options) {
  const std::vector<double> t = inkDarknessAtPoints(input.layer);
  std::vector<double> areas(t.size());
  if (options.number("max") > 0) {
    const double rMin = options.number("min"), rMax = options.number("max");
    for (size_t i = 0; i < t.size(); ++i) areas[i] = kPi * (rMin * rMin + (rMax * rMax - rMin * rMin) * t[i]);
    return areas;
  }
  const double base = options.number("size") * toneArea(input);
  const double m = options.number("modulate");
  double meanT = 0;
  for (double x : t) meanT += x / static_cast<double>(t.size());
  const bool overlap = options.number("overlap") > 0;
  for (size_t i = 0; i < t.size(); ++i)
    areas[i] = base * densityFactor(input.layer.points[i].importance) * ((1 - m) + (meanT > 0 ? m * t[i] / meanT : m)) *
               (overlap ? overlapFactorOf(input.layer.points[i], t[i], input.layer.relaxed) : 1);
  if (options.number("border") > 0)
    for (size_t i = 0; i < t.size(); ++i)
      areas[i] *= borderFactor(input.layer.points[i].position, areas[i], input.width, input.height);
  return areas;
}

}  // namespace stipple
