#include "render/plotter_order.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>

namespace stipple {

namespace {

using Node = int;

// Uniform grid of about two points per cell, for nearest-point queries.
class PointGrid {
 public:
  explicit PointGrid(const std::vector<Vec2>& points) : points_(points) {
    Rect box{points[0].x, points[0].y, points[0].x, points[0].y};
    for (const Vec2& p : points)
      box = {std::min(box.x0, p.x), std::min(box.y0, p.y), std::max(box.x1, p.x), std::max(box.y1, p.y)};
    origin_ = {box.x0, box.y0};
    const double area = std::max(box.width() * box.height(), 1e-12);
    cell_ = std::max(std::sqrt(2 * area / static_cast<double>(points.size())), 1e-9);
    columns_ = static_cast<int>(box.width() / cell_) + 1;
    rows_ = static_cast<int>(box.height() / cell_) + 1;
    cells_.resize(static_cast<size_t>(columns_) * rows_);
    slot_.resize(points.size());
    cellOf_.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i) insert(static_cast<Node>(i));
  }

  void remove(Node n) {
    std::vector<Node>& c = cells_[cellOf_[n]];
    const Node last = c.back();
    c[slot_[n]] = last;
    slot_[last] = slot_[n];
    c.pop_back();
  }

  // Visits every point in the cells of Chebyshev ring r around p's cell;
  // returns false once the ring lies wholly outside the grid.
  template <class Visit>
  bool visitRing(Vec2 p, int r, Visit&& visit) const {
    const int cx = column(p.x), cy = row(p.y);
    if (cx - r < 0 && cy - r < 0 && cx + r >= columns_ && cy + r >= rows_) return false;
    for (int y = cy - r; y <= cy + r; ++y) {
      if (y < 0 || y >= rows_) continue;
      const bool edgeRow = y == cy - r || y == cy + r;
      for (int x = cx - r; x <= cx + r; x += (edgeRow || r == 0) ? 1 : 2 * r) {
        if (x < 0 || x >= columns_) continue;
        for (Node n : cells_[static_cast<size_t>(y) * columns_ + x]) visit(n);
      }
    }
    return true;
  }
  // Points in rings beyond r are at least this far from p.
  double ringClearance(int r) const { return r * cell_; }

 private:
  int column(double x) const { return std::clamp(static_cast<int>((x - origin_.x) / cell_), 0, columns_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>((y - origin_.y) / cell_), 0, rows_ - 1); }
  void insert(Node n) {
    const size_t c = static_cast<size_t>(row(points_[n].y)) * columns_ + column(points_[n].x);
    cellOf_[n] = c;
    slot_[n] = cells_[c].size();
    cells_[c].push_back(n);
  }

