// SPDX-License-Identifier: MIT
// The visibility graph of path_graph.hpp and Dijkstra's shortest lengths over it.
#include "path_graph.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace iwsd {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Links keep 0.999 of the clearance (Ciber-Rato's corridor test), so a segment along a face at
// exactly the clearance counts as free; nodes sit 0.1% further out than the offset corner.
constexpr double kSlack = 0.999, kPushOut = 1.001;

double length(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }
iws::Vec vec(Point p) { return iws::Vec(p.x, p.y); }

// The world's own geometry (libiwsim's geometry.hpp), on this file's points.
double point_segment(Point p, Point a, Point b) { return iws::point_segment_distance(vec(p), vec(a), vec(b)); }

double segment_segment(Point p, Point q, Point a, Point b) {
  if (iws::segments_touch(vec(p), vec(q), vec(a), vec(b))) return 0;
  return std::min(std::min(point_segment(p, a, b), point_segment(q, a, b)),
                  std::min(point_segment(a, p, q), point_segment(b, p, q)));
}

}  // namespace

PathGraph::PathGraph(const iws_map* map, double clearance)
    : r_(clearance), width_(iws_map_width(map)), height_(iws_map_height(map)) {
  auto add_edge = [this](Point a, Point b) {
    edges_.push_back({a, b, std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)});
  };
  const Point corners[4] = {{0, 0}, {width_, 0}, {width_, height_}, {0, height_}};
  for (int k = 0; k < 4; ++k) add_edge(corners[k], corners[(k + 1) % 4]);
  std::vector<iws_vec2> pts;
  for (int i = 0; i < iws_map_wall_count(map); ++i) {
    double h = 0;
    const int n = iws_map_wall(map, i, &h, nullptr, 0);
    if (n < 2) continue;
    pts.resize((size_t)n);
    iws_map_wall(map, i, &h, pts.data(), n);
    std::vector<Point> poly;
    for (const iws_vec2& v : pts) poly.push_back({v.x, v.y});
    for (size_t k = 0; k < poly.size(); ++k) add_edge(poly[k], poly[(k + 1) % poly.size()]);
    std::vector<iws::Vec> ring;
    for (Point c : poly) ring.push_back(vec(c));
    polygons_.push_back(std::move(ring));
  }
  index_edges();
  // Nodes: each corner pushed out along its bisector to the offset faces' meeting point. A
  // reflex corner's bisector points into its wall, and a node too near another wall is no use:
  // both fail the free test and are dropped.
  for (const std::vector<iws::Vec>& ring : polygons_) {
    if (ring.size() < 3) continue;
    const size_t n = ring.size();
    for (size_t k = 0; k < n; ++k) {
      auto at = [&](size_t i) { return Point{ring[i].x(), ring[i].y()}; };
      const Point c = at(k), a = at((k + n - 1) % n), b = at((k + 1) % n);
      const double la = length(c, a), lb = length(c, b);
      if (la <= 0 || lb <= 0) continue;
      const Point bis{(c.x - a.x) / la + (c.x - b.x) / lb, (c.y - a.y) / la + (c.y - b.y) / lb};
      const double lbis = std::hypot(bis.x, bis.y);  // 2 cos(half the corner's angle)
      if (lbis < 1e-9) continue;                      // a straight run: no corner
      const double half_sin = std::sqrt(std::max(0.0, 1.0 - lbis * lbis / 4.0));
      const double out = std::min(r_ / std::max(half_sin, 1e-9), 4.0 * r_) * kPushOut;
      const Point node{c.x + bis.x / lbis * out, c.y + bis.y / lbis * out};
      if (node.x <= 0 || node.y <= 0 || node.x >= width_ || node.y >= height_) continue;
      if (inside_wall(node) || wall_distance(node) < r_ * kSlack) continue;
      nodes_.push_back(node);
    }
  }
  links_.assign(nodes_.size(), {});
  for (size_t i = 0; i < nodes_.size(); ++i)
    for (size_t j = i + 1; j < nodes_.size(); ++j)
      if (clear(nodes_[i], nodes_[j], r_ * kSlack)) {
        const double l = length(nodes_[i], nodes_[j]);
        links_[i].push_back({(int)j, l});
        links_[j].push_back({(int)i, l});
      }
}

void PathGraph::index_edges() {
  // About 64 cells along the longer side, none under 1 m.
  cell_ = std::max(1.0, std::max(width_, height_) / 64);
  nx_ = std::max(1, (int)std::ceil(width_ / cell_));
  ny_ = std::max(1, (int)std::ceil(height_ / cell_));
  cells_.assign((size_t)nx_ * (size_t)ny_, {});
  auto cx = [this](double x) { return cell_index(x, nx_); };
  auto cy = [this](double y) { return cell_index(y, ny_); };
  for (size_t i = 0; i < edges_.size(); ++i) {
    const Edge& e = edges_[i];
    for (int iy = cy(e.y0); iy <= cy(e.y1); ++iy)
      for (int ix = cx(e.x0); ix <= cx(e.x1); ++ix) cells_[(size_t)iy * (size_t)nx_ + (size_t)ix].push_back((int)i);
  }
  stamp_.assign(edges_.size(), 0);
}

