/* SPDX-License-Identifier: MIT */
#include "avoid_walls.h"

#include <math.h>
#include <string.h>

void avw_reset(avw_walls* w) { memset(w, 0, sizeof *w); }

void avw_add(avw_walls* w, int side, double x, double y) {
  avw_side* s = &w->side[side];
  s->x[s->next] = x, s->y[s->next] = y;
  s->next = (s->next + 1) % AVW_POINTS;
  if (s->n < AVW_POINTS) ++s->n;
}

static void fit_side(avw_side* s, double x, double y, double radius) {
  double sx = 0, sy = 0;
  int m = 0;
  for (int i = 0; i < s->n; ++i)
    if (hypot(s->x[i] - x, s->y[i] - y) <= radius) sx += s->x[i], sy += s->y[i], ++m;
  s->valid = 0, s->long_line = 0;
  if (m < 8) return;
  const double cx = sx / m, cy = sy / m;
  double xx = 0, xy = 0, yy = 0;
  for (int i = 0; i < s->n; ++i)
    if (hypot(s->x[i] - x, s->y[i] - y) <= radius) {
      const double dx = s->x[i] - cx, dy = s->y[i] - cy;
      xx += dx * dx, xy += dx * dy, yy += dy * dy;
    }
  /* The principal axis of the scatter; its spread across is the residual. */
  const double a = 0.5 * atan2(2 * xy, xx - yy);
  const double ux = cos(a), uy = sin(a);
  double along2 = 0, across2 = 0;
  for (int i = 0; i < s->n; ++i)
    if (hypot(s->x[i] - x, s->y[i] - y) <= radius) {
      const double dx = s->x[i] - cx, dy = s->y[i] - cy;
      const double t = dx * ux + dy * uy, q = -dx * uy + dy * ux;
      along2 += t * t, across2 += q * q;
    }
  /* Long enough (0.2 m standard deviation along) and straight (2.5 cm across). */
  if (along2 / m < 0.04 || across2 / m > 0.025 * 0.025) return;
  s->valid = 1;
  s->long_line = along2 / m >= 0.3 * 0.3; /* uniform over 1.04 m or more */
  s->cx = cx, s->cy = cy, s->ux = ux, s->uy = uy;
}

void avw_fit(avw_walls* w, double x, double y, double radius) {
  fit_side(&w->side[0], x, y, radius);
  fit_side(&w->side[1], x, y, radius);
}

double avw_offset(const avw_walls* w, int side, double x, double y) {
  const avw_side* s = &w->side[side];
  if (!s->valid) return -1;
  return fabs(-(x - s->cx) * s->uy + (y - s->cy) * s->ux);
}

int avw_long(const avw_walls* w, double x, double y) {
  const double d0 = avw_offset(w, 0, x, y), d1 = avw_offset(w, 1, x, y);
  if (d0 < 0 && d1 < 0) return 0;
  const int side = d1 < 0 || (d0 >= 0 && d0 <= d1) ? 0 : 1;
  return w->side[side].long_line;
}

int avw_explains(const avw_walls* w, double sx, double sy, double dir, double cone, double r,
                 double tol, double* wx, double* wy) {
  for (int k = 0; k < 2; ++k) {
    const avw_side* s = &w->side[k];
    if (!s->valid) continue;
    /* Signed distance across the line (its normal pointing away from the sonar). */
    double nx = -s->uy, ny = s->ux;
    const double d0 = (sx - s->cx) * nx + (sy - s->cy) * ny;
    if (d0 > 0) nx = -nx, ny = -ny;
    const double dist = fabs(d0); /* the sonar's distance to the line */
    /* The arc reaches the line when some direction within the cone meets it within r + tol:
     * the farthest-reaching direction is the one nearest the normal. */
    const double normal = atan2(ny, nx);
    double off = dir - normal;
    while (off > 3.14159265358979323846) off -= 2 * 3.14159265358979323846;
    while (off <= -3.14159265358979323846) off += 2 * 3.14159265358979323846;
    const double half = 0.5 * cone;
    double nearest = fabs(off) <= half ? 0.0 : fabs(off) - half; /* angle off the normal */
    if (nearest >= 1.5) continue; /* the cone looks along or away from this wall */
    const double reach = dist / cos(nearest);
    if (reach <= r + tol) {
      const double a = fabs(off) <= half ? normal : (off > 0 ? dir - half : dir + half);
      *wx = sx + reach * cos(a), *wy = sy + reach * sin(a);
      return 1;
    }
  }
  return 0;
}

int avw_segment(const avw_walls* w, int side, double x, double y, double reach, double* x0,
                double* y0, double* x1, double* y1) {
  const avw_side* s = &w->side[side];
  if (!s->valid || !s->long_line) return 0;
  const double t = (x - s->cx) * s->ux + (y - s->cy) * s->uy;
  const double px = s->cx + t * s->ux, py = s->cy + t * s->uy;
  *x0 = px - reach * s->ux, *y0 = py - reach * s->uy;
  *x1 = px + reach * s->ux, *y1 = py + reach * s->uy;
  return 1;
}
