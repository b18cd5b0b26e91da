#include "methods/lloyd.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace stipple {

// ---------------------------------------------------------------------------
// Polygons

namespace {

// Keeps the part of a convex polygon where sign · (coordinate axis of p − limit) ≥ 0.
void clipHalfPlane(const Polygon& in, Polygon& out, int axis, double limit, double sign) {
  out.clear();
  const size_t n = in.size();
  auto inside = [&](Vec2 p) { return sign * ((axis == 0 ? p.x : p.y) - limit) >= 0; };
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = in[i], b = in[(i + 1) % n];
    const bool aIn = inside(a), bIn = inside(b);
    if (aIn) out.push_back(a);
    if (aIn != bIn) {
      const double ta = (axis == 0 ? a.x : a.y) - limit, tb = (axis == 0 ? b.x : b.y) - limit;
      out.push_back(a + (ta / (ta - tb)) * (b - a));
    }
  }
}

// Clips into `out` using `scratch`, with no allocation once both have grown.
void clipToRectInto(const Polygon& polygon, Rect r, Polygon& out, Polygon& scratch) {
  clipHalfPlane(polygon, scratch, 0, r.x0, 1);
  clipHalfPlane(scratch, out, 0, r.x1, -1);
  clipHalfPlane(out, scratch, 1, r.y0, 1);
  clipHalfPlane(scratch, out, 1, r.y1, -1);
}

}  // namespace

Polygon clipToRect(const Polygon& polygon, Rect r) {
  Polygon out, scratch;
  clipToRectInto(polygon, r, out, scratch);
  return out;
}

CellMoments polygonMoments(const Polygon& polygon) {
  CellMoments m;
  double xx = 0, yy = 0;
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = polygon[i], b = polygon[(i + 1) % n];
    const double c = cross(a, b);
    m.mass += c;
    m.first.x += (a.x + b.x) * c;
    m.first.y += (a.y + b.y) * c;
    xx += (a.x * a.x + a.x * b.x + b.x * b.x) * c;
    yy += (a.y * a.y + a.y * b.y + b.y * b.y) * c;
  }
  // Green's theorem: A = Σc/2, ∫x = Σ(..)c/6, ∫x² = Σ(..)c/12; the sign follows the orientation.
  const double sign = m.mass < 0 ? -1 : 1;
  m.mass *= sign / 2;
  m.first = (sign / 6) * m.first;
  m.second = sign * (xx + yy) / 12;
  return m;
}

// ---------------------------------------------------------------------------
// Voronoi cells

namespace {

// Points near each border reflected across it. For x inside the domain, a
// reflected point is never nearer than the original, so the clipped cells are
// unchanged; but every real point becomes interior to the triangulation, away
// from the far virtual vertices of cv::Subdiv2D that distort hull cells.
std::vector<Vec2> mirroredBorderPoints(const std::vector<Vec2>& points, Rect d) {
  const double spacing = std::sqrt(d.width() * d.height() / static_cast<double>(std::max<size_t>(points.size(), 1)));
  const double band = std::min(4 * spacing, std::max(d.width(), d.height()));
  std::vector<Vec2> mirrored;
  for (const Vec2& p : points) {
    if (p.x - d.x0 < band) mirrored.push_back({2 * d.x0 - p.x, p.y});
    if (d.x1 - p.x < band) mirrored.push_back({2 * d.x1 - p.x, p.y});
    if (p.y - d.y0 < band) mirrored.push_back({p.x, 2 * d.y0 - p.y});
    if (d.y1 - p.y < band) mirrored.push_back({p.x, 2 * d.y1 - p.y});
  }
  return mirrored;
}

cv::Rect enclosingRect(Rect d) {
  const double pad = std::max(d.width(), d.height()) + 2;
  const int x0 = static_cast<int>(std::floor(d.x0 - pad)), y0 = static_cast<int>(std::floor(d.y0 - pad));
  const int x1 = static_cast<int>(std::ceil(d.x1 + pad)), y1 = static_cast<int>(std::ceil(d.y1 + pad));
  return {x0, y0, x1 - x0, y1 - y0};
}

cv::Point2f toCv(Vec2 p) { return {static_cast<float>(p.x), static_cast<float>(p.y)}; }

}  // namespace

