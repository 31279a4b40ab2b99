/* SPDX-License-Identifier: MIT */
#include "avoid_map.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define HALF (AVM_CELLS / 2)

void avm_reset(avm_map* m, double x, double y) {
  memset(m, 0, sizeof *m);
  m->x0 = x - HALF * AVM_CELL;
  m->y0 = y - HALF * AVM_CELL;
}

int avm_index(const avm_map* m, double x, double y, int* ix, int* iy) {
  const double fx = floor((x - m->x0) / AVM_CELL), fy = floor((y - m->y0) / AVM_CELL);
  if (!(fx >= 0 && fy >= 0 && fx < AVM_CELLS && fy < AVM_CELLS)) return 0;
  *ix = (int)fx, *iy = (int)fy;
  return 1;
}

void avm_follow(avm_map* m, double x, double y) {
  const double cx = m->x0 + HALF * AVM_CELL, cy = m->y0 + HALF * AVM_CELL;
  if (fabs(x - cx) < 2.0 && fabs(y - cy) < 2.0) return;
  /* Cell (ix, iy) takes what was in (ix + sx, iy + sy); rows copied in the order that reads each
   * before it is overwritten, what comes in from outside starts empty. */
  const int sx = (int)floor((x - cx) / AVM_CELL + 0.5), sy = (int)floor((y - cy) / AVM_CELL + 0.5);
  const size_t row = sizeof m->cell[0];
  for (int k = 0; k < AVM_CELLS; ++k) {
    const int iy = sy >= 0 ? k : AVM_CELLS - 1 - k, from = iy + sy;
    avm_cell* dst = m->cell[iy];
    if (from < 0 || from >= AVM_CELLS || abs(sx) >= AVM_CELLS) {
      memset(dst, 0, row);
      continue;
    }
    const avm_cell* src = m->cell[from];
    const int n = AVM_CELLS - abs(sx);
    if (sx >= 0) {
      memmove(dst, src + sx, (size_t)n * sizeof *dst);
      memset(dst + n, 0, (size_t)sx * sizeof *dst);
    } else {
      memmove(dst - sx, src, (size_t)n * sizeof *dst);
      memset(dst, 0, (size_t)(-sx) * sizeof *dst);
    }
  }
  m->x0 += sx * AVM_CELL;
  m->y0 += sy * AVM_CELL;
}


void avm_cells_near(const avm_map* m, double x, double y, double r, int* ix0, int* iy0, int* ix1,
                    int* iy1) {
  *ix0 = (int)fmax(0, floor((x - r - m->x0) / AVM_CELL));
  *iy0 = (int)fmax(0, floor((y - r - m->y0) / AVM_CELL));
  *ix1 = (int)fmin(AVM_CELLS - 1, floor((x + r - m->x0) / AVM_CELL));
  *iy1 = (int)fmin(AVM_CELLS - 1, floor((y + r - m->y0) / AVM_CELL));
}

/* The cells (clamped to the map) of the bounding box of the sector about (x, y) of radius r along
 * the unit vector (ux, uy), within the half angle whose cosine is cos_half, and one cell more: a
 * superset of the cells whose centres lie in the sector. */
static void sector_cells(const avm_map* m, double x, double y, double ux, double uy, double cos_half,
                         double r, int* ix0, int* iy0, int* ix1, int* iy1) {
  const double sin_half = sqrt(fmax(0.0, 1.0 - cos_half * cos_half));
  double lo_x = x, hi_x = x, lo_y = y, hi_y = y;
  const double ends[2][2] = {{ux * cos_half - uy * sin_half, uy * cos_half + ux * sin_half},
                             {ux * cos_half + uy * sin_half, uy * cos_half - ux * sin_half}};
  for (int e = 0; e < 2; ++e) {
    lo_x = fmin(lo_x, x + r * ends[e][0]), hi_x = fmax(hi_x, x + r * ends[e][0]);
    lo_y = fmin(lo_y, y + r * ends[e][1]), hi_y = fmax(hi_y, y + r * ends[e][1]);
  }
  /* Where the arc passes an axis direction, it reaches r along it. */
  if (ux >= cos_half) hi_x = x + r;
  if (-ux >= cos_half) lo_x = x - r;
  if (uy >= cos_half) hi_y = y + r;
  if (-uy >= cos_half) lo_y = y - r;
  *ix0 = (int)fmax(0, floor((lo_x - AVM_CELL - m->x0) / AVM_CELL));
  *iy0 = (int)fmax(0, floor((lo_y - AVM_CELL - m->y0) / AVM_CELL));
  *ix1 = (int)fmin(AVM_CELLS - 1, floor((hi_x + AVM_CELL - m->x0) / AVM_CELL));
  *iy1 = (int)fmin(AVM_CELLS - 1, floor((hi_y + AVM_CELL - m->y0) / AVM_CELL));
}