int PathGraph::cell_index(double v, int n) const {
  // Clamped as a double first: a wall may reach far outside the lab (a corner at 1e50 loads), and
  // converting such a quotient to int is undefined. NaN goes to cell 0.
  const double c = std::floor(v / cell_);
  return c >= 0 ? (int)std::min(c, (double)(n - 1)) : 0;
}

bool PathGraph::clear(Point p, Point q, double margin) const {
  const double x0 = std::min(p.x, q.x) - margin, x1 = std::max(p.x, q.x) + margin;
  const double y0 = std::min(p.y, q.y) - margin, y1 = std::max(p.y, q.y) + margin;
  if (++visit_ == 0) std::fill(stamp_.begin(), stamp_.end(), 0), visit_ = 1;  // wrapped
  // Walk from p to q in half-cell steps, looking at the cells around each step's point, so the
  // walls nearest p, which block most segments, are tested first. A point of the segment is
  // within a quarter cell of a step's point, so an edge within the margin of it lies within
  // margin + cell / 4 of that point: k cells around it cover that.
  const double step = cell_ / 2, len = length(p, q);
  const int steps = std::max(1, (int)std::ceil(len / step));
  const int k = (int)std::floor((margin + step / 2) / cell_) + 1;
  for (int t = 0; t <= steps; ++t) {
    const double f = (double)t / steps;
    const int cx = cell_index(p.x + f * (q.x - p.x), nx_), cy = cell_index(p.y + f * (q.y - p.y), ny_);
    for (int iy = std::max(0, cy - k); iy <= std::min(ny_ - 1, cy + k); ++iy)
      for (int ix = std::max(0, cx - k); ix <= std::min(nx_ - 1, cx + k); ++ix)
        for (int i : cells_[(size_t)iy * (size_t)nx_ + (size_t)ix]) {
          if (stamp_[(size_t)i] == visit_) continue;
          stamp_[(size_t)i] = visit_;
          const Edge& e = edges_[(size_t)i];
          if (e.x1 < x0 || e.x0 > x1 || e.y1 < y0 || e.y0 > y1) continue;  // farther than margin
          if (segment_segment(p, q, e.a, e.b) < margin) return false;
        }
  }
  return true;
}

double PathGraph::wall_distance(Point p) const {
  double d = kInf;
  for (const Edge& e : edges_) d = std::min(d, point_segment(p, e.a, e.b));
  return d;
}

bool PathGraph::inside_wall(Point p) const {
  if (p.x < 0 || p.y < 0 || p.x > width_ || p.y > height_) return true;
  for (const std::vector<iws::Vec>& ring : polygons_)
    if (ring.size() >= 3 && iws::point_in_polygon(vec(p), ring.data(), (int)ring.size())) return true;
  return false;
}

double PathGraph::margin_at(Point p) const {
  return std::min(r_ * kSlack, wall_distance(p) * kSlack);
}

PathGraph::Field PathGraph::field_to(Point goal) const {
  Field f;
  f.goal = goal;
  f.node.assign(nodes_.size(), kInf);
  if (inside_wall(goal)) return f;
  f.goal_margin = margin_at(goal);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  for (size_t i = 0; i < nodes_.size(); ++i)
    if (clear(goal, nodes_[i], f.goal_margin)) {
      f.node[i] = length(goal, nodes_[i]);
      open.push({f.node[i], (int)i});
    }
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > f.node[(size_t)i]) continue;
    for (const auto& [j, l] : links_[(size_t)i])
      if (d + l < f.node[(size_t)j]) {
        f.node[(size_t)j] = d + l;
        open.push({d + l, j});
      }
  }
  return f;
}

double PathGraph::distance(const Field& f, Point p) const {
  if (inside_wall(p) || f.node.size() != nodes_.size()) return kInf;
  const double m = std::min(margin_at(p), f.goal_margin > 0 ? f.goal_margin : r_ * kSlack);
  if (f.goal_margin > 0 && clear(p, f.goal, m)) return length(p, f.goal);
  const double mp = margin_at(p);
  double best = kInf;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    if (!(f.node[i] < kInf)) continue;
    const double via = length(p, nodes_[i]) + f.node[i];
    if (via < best && clear(p, nodes_[i], mp)) best = via;
  }
  return best;
}

}  // namespace iwsd
