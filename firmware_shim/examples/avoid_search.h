/* SPDX-License-Identifier: MIT */
/* The avoid firmware's manoeuvre planner: a hybrid A* over (x, y, heading) on the local map. It
 * strings short forward and backward arcs and turns in place, every pose of them tried with the
 * chair's true rectangle (avoid_plan.h), guided by the navigation field (avoid_nav.h), until the
 * chair's guide point is `progress` m further along the field, or the waypoint is reached. This
 * finds what a one-step choice cannot: a wide line into a gap seen late, backing up to line up.
 *
 * Memory: AVS_MAX_NODES nodes, a closed set of twice as many slots and a heap (about 350 KB),
 * static. CPU: bounded by the expansion limit; it runs when the path ends, is blocked or is old. */
#ifndef IWFW_AVOID_SEARCH_H
#define IWFW_AVOID_SEARCH_H
#include "avoid_plan.h"

#define AVS_MAX_NODES 32768
#define AVS_MAX_PATH 64

/* One step of a plan: drive on the arc of `curvature` for `length` m (direction +1 forwards, -1
 * backwards), or turn in place by `turn` rad (direction 0); `to` is the pose it should end at. */
typedef struct avs_step {
  int direction;
  double curvature, length, turn;
  avp_pose to;
} avs_step;

typedef struct avs_plan {
  int n;
  avs_step step[AVS_MAX_PATH];
  int reaches_goal;   /* the last step ends at the waypoint */
  int expanded;       /* states the search took */
} avs_plan;

typedef struct avs_settings {
  double margin;      /* m kept from every obstacle */
  double guide;       /* m ahead of the centre of movement: the point the field is read at */
  double progress;    /* m along the field that a plan must gain */
  double reach;       /* m: the waypoint counts as reached within it */
  int max_expansions;
} avs_settings;

/* 1 and the plan when one is found, 0 when none within the limits. */
int avs_search(const avp_body* b, const avp_points* pts, const avn_field* nav, avp_pose start,
               avp_goal goal, const avs_settings* s, avs_plan* out);

#endif
