// SPDX-License-Identifier: MIT
// How far a robot is from a point of the lab along the way it could drive: the length of the
// shortest path a disc of radius `clearance` can follow without touching a wall. Ciber-Rato's
// competitive score charges a returning robot by this distance back to its start (its cbGraph).
//
// The graph: every convex wall corner gives one node, pushed out along the corner's bisector to
// where the two faces' offset lines (at the clearance) meet; two nodes are linked when the
// straight segment between them keeps the clearance from every wall edge and the lab's limits.
// Around a right-angled corner this path turns at the offset square's corner, so it is longer
// than the exact rounded path by at most (2 - pi/2) * clearance per corner passed (0.21 m for
// Ciber-Rato's disc); Ciber-Rato's own graph uses tangent points on circles of that radius.
//
// Units are the map's (m). The clearance tests walk a uniform grid of the wall edges from one end
// of the segment, so a blocked segment stops at the first wall near it. A graph is built when a
// referee first needs one: 3 ms for Ciber-Rato's largest lab (158 corners; a way-back query then
// costs 10-30 us), but 0.9 s for the 394-wall generated crowd world (1,593 nodes, every pair
// tested; a query 0.8 ms). Never in the world's step.
#pragma once
#include <cstdint>
#include <vector>

#include "iwgeom/geometry.hpp"  // the world's plane geometry
#include "iwsim/iwsim.h"

namespace iwsd {

struct Point {
  double x, y;
};

class PathGraph {
 public:
  // The map is read here and not kept.
  PathGraph(const iws_map* map, double clearance);

  // The shortest lengths from every node to one goal (a robot's start), for distance().
  struct Field {
    Point goal{};
    double goal_margin = 0;   // the clearance segments from the goal keep
    std::vector<double> node;  // +inf: no way to the goal
  };
  Field field_to(Point goal) const;

  // The length of the shortest way from p to the field's goal; +inf when there is none (p inside
  // a wall, or walled off). A point nearer a wall than the clearance (a robot pressed against
  // it) keeps what clearance it has on the first leg.
  double distance(const Field& f, Point p) const;

  size_t nodes() const { return nodes_.size(); }
  double clearance() const { return r_; }

 private:
  struct Edge {
    Point a, b;
    double x0, y0, x1, y1;  // its box, for a cheap first test
  };
  bool clear(Point p, Point q, double margin) const;  // the segment keeps margin from every edge
  double wall_distance(Point p) const;
  bool inside_wall(Point p) const;
  double margin_at(Point p) const;

  void index_edges();
  int cell_index(double v, int n) const;  // the grid cell of coordinate v, clamped to [0, n)

  double r_;
  double width_, height_;
  std::vector<Edge> edges_;
  // The edge grid: cell (ix, iy) lists the edges whose boxes overlap it. A test marks the edges
  // it has looked at (stamp_) so an edge in several cells is tested once.
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;
  mutable std::vector<uint32_t> stamp_;
  mutable uint32_t visit_ = 0;
  std::vector<std::vector<iws::Vec>> polygons_;
  std::vector<Point> nodes_;
  std::vector<std::vector<std::pair<int, double>>> links_;  // per node: (node, length)
};

}  // namespace iwsd
