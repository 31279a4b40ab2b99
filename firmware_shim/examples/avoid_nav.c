/* SPDX-License-Identifier: MIT */
#include "avoid_nav.h"

#include <math.h>
#include <string.h>

#define N (AVM_CELLS * AVM_CELLS)

static float g_pen[N];        /* extra cost factor a cell; < 0: blocked */
static int32_t g_heap[N];     /* cell indices, a binary min-heap on cost */
static int32_t g_slot[N];     /* a cell's place in the heap, -1 when not in it */
static int g_size;

static float* cost_of(avn_field* f) { return &f->cost[0][0]; }

static void sift_up(float* c, int i) {
  const int32_t v = g_heap[i];
  while (i > 0) {
    const int up = (i - 1) / 2;
    if (c[g_heap[up]] <= c[v]) break;
    g_heap[i] = g_heap[up], g_slot[g_heap[i]] = i, i = up;
  }
  g_heap[i] = v, g_slot[v] = i;
}

static void sift_down(float* c, int i) {
  const int32_t v = g_heap[i];
  for (;;) {
    int l = 2 * i + 1;
    if (l >= g_size) break;
    if (l + 1 < g_size && c[g_heap[l + 1]] < c[g_heap[l]]) ++l;
    if (c[g_heap[l]] >= c[v]) break;
    g_heap[i] = g_heap[l], g_slot[g_heap[i]] = i, i = l;
  }
  g_heap[i] = v, g_slot[v] = i;
}

/* Lowers a cell's cost, putting it in the heap or moving it up. */
static void relax(float* c, int32_t cell, float v) {
  if (v >= c[cell]) return;
  c[cell] = v;
  if (g_slot[cell] < 0) {
    g_heap[g_size] = cell, g_slot[cell] = g_size, ++g_size;
  }
  sift_up(c, g_slot[cell]);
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

static void grow_obstacles(const avm_map* m, double grow, double soft, double penalty, int max_age) {
  for (int i = 0; i < N; ++i) g_pen[i] = 0;
  make_stamp(grow, soft, penalty);
  for (int iy = 0; iy < AVM_CELLS; ++iy)
    for (int ix = 0; ix < AVM_CELLS; ++ix) {
      if (avm_state(m, ix, iy, max_age) != AVM_CONFIRMED) continue;
      const int inside = ix >= g_stamp.reach && iy >= g_stamp.reach &&
                         ix < AVM_CELLS - g_stamp.reach && iy < AVM_CELLS - g_stamp.reach;
      for (int k = 0; k < g_stamp.n; ++k) {
        const int x = ix + g_stamp.dx[k], y = iy + g_stamp.dy[k];
        if (!inside && (x < 0 || y < 0 || x >= AVM_CELLS || y >= AVM_CELLS)) continue;
        float* p = &g_pen[y * AVM_CELLS + x];
        const float v = g_stamp.value[k];
        if (v < 0) *p = -1;
        else if (*p >= 0 && v > *p) *p = v;
      }
    }
}

void avn_compute(avn_field* f, const avm_map* m, double gx, double gy, double grow, double soft,
                 double penalty, int max_age) {
  float* c = cost_of(f);
  f->x0 = m->x0, f->y0 = m->y0;
  grow_obstacles(m, grow, soft, penalty, max_age);
  for (int i = 0; i < N; ++i) c[i] = AVN_BLOCKED, g_slot[i] = -1;
  g_size = 0;
  int gix, giy;
  if (avm_index(m, gx, gy, &gix, &giy)) {
    if (g_pen[giy * AVM_CELLS + gix] >= 0) relax(c, giy * AVM_CELLS + gix, 0.0f);
  } else { /* the goal is beyond the map: its edge, as the crow flies */
    for (int k = 0; k < AVM_CELLS; ++k) {
      const int edge[4][2] = {{k, 0}, {k, AVM_CELLS - 1}, {0, k}, {AVM_CELLS - 1, k}};
      for (int e = 0; e < 4; ++e) {
        const int ix = edge[e][0], iy = edge[e][1], cell = iy * AVM_CELLS + ix;
        if (g_pen[cell] < 0) continue;
        const double x = m->x0 + (ix + 0.5) * AVM_CELL, y = m->y0 + (iy + 0.5) * AVM_CELL;
        relax(c, cell, (float)hypot(gx - x, gy - y));
      }
    }
  }
  static const int nx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, ny[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  static const float len[8] = {1, 1, 1, 1, 1.41421356f, 1.41421356f, 1.41421356f, 1.41421356f};
  while (g_size > 0) {
    const int32_t cell = g_heap[0];
    g_slot[cell] = -1;
    --g_size;
    if (g_size > 0) {
      g_heap[0] = g_heap[g_size], g_slot[g_heap[0]] = 0;
      sift_down(c, 0);
    }
    const int ix = cell % AVM_CELLS, iy = cell / AVM_CELLS;
    for (int k = 0; k < 8; ++k) {
      const int x = ix + nx[k], y = iy + ny[k];
      if (x < 0 || y < 0 || x >= AVM_CELLS || y >= AVM_CELLS) continue;
      const int32_t to = y * AVM_CELLS + x;
      if (g_pen[to] < 0) continue;
      relax(c, to, c[cell] + (float)AVM_CELL * len[k] * (1.0f + g_pen[to]));
    }
  }
}

double avn_cost(const avn_field* f, double gx, double gy, double x, double y) {
  const double fx = floor((x - f->x0) / AVM_CELL), fy = floor((y - f->y0) / AVM_CELL);
  if (!(fx >= 0 && fy >= 0 && fx < AVM_CELLS && fy < AVM_CELLS)) return hypot(gx - x, gy - y);
  return f->cost[(int)fy][(int)fx];
}