std::vector<Polygon> LloydRelaxation::cells(const std::vector<Vec2>& points) const {
  std::vector<Polygon> result(points.size());
  if (points.empty()) return result;
  for (const Vec2& p : points)
    if (!domain_.contains(p)) throw std::invalid_argument("Lloyd relaxation: a point lies outside the domain");
  cv::Subdiv2D subdivision(enclosingRect(domain_));
  std::vector<int> vertexOf(points.size());
  std::vector<int> firstOwner;  // vertex id -> first point index, to spot exact repeats
  for (size_t i = 0; i < points.size(); ++i) {
    vertexOf[i] = subdivision.insert(toCv(points[i]));
    if (static_cast<size_t>(vertexOf[i]) >= firstOwner.size()) firstOwner.resize(static_cast<size_t>(vertexOf[i]) + 1, -1);
    if (firstOwner[static_cast<size_t>(vertexOf[i])] < 0) firstOwner[static_cast<size_t>(vertexOf[i])] = static_cast<int>(i);
  }
  for (const Vec2& m : mirroredBorderPoints(points, domain_)) subdivision.insert(toCv(m));

  std::vector<int> ids;
  std::vector<size_t> owners;
  for (size_t i = 0; i < points.size(); ++i)
    if (firstOwner[static_cast<size_t>(vertexOf[i])] == static_cast<int>(i)) {
      ids.push_back(vertexOf[i]);
      owners.push_back(i);
    }
  std::vector<std::vector<cv::Point2f>> facets;
  std::vector<cv::Point2f> centres;
  subdivision.getVoronoiFacetList(ids, facets, centres);
  if (facets.size() != owners.size()) throw std::logic_error("Lloyd relaxation: Voronoi facets do not match the points");
  Polygon facet, scratch;
  for (size_t f = 0; f < facets.size(); ++f) {
    facet.clear();
    for (const cv::Point2f& v : facets[f]) facet.push_back({v.x, v.y});
    clipToRectInto(facet, domain_, result[owners[f]], scratch);
  }
  return result;
}

// ---------------------------------------------------------------------------
// Moments and the Lloyd step

LloydRelaxation::LloydRelaxation(Rect domain) : domain_(domain) {}

LloydRelaxation::LloydRelaxation(ImportanceView density)
    : domain_{0, 0, static_cast<double>(density.width), static_cast<double>(density.height)}, density_(density) {}

namespace {

// Moments of a cell over a per-pixel constant density, exactly: the cell is
// cut into its pieces within each pixel, and each piece's exact polygon
// moments are weighted by that pixel's density.
CellMoments weightedMoments(const Polygon& cell, const ImportanceView& density) {
  CellMoments total;
  if (cell.size() < 3) return total;
  double minY = cell[0].y, maxY = cell[0].y;
  for (const Vec2& v : cell) minY = std::min(minY, v.y), maxY = std::max(maxY, v.y);
  Polygon strip, scratch, piece;
  const int rowFirst = std::max(0, static_cast<int>(std::floor(minY)));
  const int rowLast = std::min(density.height - 1, static_cast<int>(std::ceil(maxY)) - 1);
  for (int row = rowFirst; row <= rowLast; ++row) {
    clipHalfPlane(cell, scratch, 1, row, 1);
    clipHalfPlane(scratch, strip, 1, row + 1, -1);
    if (strip.size() < 3) continue;
    double minX = strip[0].x, maxX = strip[0].x;
    for (const Vec2& v : strip) minX = std::min(minX, v.x), maxX = std::max(maxX, v.x);
    const int colFirst = std::max(0, static_cast<int>(std::floor(minX)));
    const int colLast = std::min(density.width - 1, static_cast<int>(std::ceil(maxX)) - 1);
    for (int col = colFirst; col <= colLast; ++col) {
      const double rho = density.at(col, row);
      if (rho <= 0) continue;
      clipHalfPlane(strip, scratch, 0, col, 1);
      clipHalfPlane(scratch, piece, 0, col + 1, -1);
      if (piece.size() < 3) continue;
      const CellMoments m = polygonMoments(piece);
      total.mass += rho * m.mass;
      total.first = total.first + rho * m.first;
      total.second += rho * m.second;
    }
  }
  return total;
}

}  // namespace

CellMoments LloydRelaxation::moments(const Polygon& cell) const {
  if (cell.size() < 3) return {};
  return density_ ? weightedMoments(cell, *density_) : polygonMoments(cell);
}

double LloydRelaxation::energy(const std::vector<Vec2>& points) const {
  const std::vector<Polygon> c = cells(points);
  double total = 0;
  for (size_t i = 0; i < points.size(); ++i) total += moments(c[i]).energyAbout(points[i]);
  return total;
}

LloydIteration LloydRelaxation::step(std::vector<Vec2>& points, const std::vector<uint8_t>& fixed) const {
  LloydIteration report;
  const std::vector<Polygon> c = cells(points);
  size_t moved = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const CellMoments m = moments(c[i]);
    report.energy += m.energyAbout(points[i]);
    if ((!fixed.empty() && fixed[i]) || !(m.mass > 0)) continue;
    const Vec2 target = m.centroid();
    const double distance = length(target - points[i]);
    // A centroid lies in its convex cell, but rounding may put it a hair outside.
    points[i] = {std::clamp(target.x, domain_.x0, std::nextafter(domain_.x1, domain_.x0)),
                 std::clamp(target.y, domain_.y0, std::nextafter(domain_.y1, domain_.y0))};
    report.meanMovement += distance;
    report.maxMovement = std::max(report.maxMovement, distance);
    ++moved;
  }
  if (moved > 0) report.meanMovement /= static_cast<double>(moved);
  return report;
}

std::vector<LloydIteration> LloydRelaxation::relax(std::vector<Vec2>& points, int iterations,
                                                   const std::vector<uint8_t>& fixed) const {
  std::vector<LloydIteration> reports;
  for (int i = 0; i < iterations; ++i) reports.push_back(step(points, fixed));
  return reports;
}

}  // namespace stipple
