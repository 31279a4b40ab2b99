// SPDX-License-Identifier: MIT
// Uniform-grid spatial indexes over the lab. Cells cover the lab plus one cell of margin; anything
// outside maps to the nearest border cell (monotonic clamping keeps every overlap).
//
//  - StaticIndex: wall edges and wall polygons, built once when the world is created.
//  - DynamicIndex: robot bodies, rebuilt every step by a counting sort into storage reserved when
//    robots are added, so a step never allocates.
#pragma once
#include <cstdint>
#include <algorithm>
#include <vector>

#include "iwgeom/geometry.hpp"

namespace iws {

struct GridShape {
  double x0 = 0, y0 = 0, cell = 1;  // origin (m) and cell size (m)
  int nx = 1, ny = 1;

  static GridShape over(double width, double height, double cell);
  int ncells() const { return nx * ny; }  // only once bounded by StaticIndex::build
  // Inclusive cell ranges overlapped by a box, clamped to the grid.
  void range(const Aabb& b, int* ix0, int* iy0, int* ix1, int* iy1) const {
    const double inv = 1.0 / cell;
    *ix0 = clamp((b.x0 - x0) * inv, nx);
    *ix1 = clamp((b.x1 - x0) * inv, nx);
    *iy0 = clamp((b.y0 - y0) * inv, ny);
    *iy1 = clamp((b.y1 - y0) * inv, ny);
  }

 private:
  static int clamp(double v, int n) {
    if (!(v > 0)) return 0;  // also NaN
    if (v >= n - 1) return n - 1;
    return (int)v;
  }
};

// A CSR list of item indices per cell.
struct CellLists {
  std::vector<int32_t> start;  // ncells + 1
  std::vector<int32_t> items;
  const int32_t* begin(int c) const { return items.data() + start[(size_t)c]; }
  const int32_t* end(int c) const { return items.data() + start[(size_t)c + 1]; }
};

// Fills per-cell lists of item indices: item i goes into every cell its box overlaps.
template <class BoxOf>
void fill_lists(const GridShape& g, int n, BoxOf box_of, CellLists* out) {
  out->start.assign((size_t)g.ncells() + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int32_t> cursor;
    if (pass == 1) {
      for (int c = 0; c < g.ncells(); ++c) out->start[(size_t)c + 1] += out->start[(size_t)c];
      out->items.assign((size_t)out->start.back(), 0);
      cursor.assign(out->start.begin(), out->start.end() - 1);
    }
    for (int i = 0; i < n; ++i) {
      int ix0, iy0, ix1, iy1;
      g.range(box_of(i), &ix0, &iy0, &ix1, &iy1);
      for (int iy = iy0; iy <= iy1; ++iy)
        for (int ix = ix0; ix <= ix1; ++ix) {
          int c = iy * g.nx + ix;
          if (pass == 0) ++out->start[(size_t)c + 1];
          else out->items[(size_t)cursor[(size_t)c]++] = i;
        }
    }
  }
}

struct Edge {
  Vec a, b;
  int32_t wall;   // index of its wall polygon, or -1 for the lab's outer limits
  double height;  // m (the limits are infinitely high)
};

struct Polygon {
  int32_t first, count;  // range in StaticIndex::points
  double height;         // m
  Aabb box;
};

class StaticIndex {
 public:
  static constexpr int kMaxCells = 1 << 20;
  static constexpr double kMaxEntries = 8e6;

  GridShape shape;
  std::vector<Edge> edges;
  std::vector<Polygon> polygons;
  std::vector<Vec> points;
  std::vector<Aabb> edge_boxes;  // parallel to edges
  CellLists edge_cells, polygon_cells;

  // After edges/polygons are filled. `cell` (m) is a hint: it is doubled until the grid has at
  // most kMaxCells cells and kMaxEntries list entries.
  void build(double width, double height, double cell);
};

// Wall edges for sensing. Each cell lists every edge whose box comes within `reach` of the cell, so
// everything within `reach` of any point of a cell is in that one list: a sensing query reads one
// list instead of visiting every cell its range covers. Rebuilt when a robot that sees farther is
// added (outside the step).
class SenseIndex {
 public:
  GridShape shape;
  CellLists cells;
  double reach = -1;  // m
  void build(const StaticIndex& st, double width, double height, double reach);
};

class DynamicIndex {
 public:
  void reset(const GridShape& shape);
  void reserve_items(size_t n) {
    items_.reserve(n);
    boxes_.reserve(n);
  }
  // Bodies: a count pass then a fill pass over the same boxes.
  void begin();
  void count(const Aabb& b);
  void commit_counts();
  void add(const Aabb& b, int32_t robot);
  const int32_t* begin(int c) const { return items_.data() + start_[(size_t)c]; }
  // Valid once every counted box was added (then each cell is full up to the next's start).
  const int32_t* end(int c) const { return items_.data() + start_[(size_t)c + 1]; }
  // The box each entry was added with, parallel to the items (begin(c)[k] has boxes(c)[k]): a
  // query rejects the far entries reading these in a row, before it touches any robot's data.
  const Aabb* boxes(int c) const { return boxes_.data() + start_[(size_t)c]; }
  const GridShape& shape() const { return shape_; }

 private:
  GridShape shape_;
  std::vector<int32_t> start_, fill_, items_;
  std::vector<Aabb> boxes_;
};

// Dedupe stamps: one per item; a query bumps the epoch, so "seen" needs no clearing.
class Stamps {
 public:
  void resize(size_t n) { stamp_.assign(n, 0); }
  void next() {
    if (++epoch_ == 0) {
      std::fill(stamp_.begin(), stamp_.end(), 0u);
      epoch_ = 1;
    }
  }
  bool first_visit(int32_t i) {
    if (stamp_[(size_t)i] == epoch_) return false;
    stamp_[(size_t)i] = epoch_;
    return true;
  }

 private:
  std::vector<uint32_t> stamp_;
  uint32_t epoch_ = 0;
};

}  // namespace iws
