/* SPDX-License-Identifier: MIT */
/* The avoid firmware's way to the waypoint over its local map: the cost to go from every cell
 * (Dijkstra, 8 neighbours), around the confirmed obstacles grown by the chair's half width and a
 * margin, cells near them dearer, and from the map's edge on as the crow flies (what lies beyond
 * is unknown, so taken as open). The motion choice (avoid_plan.h) asks it how much nearer an arc
 * brings the chair's front, which sees a box coming metres before the arcs reach it.
 *
 * Memory: a cost, a step factor and two bucket links a cell of the map (about 420 KB), static.
 * CPU: about 0.3 ms here (Dijkstra in buckets, linear in the cells); it is recomputed every few
 * cycles. */
#ifndef IWFW_AVOID_NAV_H
#define IWFW_AVOID_NAV_H
#include "avoid_map.h"

#define AVN_BLOCKED 1e9f

#define AVN_SIDE (AVM_CELLS + 2) /* the map's cells and a ring of blocked ones round them */

typedef struct avn_field {
  double x0, y0;                    /* the map's corner when it was computed */
  float cost[AVN_SIDE][AVN_SIDE];   /* m to go; AVN_BLOCKED where the chair cannot be and on the
                                       ring: map cell (ix, iy) is cost[iy + 1][ix + 1] */
} avn_field;

/* Recomputes the field for the goal (gx, gy) over the map's confirmed cells grown by `grow` m;
 * crossing a cell within `grow + soft` of one costs up to `penalty` times more. */
void avn_compute(avn_field* f, const avm_map* m, double gx, double gy, double grow, double soft,
                 double penalty, int max_age);
/* What a step into map cell (ix, iy) cost per m in the last avn_compute: 1 + its penalty, or 0
 * where the grown obstacles (or the ring) block it. For tests of the field. */
float avn_step_factor(int ix, int iy);
/* The cost to go at (x, y): its cell's (AVN_BLOCKED in a blocked or unreachable cell), the crow's
 * flight to the goal (gx, gy) outside the map. */
double avn_cost(const avn_field* f, double gx, double gy, double x, double y);

#endif
