// SPDX-License-Identifier: MIT
// Body-against-map contact tests shared by the step and by placement queries.
#pragma once
#include "iwgeom/geometry.hpp"
#include "spatial_index.hpp"

namespace iws {

// Does the body touch or cross the lab's limits [0, width] x [0, height]?
inline bool touches_limits(double width, double height, const Obb& b) {
  if (b.radius > 0) {
    const Vec& c = b.centre;
    const double r = b.radius;
    return c.x() - r <= 0 || c.y() - r <= 0 || c.x() + r >= width || c.y() + r >= height;
  }
  for (const Vec& p : b.corner)
    if (p.x() <= 0 || p.y() <= 0 || p.x() >= width || p.y() >= height) return true;
  return false;
}

// Does the body touch a wall: an edge crossing or touching it, or the body lying wholly inside a
// wall polygon? `edges`/`polygons` dedupe repeated cell entries when given (may be NULL).
bool touches_walls(const StaticIndex& st, const Obb& b, Stamps* edges, Stamps* polygons);

}  // namespace iws
