/* SPDX-License-Identifier: MIT */
#include "avoid_nav.h"

#include <math.h>
#include <string.h>

/* Cells are indexed on the padded grid of avn_field.cost: a ring of blocked cells round the map
 * spares the neighbour loop its bounds checks. */
#define SIDE AVN_SIDE
#define PADDED (SIDE * SIDE)
#define AT(ix, iy) (((iy) + 1) * SIDE + (ix) + 1)

/* The open cells wait in buckets of cost: every cell in a bucket is final once the buckets before
 * it are done, since a step costs at least AVM_CELL > BUCKET_W. So a cell's cost is the same as a
 * heap's Dijkstra gives (the least cost over paths, each summed from the goal in float), in time
 * linear in the cells. (A cell lowered after it was taken would go back in, so the costs stay
 * exact even where that fails; tests/avoid_nav_test.cpp checks them.) The ring of buckets spans
 * more than the map's diagonal plus a step: a seed on the map's edge and any relaxed cell are
 * never a ring's length ahead of the bucket in hand. */
#define BUCKET_W 0.04
#define BUCKETS 1024

static float g_factor[PADDED];  /* a step into the cell costs its length times this; 0: blocked */
static int32_t g_next[PADDED];  /* the next cell in its bucket, -1 at the end */
static int32_t g_prev[PADDED];  /* the cell before; -2 - bucket for a bucket's first; -1: none */
static int32_t g_head[BUCKETS]; /* a bucket's first cell, -1 when empty */
static double g_base;           /* the cost of bucket 0 */
static int64_t g_current;       /* the bucket being emptied, counted from g_base */
static int g_queued;

static inline void unlink_cell(int32_t cell) {
  const int32_t before = g_prev[cell], after = g_next[cell];
  if (before >= 0) g_next[before] = after;
  else g_head[-2 - before] = after;
  if (after >= 0) g_prev[after] = before;
  g_prev[cell] = -1;
  --g_queued;
}

static inline void link_cell(int32_t cell, float cost) {
  /* Never behind the bucket in hand nor a ring ahead: only costs so large that a step no longer
   * adds to them in float (a goal thousands of km off) could ask for either. */
  const double k = ((double)cost - g_base) * (1.0 / BUCKET_W);
  int64_t bucket = g_current;
  if (k >= (double)(g_current + 1))
    bucket = k < (double)(g_current + BUCKETS - 1) ? (int64_t)k : g_current + BUCKETS - 1;
  const int32_t b = (int32_t)(bucket % BUCKETS);
  g_next[cell] = g_head[b];
  if (g_head[b] >= 0) g_prev[g_head[b]] = cell;
  g_prev[cell] = -2 - b;
  g_head[b] = cell;
  ++g_queued;
}

/* Lowers a cell's cost, putting it in its bucket or moving it to an earlier one. */
static inline void relax(float* c, int32_t cell, float v) {
  if (!(v < c[cell])) return;
  if (g_prev[cell] != -1) unlink_cell(cell);
  c[cell] = v;
  link_cell(cell, v);
}

/* The stamp of one obstacle cell: the offsets within grow + soft and what each gets (-1 blocked,
 * else the extra cost factor), made once for the settings in use. */
#define MAX_STAMP 4096
static struct {
  int n, reach;
  double grow, soft, penalty;
  int8_t dx[MAX_STAMP], dy[MAX_STAMP];
  float value[MAX_STAMP];
} g_stamp;

static void make_stamp(double grow, double soft, double penalty) {
  if (g_stamp.n && g_stamp.grow == grow && g_stamp.soft == soft && g_stamp.penalty == penalty) return;
  g_stamp.grow = grow, g_stamp.soft = soft, g_stamp.penalty = penalty, g_stamp.n = 0;
  int reach = (int)ceil((grow + soft) / AVM_CELL);
  if (reach > 31) reach = 31; /* 1.5 m: MAX_STAMP offsets */
  g_stamp.reach = reach;
  const double g2 = (grow / AVM_CELL) * (grow / AVM_CELL);
  const double outer = (grow + soft) / AVM_CELL;
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      const double d2 = (double)dx * dx + (double)dy * dy;
      float v;
      if (d2 <= g2) v = -1;
      else if (d2 <= outer * outer) v = (float)(penalty * (1.0 - (sqrt(d2) * AVM_CELL - grow) / soft));
      else continue;
      if (g_stamp.n == MAX_STAMP) return;
      g_stamp.dx[g_stamp.n] = (int8_t)dx, g_stamp.dy[g_stamp.n] = (int8_t)dy;
      g_stamp.value[g_stamp.n] = v;
      ++g_stamp.n;
    }
}