/* How well a cell is supported as an echo's source: its marks, or the most for a confirmed one. */
static int support(const avm_cell* c) { return (c->sonars & AVM_CONFIRMED_BIT) ? 255 : c->hits; }

/* Keeps (x, y) as the cell's echo point, clamped to the cell (and a little past its edge). */
static void set_point(const avm_map* m, avm_cell* c, int ix, int iy, double x, double y) {
  const double cx = m->x0 + (ix + 0.5) * AVM_CELL, cy = m->y0 + (iy + 0.5) * AVM_CELL;
  const double ox = fmax(-125.0, fmin(125.0, (x - cx) / AVM_OFFSET));
  const double oy = fmax(-125.0, fmin(125.0, (y - cy) / AVM_OFFSET));
  c->ox = (int8_t)lround(ox), c->oy = (int8_t)lround(oy);
}

void avm_point(const avm_map* m, int ix, int iy, double* x, double* y) {
  const avm_cell* c = &m->cell[iy][ix];
  *x = m->x0 + (ix + 0.5) * AVM_CELL + c->ox * AVM_OFFSET;
  *y = m->y0 + (iy + 0.5) * AVM_CELL + c->oy * AVM_OFFSET;
}

/* A cell in a cone's view this cycle that the reading did not mark. */
static void miss(const avm_map* m, avm_cell* c) {
  if (c->viewed == m->cycle) return;
  c->viewed = m->cycle;
  if (c->last != m->cycle && c->misses < 255) ++c->misses;
}

void avm_reading(avm_map* m, int how, double sx, double sy, double dir, double cone, double range,
                 double far) {
  const int echo = range >= 0, mark = echo && how != AVM_CLEAR_ONLY;
  const double reach = echo ? range : far;
  const double ux = cos(dir), uy = sin(dir);
  /* A cell is cleared when its centre is well inside the sector (a margin for the cell's size and
   * the sonar's noise), marked when it is on the arc. */
  const double clear_r = reach - (echo ? 0.06 : 0.0);
  /* A trusted sonar's arc is marked only near its axis, where a wall or box side beside the chair
   * is nearest. */
  const double cos_clear = cos(0.5 * cone);
  const double cos_arc = cos(how == AVM_MARK_TRUSTED ? fmin(0.5 * cone, 0.35) : 0.5 * cone);
  const double band = 0.6 * AVM_CELL;
  /* Every cell the reading changes has its centre within the cone and reach + band. */
  int ix0, iy0, ix1, iy1;
  sector_cells(m, sx, sy, ux, uy, cos_clear, reach + band, &ix0, &iy0, &ix1, &iy1);
  /* Explaining away: the echo's source is on the arc every cycle, from wherever the chair is, so
   * its cells gather marks while the wings of the moving arcs sweep over open floor and gather
   * few. Where part of the arc is already well supported, only that part is marked again. */
  int floor_hits = 0;
  if (mark && how != AVM_MARK_TRUSTED) {
    int strongest = 0;
    for (int iy = iy0; iy <= iy1; ++iy) {
      const double dy = m->y0 + (iy + 0.5) * AVM_CELL - sy;
      for (int ix = ix0; ix <= ix1; ++ix) {
        const double dx = m->x0 + (ix + 0.5) * AVM_CELL - sx;
        const double d = sqrt(dx * dx + dy * dy);
        const avm_cell* c = &m->cell[iy][ix];
        if (fabs(d - range) > band || dx * ux + dy * uy < d * cos_arc || !c->hits) continue;
        if (support(c) > strongest) strongest = support(c);
      }
    }
    if (strongest >= AVM_EXPLAIN_HITS) floor_hits = strongest / 2;
  }
  for (int iy = iy0; iy <= iy1; ++iy) {
    const double dy = m->y0 + (iy + 0.5) * AVM_CELL - sy;
    for (int ix = ix0; ix <= ix1; ++ix) {
      const double dx = m->x0 + (ix + 0.5) * AVM_CELL - sx;
      const double d = sqrt(dx * dx + dy * dy);
      const double along = dx * ux + dy * uy; /* d * cos(angle off the axis) */
      avm_cell* c = &m->cell[iy][ix];
      const int on_arc = fabs(d - range) <= band && along >= d * cos_arc;
      if (floor_hits && on_arc && support(c) < floor_hits) {
        miss(m, c); /* explained by the arc's strong part: in view, not marked */
        continue;
      }
      if (d < clear_r && along >= d * cos_clear) {
        c->hits = 0, c->sonars = 0;
        /* Only an echo shows the floor empty for sure; no echo may be one lost. */
        if (echo) c->cleared = m->cycle ? m->cycle : 1;
      } else if (mark && fabs(d - range) <= band && along >= d * cos_arc &&
                 (how == AVM_MARK_TRUSTED || !c->cleared ||
                  (uint16_t)(m->cycle - c->cleared) > AVM_FRESH)) {
        if (c->hits < 255) ++c->hits;
        if (how == AVM_MARK_TRUSTED) c->sonars |= AVM_CONFIRMED_BIT;
        c->last = m->cycle;
        /* On the arc, straight out from the sonar through the cell's centre. */
        c->misses = 0;
        if (d > 1e-6) set_point(m, c, ix, iy, sx + dx * range / d, sy + dy * range / d);
      } else if (echo && c->hits && d <= range + band && along >= d * cos_clear) {
        miss(m, c); /* in view, short of the echo or on its arc, and not marked */
      }
    }
  }
}

