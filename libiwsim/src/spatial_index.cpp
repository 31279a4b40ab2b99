// SPDX-License-Identifier: MIT
#include "spatial_index.hpp"

#include "iwsim/base.h"

#include <algorithm>
#include <cmath>

namespace iws {

GridShape GridShape::over(double width, double height, double cell) {
  GridShape g;
  // Whatever reaches here: a cell that is not a positive finite size becomes one cell over the
  // whole lab (the API bounds bodies and ranges; this keeps a bad value from hanging or wrapping).
  const double whole = std::fmax(std::fmax(width, height), 1.0);
  if (!(cell > 0 && cell <= 4 * IWS_MAX_COORD)) cell = std::isfinite(whole) ? whole : 4 * IWS_MAX_COORD;
  g.cell = cell;
  g.x0 = -cell;
  g.y0 = -cell;
  // Computed in double and bounded before the conversion: a huge lab must not overflow an int.
  auto cells = [&](double extent) {
    const double n = std::ceil((extent + 2 * cell) / cell);
    return n >= 1 << 24 ? 1 << 24 : (n >= 1 ? (int)n : 1);  // NaN: one cell
  };
  g.nx = cells(width);
  g.ny = cells(height);
  return g;
}

void StaticIndex::build(double width, double height, double cell) {
  // Coarsen the hint until the grid and its lists stay small: long diagonal edges in a huge lab
  // would otherwise fill millions of cells. Results never depend on the cell size.
  for (;;) {
    shape = GridShape::over(width, height, cell);
    double entries = 0;
    auto add_box = [&](const Aabb& b) {
      int ix0, iy0, ix1, iy1;
      shape.range(b, &ix0, &iy0, &ix1, &iy1);
      entries += (double)(ix1 - ix0 + 1) * (double)(iy1 - iy0 + 1);
    };
    for (const Edge& e : edges) add_box(Aabb::of_segment(e.a, e.b));
    for (const Polygon& p : polygons) add_box(p.box);
    if (((double)shape.nx * shape.ny <= kMaxCells && entries <= kMaxEntries) || (shape.nx <= 2 && shape.ny <= 2))
      break;
    cell *= 2;
  }
  fill_lists(shape, (int)edges.size(),
             [&](int i) { return Aabb::of_segment(edges[(size_t)i].a, edges[(size_t)i].b); },
             &edge_cells);
  fill_lists(shape, (int)polygons.size(), [&](int i) { return polygons[(size_t)i].box; },
             &polygon_cells);
  edge_boxes.clear();
  for (const Edge& e : edges) edge_boxes.push_back(Aabb::of_segment(e.a, e.b));
}

void SenseIndex::build(const StaticIndex& st, double width, double height, double r) {
  reach = r;
  auto grown = [&](int i) {
    const Aabb& b = st.edge_boxes[(size_t)i];
    return Aabb{b.x0 - r, b.y0 - r, b.x1 + r, b.y1 + r};
  };
  const int n = (int)st.edges.size();
  for (double cell = std::fmax(st.shape.cell, 0.5 * r);; cell *= 2) {
    shape = GridShape::over(width, height, cell);
    double entries = 0;
    for (int i = 0; i < n; ++i) {
      int ix0, iy0, ix1, iy1;
      shape.range(grown(i), &ix0, &iy0, &ix1, &iy1);
      entries += (double)(ix1 - ix0 + 1) * (double)(iy1 - iy0 + 1);
    }
    if (((double)shape.nx * shape.ny <= StaticIndex::kMaxCells &&
         entries <= StaticIndex::kMaxEntries) ||
        (shape.nx <= 2 && shape.ny <= 2))
      break;
  }
  fill_lists(shape, n, grown, &cells);
}

void DynamicIndex::reset(const GridShape& shape) {
  shape_ = shape;
  start_.assign((size_t)shape.ncells() + 1, 0);
  fill_.assign((size_t)shape.ncells(), 0);
}

void DynamicIndex::begin() {
  std::fill(start_.begin(), start_.end(), 0);
  std::fill(fill_.begin(), fill_.end(), 0);
}

void DynamicIndex::count(const Aabb& b) {
  int ix0, iy0, ix1, iy1;
  shape_.range(b, &ix0, &iy0, &ix1, &iy1);
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) ++start_[(size_t)(iy * shape_.nx + ix) + 1];
}

void DynamicIndex::commit_counts() {
  for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  // Capacity was reserved for the worst case when robots were added: resize never reallocates.
  items_.resize((size_t)start_.back());
  boxes_.resize((size_t)start_.back());
}

void DynamicIndex::add(const Aabb& b, int32_t robot) {
  int ix0, iy0, ix1, iy1;
  shape_.range(b, &ix0, &iy0, &ix1, &iy1);
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      size_t c = (size_t)(iy * shape_.nx + ix);
      const size_t at = (size_t)start_[c] + (size_t)fill_[c]++;
      items_[at] = robot;
      boxes_[at] = b;
    }
}

}  // namespace iws