  const std::vector<Vec2>& points_;
  Vec2 origin_;
  double cell_ = 1;
  int columns_ = 1, rows_ = 1;
  std::vector<std::vector<Node>> cells_;
  std::vector<size_t> slot_, cellOf_;
};

double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::vector<Node> nearestNeighbourTour(const std::vector<Vec2>& p) {
  PointGrid grid(p);
  std::vector<Node> tour{0};
  grid.remove(0);
  tour.reserve(p.size());
  while (tour.size() < p.size()) {
    const Vec2 here = p[tour.back()];
    Node best = -1;
    double bestDistance = std::numeric_limits<double>::max();
    for (int r = 0; grid.visitRing(here, r, [&](Node n) {
           const double d = distance(here, p[n]);
           if (d < bestDistance) bestDistance = d, best = n;
         });
         ++r)
      if (best >= 0 && bestDistance <= grid.ringClearance(r)) break;
    grid.remove(best);
    tour.push_back(best);
  }
  return tour;
}

// The k nearest other points of every point, nearest first.
std::vector<std::vector<Node>> neighbourLists(const std::vector<Vec2>& p, int k) {
  const PointGrid grid(p);
  const size_t want = std::min(static_cast<size_t>(k), p.size() - 1);
  std::vector<std::vector<Node>> lists(p.size());
  std::vector<std::pair<double, Node>> found;
  for (size_t i = 0; i < p.size(); ++i) {
    found.clear();
    for (int r = 0; grid.visitRing(p[i], r, [&](Node n) {
           if (n != static_cast<Node>(i)) found.push_back({distance(p[i], p[n]), n});
         });
         ++r) {
      if (found.size() < want) continue;
      std::nth_element(found.begin(), found.begin() + (want - 1), found.end());
      if (found[want - 1].first <= grid.ringClearance(r)) break;
    }
    std::sort(found.begin(), found.end());
    for (size_t j = 0; j < want && j < found.size(); ++j) lists[i].push_back(found[j].second);
  }
  return lists;
}

// A closed tour as an array with positions, moved by reversals (of the
// shorter side, so a move costs at most n/2 swaps).
class ArrayTour {
 public:
  explicit ArrayTour(std::vector<Node> order) : tour_(std::move(order)), pos_(tour_.size()) {
    for (size_t i = 0; i < tour_.size(); ++i) pos_[tour_[i]] = static_cast<int>(i);
  }
  int size() const { return static_cast<int>(tour_.size()); }
  Node next(Node a) const { return tour_[(pos_[a] + 1) % size()]; }
  Node prev(Node a) const { return tour_[(pos_[a] + size() - 1) % size()]; }
  Node at(int position) const { return tour_[((position % size()) + size()) % size()]; }
  int position(Node a) const { return pos_[a]; }
  const std::vector<Node>& order() const { return tour_; }

  // Replaces edges (a,b), (c,d) by (a,c), (b,d), where b follows a and d
  // follows c in one direction of travel.
  void twoOptMove(Node a, Node b, Node c, Node d) {
    (void)d;
    if (next(a) == b) reverse(pos_[b], pos_[c]);
    else reverse(pos_[c], pos_[b]);
  }

 private:
  void reverse(int i, int j) {
    const int n = size();
    int length = (j - i + n) % n + 1;
    if (2 * length > n) {  // the complement gives the same cycle
      std::swap(i, j);
      i = (i + 1) % n;
      j = (j + n - 1) % n;
      length = n - length;
    }
    for (int k = 0; k < length / 2; ++k) {
      const int x = (i + k) % n, y = (j - k + n) % n;
      std::swap(tour_[x], tour_[y]);
      pos_[tour_[x]] = x;
      pos_[tour_[y]] = y;
    }
  }

  std::vector<Node> tour_;
  std::vector<int> pos_;
};

class TourImprover {
 public:
  TourImprover(const std::vector<Vec2>& points, std::vector<Node> start, int neighbours)
      : p_(points), tour_(std::move(start)), near_(neighbourLists(points, neighbours)),
        queued_(points.size(), true) {
    for (Node n : tour_.order()) queue_.push_back(n);
  }

  bool run(double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (size_t steps = 0; !queue_.empty(); ++steps) {
      if (steps % 256 == 0 && std::chrono::steady_clock::now() > deadline) return false;
      const Node a = queue_.front();
      queue_.pop_front();
      queued_[a] = false;
      if (improveTwoOpt(a, true) || improveTwoOpt(a, false) || improveOrOpt(a)) wake(a);
    }
    return true;
  }

  const std::vector<Node>& order() const { return tour_.order(); }

 private:
  double d(Node a, Node b) const { return distance(p_[a], p_[b]); }

  void wake(Node n) {
    if (!queued_[n]) queued_[n] = true, queue_.push_back(n);
  }
  void wake(std::initializer_list<Node> nodes) {
    for (Node n : nodes) wake(n);
  }

  // 2-opt on the edge from a forward (or backward) to a nearer neighbour c.
  bool improveTwoOpt(Node a, bool forward) {
    const Node b = forward ? tour_.next(a) : tour_.prev(a);
    for (Node c : near_[a]) {
      const double gain1 = d(a, b) - d(a, c);
      if (gain1 <= kEpsilon) break;  // neighbours are sorted: no nearer c is left
      const Node dNode = forward ? tour_.next(c) : tour_.prev(c);
      if (c == b || dNode == a) continue;
      if (gain1 + d(c, dNode) - d(b, dNode) > kEpsilon) {
        tour_.twoOptMove(a, b, c, dNode);
        wake({a, b, c, dNode});
        return true;
      }
    }
    return false;
  }

