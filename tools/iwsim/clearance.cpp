// SPDX-License-Identifier: MIT
#include "clearance.hpp"

#include <algorithm>
#include <cmath>

namespace iwcli {
namespace {

double point_edge(iws_vec2 p, iws_vec2 a, iws_vec2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// Nearest distance from any of pts to the closed polyline `poly`.
double points_to_polygon(const iws_vec2* pts, int n, const std::vector<iws_vec2>& poly, double best) {
  const size_t m = poly.size();
  for (int i = 0; i < n; ++i)
    for (size_t k = 0; k < m; ++k) best = std::min(best, point_edge(pts[i], poly[k], poly[(k + 1) % m]));
  return best;
}

}  // namespace

Clearance::Clearance(const iws_map* map, double cap) : cap_(cap) {
  const double w = iws_map_width(map), h = iws_map_height(map);
  const iws_vec2 limits[4] = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  for (int k = 0; k < 4; ++k) {  // each limit an edge of its own, so a body inside is not "in" it
    const iws_vec2 a = limits[k], b = limits[(k + 1) % 4];
    walls_.push_back({{a, b}, std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x),
                      std::max(a.y, b.y)});
  }
  std::vector<iws_vec2> pts;
  for (int i = 0; i < iws_map_wall_count(map); ++i) {
    double height = 0;
    const int n = iws_map_wall(map, i, &height, nullptr, 0);
    pts.resize((size_t)n);
    iws_map_wall(map, i, &height, pts.data(), n);
    Polygon p{pts, pts[0].x, pts[0].y, pts[0].x, pts[0].y};
    for (const iws_vec2& q : pts)
      p.x0 = std::min(p.x0, q.x), p.y0 = std::min(p.y0, q.y), p.x1 = std::max(p.x1, q.x),
      p.y1 = std::max(p.y1, q.y);
    walls_.push_back(std::move(p));
  }
}

double Clearance::rectangle(const iws_vec2 c[4]) const {
  double x0 = c[0].x, y0 = c[0].y, x1 = c[0].x, y1 = c[0].y;
  for (int i = 1; i < 4; ++i)
    x0 = std::min(x0, c[i].x), y0 = std::min(y0, c[i].y), x1 = std::max(x1, c[i].x),
    y1 = std::max(y1, c[i].y);
  const std::vector<iws_vec2> body(c, c + 4);
  double best = cap_;
  for (const Polygon& w : walls_) {
    const double gx = std::max({w.x0 - x1, x0 - w.x1, 0.0}), gy = std::max({w.y0 - y1, y0 - w.y1, 0.0});
    if (std::hypot(gx, gy) >= best) continue;  // its box is already farther than the nearest
    best = points_to_polygon(c, 4, w.pts, best);
    best = points_to_polygon(w.pts.data(), (int)w.pts.size(), body, best);
  }
  return best;
}

double Clearance::disc(iws_vec2 centre, double r) const {
  double best = cap_ + r;
  for (const Polygon& w : walls_) {
    const double gx = std::max({w.x0 - centre.x, centre.x - w.x1, 0.0});
    const double gy = std::max({w.y0 - centre.y, centre.y - w.y1, 0.0});
    if (std::hypot(gx, gy) >= best) continue;
    best = points_to_polygon(&centre, 1, w.pts, best);
  }
  return std::max(0.0, std::min(best - r, cap_));
}

}  // namespace iwcli
