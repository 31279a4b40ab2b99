/* SPDX-License-Identifier: MIT */
/* The avoid firmware's geometry: the chair's true rectangle against the obstacle cells near it,
 * kept in buckets so that a pose is tested against the few cells around it; moves along arcs;
 * and the backward arc to take when the planner (avoid_search.h) finds no way from where the
 * chair stands. */
#ifndef IWFW_AVOID_PLAN_H
#define IWFW_AVOID_PLAN_H
#include "avoid_map.h"
#include "avoid_nav.h"

#define AVP_MAX_POINTS 2400 /* obstacle cells near the chair considered at once */
#define AVP_BUCKETS 28      /* buckets a side over the gathered square */
#define AVP_BUCKET 0.25     /* m a bucket */

typedef struct avp_body {
  double front, back, half; /* m from the centre of movement: ahead, behind, to each side */
} avp_body;

typedef struct avp_pose {
  double x, y, dir; /* m, m, rad: odometry frame */
} avp_pose;

/* The obstacles near the chair, gathered once a cycle, sorted into buckets. */
typedef struct avp_points {
  int n;
  double bx0, by0;                                  /* the buckets' corner (m) */
  float x[AVP_MAX_POINTS], y[AVP_MAX_POINTS];       /* by bucket */
  uint16_t start[AVP_BUCKETS * AVP_BUCKETS + 1];    /* bucket b holds [start[b], start[b+1]) */
} avp_points;

typedef struct avp_goal {
  double x, y;
} avp_goal;

/* A straight wall the sonars have traced, from (x0, y0) to (x1, y1) (m). */
typedef struct avp_line {
  double x0, y0, x1, y1;
} avp_line;

/* The obstacles: confirmed cells within `radius` m of the chair's centre, unconfirmed ones
 * within `near` m of its body or `ahead` m straight ahead of it (avm_state with max_age), and
 * points along `lines` within `radius` except where the map has seen the floor empty lately. */
void avp_gather(const avm_map* m, const avp_body* b, avp_pose p, double radius, double near,
                double ahead, int max_age, const avp_line* lines, int n_lines, avp_points* out);
/* m: the distance from the body at `p` to the nearest point (0 inside), at most `cap`. */
double avp_clearance(const avp_body* b, const avp_points* pts, avp_pose p, double cap);
/* Whether the body at `p` keeps `margin` m from every point. */
int avp_free(const avp_body* b, const avp_points* pts, avp_pose p, double margin);
/* The pose after travelling `s` m (negative backwards) on an arc of curvature k (1/m, left
 * positive). */
avp_pose avp_along(avp_pose p, double k, double s);

/* A backward arc: curvature and the length free of obstacles (at most `horizon`). valid = 0 when
 * none is free for 0.1 m. The one chosen leaves the guide point `guide` m ahead cheapest to go
 * on the field `nav` (NULL: as the crow flies to g). */
typedef struct avp_backoff {
  int valid;
  double curvature, free_length;
} avp_backoff;
avp_backoff avp_choose_backward(const avp_body* b, const avp_points* pts, avp_pose p, avp_goal g,
                                const avn_field* nav, double guide, double horizon, double margin);

/* How far the point `guide` m ahead of pose p still has to go to g: along the field, or as the
 * crow flies (and 3 m dearer) where the field has no way. */
double avp_to_go(const avn_field* nav, double guide, avp_goal g, avp_pose p);

#endif
