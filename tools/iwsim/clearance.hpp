// SPDX-License-Identifier: MIT
// Clearance: the distance from a robot's body to the nearest wall, obstacle or lab limit, for the
// run report's minimum clearance. Two disjoint polygons are nearest at a vertex of one and an edge
// of the other, so vertex-to-edge distances both ways give it exactly; walls farther than `cap`
// (bounding boxes first) are not measured, and the answer is then at most `cap`.
#pragma once
#include <vector>

#include "iwsim/iwsim.h"

namespace iwcli {

class Clearance {
 public:
  Clearance(const iws_map* map, double cap);
  // m: of a rectangle given by its corners (world frame).
  double rectangle(const iws_vec2 corners[4]) const;
  // m: of a disc (centre, radius); 0 when it touches.
  double disc(iws_vec2 centre, double radius) const;

 private:
  struct Polygon {
    std::vector<iws_vec2> pts;
    double x0, y0, x1, y1;  // bounding box
  };
  std::vector<Polygon> walls_;  // the lab's limits as four thin edges, then every wall
  double cap_;
};

}  // namespace iwcli
