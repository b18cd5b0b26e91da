#include "render/pen_paths.hpp"

#include <algorithm>
#include <cmath>

#include "render/plotter_order.hpp"

namespace stipple {

namespace {

struct PenMark {
  std::vector<Polyline> paths;
  bool closed = true;
  Vec2 start() const { return paths.front().front(); }
  Vec2 end() const { return closed ? paths.back().front() : paths.back().back(); }
};

// Concentric loops, one pen width apart (less a tenth, so no paper shows
// between them), from just inside the edge to a last loop that closes the
// centre, joined into one pen-down path. A single loop left the dots hollow
// rings: 26 % less ink than the drawing.
Polyline filledDot(const MarkLayer& layer, const Mark& mark, double penWidth, double segment) {
  const double step = 0.9 * penWidth;
  std::vector<double> radii;
  for (double r = mark.radius - penWidth / 2; r > penWidth / 2; r -= step) radii.push_back(r);
  radii.push_back(std::max(penWidth / 4, (radii.empty() ? mark.radius - penWidth / 2 : radii.back() - step)));
  Polyline path;
  for (double r : radii) {
    Mark loop = mark;
    loop.radius = r;
    Polyline ring = markOutlines(layer, loop, segment).front();
    ring.push_back(ring.front());
    path.insert(path.end(), ring.begin(), ring.end());
  }
  return path;
}

// A filled dot (concentric loops), a loop inside the dot's edge, or a tick half a pen wide.
PenMark penMark(const MarkLayer& layer, const Mark& mark, const Scene& scene) {
  const double penWidth = scene.penWidth;
  const double segment = std::max(penWidth, 0.25);
  if (layer.shape == MarkShape::Circle) {
    Mark inset = mark;
    inset.radius = mark.radius - penWidth / 2;
    const bool tick = scene.penDots == Scene::PenDots::Tick ||
                      (scene.penDots != Scene::PenDots::Loop && inset.radius < penWidth / 4);
    if (tick) {
      const Vec2 half{penWidth / 4, 0};
      return {{{mark.center - half, mark.center + half}}, false};
    }
    if (scene.penDots == Scene::PenDots::Loop) {
      inset.radius = std::max(inset.radius, penWidth / 4);
      return {markOutlines(layer, inset, segment), true};
    }
    return {{filledDot(layer, mark, penWidth, segment)}, false};
  }
  return {markOutlines(layer, mark, segment), layer.shape != MarkShape::Stroke};
}

double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

double travel(const std::vector<PenMark>& marks, Vec2 home) {
  double length = 0;
  Vec2 here = home;
  for (const PenMark& m : marks) length += distance(here, m.start()), here = m.end();
  return length + distance(here, home);
}

// An open path may be drawn either way: start it at the end nearer the pen.
void orientOpenPaths(std::vector<PenMark>& marks, Vec2 home) {
  Vec2 here = home;
  for (PenMark& m : marks) {
    if (!m.closed && distance(here, m.end()) < distance(here, m.start()))
      for (Polyline& p : m.paths) std::reverse(p.begin(), p.end());
    here = m.end();
  }
}

}  // namespace

PenOrder penPathsInPlotterOrder(const MarkLayer& layer, const Scene& scene, double timeLimitSeconds) {
  std::vector<PenMark> marks;
  std::vector<Vec2> centres;
  marks.reserve(layer.marks.size());
  for (const Mark& m : layer.marks) {
    PenMark pm = penMark(layer, m, scene);
    if (pm.paths.empty()) continue;
    marks.push_back(std::move(pm));
    centres.push_back(m.center);
  }
  PenOrder result;
  const Vec2 home = scene.page.homePixels();
  result.travelBefore = travel(marks, home);
  const TourResult tour = plotterOrder(centres, home, {timeLimitSeconds});
  std::vector<PenMark> ordered;
  ordered.reserve(marks.size());
  for (size_t i : tour.order) ordered.push_back(std::move(marks[i]));
  orientOpenPaths(ordered, home);
  result.travelAfter = travel(ordered, home);
  for (PenMark& m : ordered)
    for (Polyline& p : m.paths) {
      result.layer.paths.push_back(std::move(p));
      result.layer.closed.push_back(m.closed);
    }
  return result;
}

}  // namespace stipple
