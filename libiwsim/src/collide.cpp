// SPDX-License-Identifier: MIT
#include "collide.hpp"

namespace iws {

bool touches_walls(const StaticIndex& st, const Obb& b, Stamps* edges, Stamps* polygons) {
  int ix0, iy0, ix1, iy1;
  st.shape.range(b.box, &ix0, &iy0, &ix1, &iy1);
  if (edges) edges->next();
  if (polygons) polygons->next();
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      const int c = iy * st.shape.nx + ix;
      for (const int32_t* e = st.edge_cells.begin(c); e != st.edge_cells.end(c); ++e) {
        const Edge& edge = st.edges[(size_t)*e];
        if (edge.wall < 0) continue;  // the limits are tested by corners
        if (edges && !edges->first_visit(*e)) continue;
        if (segment_touches_body(edge.a, edge.b, b)) return true;
      }
      // Full containment: no edge touches, but a point of the body (a corner, or a disc's
      // centre) lies inside the polygon.
      const Vec& inner = b.radius > 0 ? b.centre : b.corner[0];
      for (const int32_t* p = st.polygon_cells.begin(c); p != st.polygon_cells.end(c); ++p) {
        if (polygons && !polygons->first_visit(*p)) continue;
        const Polygon& poly = st.polygons[(size_t)*p];
        if (poly.box.contains(inner) &&
            point_in_polygon(inner, &st.points[(size_t)poly.first], poly.count))
          return true;
      }
    }
  return false;
}

}  // namespace iws
