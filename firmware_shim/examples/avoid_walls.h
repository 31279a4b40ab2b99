/* SPDX-License-Identifier: MIT */
/* The avoid firmware's side walls: the straight lines its sideways sonars have been tracing on
 * each side (odometry frame). A forward sonar in a corridor reads the wall where its cone's edge
 * meets it, a metre or more ahead; that echo is explained by the wall and must not be mistaken
 * for something across the way. A line is fitted (principal axis) to the recent echoes on a side
 * and trusted while they lie along it. */
#ifndef IWFW_AVOID_WALLS_H
#define IWFW_AVOID_WALLS_H

#define AVW_POINTS 96 /* echoes kept a side */

typedef struct avw_side {
  int n, next;                       /* points held, where the next goes */
  double x[AVW_POINTS], y[AVW_POINTS];
  int valid;                         /* the fit below holds */
  int long_line;                     /* and its echoes span more than a box's side */
  double cx, cy, ux, uy;             /* a point on the line and its unit direction */
} avw_side;

typedef struct avw_walls {
  avw_side side[2]; /* 0 left of the chair, 1 right */
} avw_walls;

void avw_reset(avw_walls* w);
/* An echo of a sideways sonar at (x, y), on side 0 (left) or 1 (right). */
void avw_add(avw_walls* w, int side, double x, double y);
/* Refits both sides with the echoes within `radius` of the chair at (x, y). */
void avw_fit(avw_walls* w, double x, double y, double radius);
/* Side `side`'s line as a segment `reach` m either side of the point on it nearest (x, y): 1 when
 * that side has a long line (a wall, not a box's side), else 0. */
int avw_segment(const avw_walls* w, int side, double x, double y, double reach, double* x0,
                double* y0, double* x1, double* y1);
/* Whether the side whose line passes nearest (x, y) has a long line (a wall, not a box). */
int avw_long(const avw_walls* w, double x, double y);
/* The distance of (x, y) from side `side`'s line, or -1 when that side has none. */
double avw_offset(const avw_walls* w, int side, double x, double y);
/* Whether the arc of a reading (sonar at (sx, sy), axis `dir`, aperture `cone`, range r) reaches a
 * trusted wall line within `tol` m: the echo is then the wall's, and (*wx, *wy) is where on the
 * wall it came from. */
int avw_explains(const avw_walls* w, double sx, double sy, double dir, double cone, double r,
                 double tol, double* wx, double* wy);

#endif