/* g_factor: 0 in the cells the grown obstacles cover and on the ring, else 1 + the penalty. */
static void grow_obstacles(const avm_map* m, double grow, double soft, double penalty, int max_age) {
  float* pen = g_factor; /* first the penalty, -1 blocked; then the factor in place */
  for (int i = 0; i < PADDED; ++i) pen[i] = 0;
  make_stamp(grow, soft, penalty);
  for (int iy = 0; iy < AVM_CELLS; ++iy)
    for (int ix = 0; ix < AVM_CELLS; ++ix) {
      if (avm_state(m, ix, iy, max_age) != AVM_CONFIRMED) continue;
      const int inside = ix >= g_stamp.reach && iy >= g_stamp.reach &&
                         ix < AVM_CELLS - g_stamp.reach && iy < AVM_CELLS - g_stamp.reach;
      for (int k = 0; k < g_stamp.n; ++k) {
        const int x = ix + g_stamp.dx[k], y = iy + g_stamp.dy[k];
        if (!inside && (x < 0 || y < 0 || x >= AVM_CELLS || y >= AVM_CELLS)) continue;
        float* p = &pen[AT(x, y)];
        const float v = g_stamp.value[k];
        if (v < 0) *p = -1;
        else if (*p >= 0 && v > *p) *p = v;
      }
    }
  for (int i = 0; i < PADDED; ++i) pen[i] = pen[i] < 0 ? 0.0f : 1.0f + pen[i];
  for (int k = 0; k < SIDE; ++k)
    g_factor[k] = g_factor[PADDED - 1 - k] = g_factor[k * SIDE] = g_factor[k * SIDE + SIDE - 1] = 0;
}

void avn_compute(avn_field* f, const avm_map* m, double gx, double gy, double grow, double soft,
                 double penalty, int max_age) {
  float* c = &f->cost[0][0];
  f->x0 = m->x0, f->y0 = m->y0;
  grow_obstacles(m, grow, soft, penalty, max_age);
  for (int i = 0; i < PADDED; ++i) c[i] = AVN_BLOCKED, g_prev[i] = -1;
  for (int b = 0; b < BUCKETS; ++b) g_head[b] = -1;
  g_queued = 0, g_current = 0, g_base = 0;
  int gix, giy;
  if (avm_index(m, gx, gy, &gix, &giy)) {
    if (g_factor[AT(gix, giy)] > 0) relax(c, AT(gix, giy), 0.0f);
  } else { /* the goal is beyond the map: its edge, as the crow flies */
    for (int pass = 0; pass < 2; ++pass) { /* the least of them first: bucket 0 */
      float least = AVN_BLOCKED;
      for (int k = 0; k < AVM_CELLS; ++k) {
        const int edge[4][2] = {{k, 0}, {k, AVM_CELLS - 1}, {0, k}, {AVM_CELLS - 1, k}};
        for (int e = 0; e < 4; ++e) {
          const int ix = edge[e][0], iy = edge[e][1], cell = AT(ix, iy);
          if (!(g_factor[cell] > 0)) continue;
          const double x = m->x0 + (ix + 0.5) * AVM_CELL, y = m->y0 + (iy + 0.5) * AVM_CELL;
          const float v = (float)hypot(gx - x, gy - y);
          if (pass == 0) least = v < least ? v : least;
          else relax(c, cell, v);
        }
      }
      if (pass == 0) g_base = least;
    }
  }
  static const int32_t step[8] = {1, -1, SIDE, -SIDE, SIDE + 1, -SIDE + 1, SIDE - 1, -SIDE - 1};
  static const float len[8] = {1, 1, 1, 1, 1.41421356f, 1.41421356f, 1.41421356f, 1.41421356f};
  float w[8];
  for (int k = 0; k < 8; ++k) w[k] = (float)AVM_CELL * len[k];
  for (; g_queued > 0; ++g_current) {
    const int32_t b = (int32_t)(g_current % BUCKETS);
    while (g_head[b] >= 0) { /* a relaxed cell goes to a later bucket (or, see link_cell, this one) */
      const int32_t cell = g_head[b];
      unlink_cell(cell);
      for (int k = 0; k < 8; ++k) {
        const int32_t to = cell + step[k];
        if (g_factor[to] > 0) relax(c, to, c[cell] + w[k] * g_factor[to]);
      }
    }
  }
}

float avn_step_factor(int ix, int iy) {
  if (ix < -1 || iy < -1 || ix > AVM_CELLS || iy > AVM_CELLS) return 0;
  return g_factor[AT(ix, iy)];
}

double avn_cost(const avn_field* f, double gx, double gy, double x, double y) {
  const double fx = floor((x - f->x0) / AVM_CELL), fy = floor((y - f->y0) / AVM_CELL);
  if (!(fx >= 0 && fy >= 0 && fx < AVM_CELLS && fy < AVM_CELLS)) return hypot(gx - x, gy - y);
  return f->cost[(int)fy + 1][(int)fx + 1];
}