  // Or-opt: move the segment of 1-3 points starting at a, kept or reversed,
  // between a neighbour of its ends and that neighbour's successor.
  bool improveOrOpt(Node a) {
    for (int length = 1; length <= 3 && length + 2 < tour_.size(); ++length) {
      const int start = tour_.position(a);
      const Node s1 = a, s2 = tour_.at(start + length - 1);
      const Node before = tour_.prev(s1), after = tour_.next(s2);
      const double removeGain = d(before, s1) + d(s2, after) - d(before, after);
      if (removeGain <= kEpsilon) continue;
      for (Node end : {s1, s2})
        for (Node c : near_[end]) {
          if (d(end, c) >= removeGain) break;
          if (insertIfBetter(start, length, c, tour_.next(c), removeGain) ||
              insertIfBetter(start, length, tour_.prev(c), c, removeGain))
            return true;
        }
    }
    return false;
  }

  bool inSegment(Node n, int start, int length) const {
    return (tour_.position(n) - start + tour_.size()) % tour_.size() < length;
  }

  // u -> v is an edge in the forward direction, outside the segment.
  bool insertIfBetter(int start, int length, Node u, Node v, double removeGain) {
    if (inSegment(u, start, length) || inSegment(v, start, length)) return false;
    const Node s1 = tour_.at(start), s2 = tour_.at(start + length - 1);
    const Node before = tour_.prev(s1), after = tour_.next(s2);
    const double kept = d(u, s1) + d(s2, v) - d(u, v), flipped = d(u, s2) + d(s1, v) - d(u, v);
    if (removeGain - std::min(kept, flipped) <= kEpsilon) return false;
    // Forward the tour reads: before S after ... u v. Two 2-opt moves put
    // the reversed segment between u and v; a third turns it back.
    tour_.twoOptMove(before, s1, u, v);      // before u ... after s2..s1 v
    tour_.twoOptMove(before, u, after, s2);  // before after ... u s2..s1 v
    if (kept < flipped) tour_.twoOptMove(u, s2, s1, v);
    wake({before, after, s1, s2, u, v});
    return true;
  }

  static constexpr double kEpsilon = 1e-9;
  const std::vector<Vec2>& p_;
  ArrayTour tour_;
  std::vector<std::vector<Node>> near_;
  std::deque<Node> queue_;
  std::vector<bool> queued_;
};

}  // namespace

double tourLength(const std::vector<Vec2>& points, const std::vector<size_t>& order, Vec2 home) {
  double length = 0;
  Vec2 here = home;
  for (size_t i : order) length += distance(here, points[i]), here = points[i];
  return length + distance(here, home);
}

TourResult plotterOrder(const std::vector<Vec2>& points, Vec2 home, const TourOptions& options) {
  TourResult result;
  if (points.empty()) return result;
  // Node 0 is home, so the closed tour starts and ends there.
  std::vector<Vec2> nodes{home};
  nodes.insert(nodes.end(), points.begin(), points.end());
  const auto start = std::chrono::steady_clock::now();
  std::vector<Node> tour = nearestNeighbourTour(nodes);
  const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<Node> improved = tour;
  if (nodes.size() >= 5) {
    TourImprover improver(nodes, std::move(tour), options.neighbours);
    result.converged = improver.run(std::max(0.0, options.timeLimitSeconds - spent));
    improved = improver.order();
  } else {
    result.converged = true;
  }
  const auto home0 = std::find(improved.begin(), improved.end(), 0);
  std::rotate(improved.begin(), home0, improved.end());
  for (size_t i = 1; i < improved.size(); ++i) result.order.push_back(static_cast<size_t>(improved[i] - 1));
  return result;
}

}  // namespace stipple
