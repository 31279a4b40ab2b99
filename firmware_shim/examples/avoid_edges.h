/* SPDX-License-Identifier: MIT */
/* The avoid firmware's edge echoes: a sonar's last readings and where it took them. An echo that
 * keeps its range while the sonar comes nearer along its axis cannot be ahead of it (what is
 * ahead comes nearer too): it is beside, on a surface parallel to the way met by one edge of the
 * wide cone (a wall, a box's side). Its arc across the way says nothing of the way.
 *
 * Memory: AVE_HISTORY readings of 16 bytes a sonar. */
#ifndef IWFW_AVOID_EDGES_H
#define IWFW_AVOID_EDGES_H

#define AVE_HISTORY 16

typedef struct ave_track {
  int n, next; /* readings held, where the next goes */
  float x[AVE_HISTORY], y[AVE_HISTORY], dir[AVE_HISTORY]; /* the sonar: odometry frame, m, rad */
  float range[AVE_HISTORY];                               /* m, or < 0: no echo */
} ave_track;

void ave_reset(ave_track* t);
/* This cycle's reading of the sonar at (x, y) looking along `dir`: `range` m, < 0 for none. */
void ave_add(ave_track* t, double x, double y, double dir, double range);
/* Whether the readings end in a run over which the sonar came `travel` m or more nearer along its
 * axis, turning less than 0.05 rad, with an echo every time and all of them within `tol` m. */
int ave_steady(const ave_track* t, double travel, double tol);

#endif
