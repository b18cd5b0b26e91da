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

// A loop traces inside the dot's edge; a tick is half a pen wide.
PenMark penMark(const MarkLayer& layer, const Mark& mark, const Scene& scene) {
  const double penWidth = scene.penWidth;
  const double segment = std::max(penWidth, 0.25);
  if (layer.shape == MarkShape::Circle) {
    Mark inset = mark;
    inset.radius = mark.radius - penWidth / 2;
    const bool tick = scene.penDots == Scene::PenDots::Tick ||
                      (scene.penDots == Scene::PenDots::Auto && inset.radius < penWidth / 4);
    if (scene.penDots == Scene::PenDots::Loop) inset.radius = std::max(inset.radius, penWidth / 4);
    if (tick) {
      const Vec2 half{penWidth / 4, 0};
      return {{{mark.center - half, mark.center + half}}, false};
    }
    return {markOutlines(layer, inset, segment), true};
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
