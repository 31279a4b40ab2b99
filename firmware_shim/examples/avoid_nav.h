/* SPDX-License-Identifier: MIT */
/* The avoid firmware's way to the waypoint over its local map: the cost to go from every cell
 * (Dijkstra, 8 neighbours), around the confirmed obstacles grown by the chair's half width and a
 * margin, cells near them dearer, and from the map's edge on as the crow flies (what lies beyond
 * is unknown, so taken as open). The motion choice (avoid_plan.h) asks it how much nearer an arc
 * brings the chair's front, which sees a box coming metres before the arcs reach it.
 *
 * Memory: a cost, a penalty and a heap slot a cell of the map, and the heap (about 400 KB),
 * static. CPU: a few hundred microseconds here; it is recomputed every few cycles. */
#ifndef IWFW_AVOID_NAV_H
#define IWFW_AVOID_NAV_H
#include "avoid_map.h"

#define AVN_BLOCKED 1e9f

typedef struct avn_field {
  double x0, y0;                      /* the map's corner when it was computed */
  float cost[AVM_CELLS][AVM_CELLS];   /* m to go; AVN_BLOCKED where the chair cannot be */
} avn_field;

/* Recomputes the field for the goal (gx, gy) over the map's confirmed cells grown by `grow` m;
 * crossing a cell within `grow + soft` of one costs up to `penalty` times more. */
void avn_compute(avn_field* f, const avm_map* m, double gx, double gy, double grow, double soft,
                 double penalty, int max_age);
/* The cost to go at (x, y), interpolated; AVN_BLOCKED in or off the map's blocked cells, the crow's
 * flight outside the map. */
double avn_cost(const avn_field* f, double gx, double gy, double x, double y);

#endif