void avm_mark(avm_map* m, double x, double y) {
  int ix, iy;
  if (!avm_index(m, x, y, &ix, &iy)) return;
  avm_cell* c = &m->cell[iy][ix];
  if (c->hits < 255) ++c->hits;
  c->sonars |= AVM_CONFIRMED_BIT;
  c->last = m->cycle;
  c->misses = 0;
  set_point(m, c, ix, iy, x, y);
}

void avm_crossing(avm_map* m, double x, double y, int needed) {
  int ix, iy;
  if (!avm_index(m, x, y, &ix, &iy)) return;
  avm_cell* c = &m->cell[iy][ix];
  if (c->hits < 255) ++c->hits;
  unsigned n = c->sonars & 0x7fu;
  if (c->crossed == m->cycle && n) return; /* one a cycle */
  c->crossed = m->cycle;
  if (n < 0x7fu) ++n;
  c->sonars = (uint8_t)((c->sonars & AVM_CONFIRMED_BIT) | n | (n >= (unsigned)needed ? AVM_CONFIRMED_BIT : 0u));
  c->last = m->cycle;
  c->misses = 0;
  set_point(m, c, ix, iy, x, y);
}

int avm_explains(const avm_map* m, double sx, double sy, double dir, double cone, double range,
                 double tol, int max_age) {
  if (range < 0) return 0;
  const double ux = cos(dir), uy = sin(dir);
  const double r = range + tol + AVM_CELL;
  int ix0, iy0, ix1, iy1;
  avm_cells_near(m, sx, sy, r, &ix0, &iy0, &ix1, &iy1);
  const double half = 0.5 * cone;
  for (int iy = iy0; iy <= iy1; ++iy) {
    const double dy = m->y0 + (iy + 0.5) * AVM_CELL - sy;
    for (int ix = ix0; ix <= ix1; ++ix) {
      const double dx = m->x0 + (ix + 0.5) * AVM_CELL - sx;
      const double d = sqrt(dx * dx + dy * dy);
      if (fabs(d - range) > tol || d < AVM_CELL) continue;
      /* Inside the cone, allowing for the cell's half-diagonal. */
      const double off = acos(fmax(-1.0, fmin(1.0, (dx * ux + dy * uy) / d)));
      if (off > half + 0.71 * AVM_CELL / d) continue;
      if (avm_state(m, ix, iy, max_age) == AVM_CONFIRMED) return 1;
    }
  }
  return 0;
}

int avm_seen_empty(const avm_map* m, double x, double y) {
  int ix, iy;
  if (!avm_index(m, x, y, &ix, &iy)) return 0;
  const avm_cell* c = &m->cell[iy][ix];
  return c->cleared && (uint16_t)(m->cycle - c->cleared) <= AVM_FRESH;
}
