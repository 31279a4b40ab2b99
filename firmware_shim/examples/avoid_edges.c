/* SPDX-License-Identifier: MIT */
#include "avoid_edges.h"

#include <math.h>

#include "examples.h"

void ave_reset(ave_track* t) { t->n = 0, t->next = 0; }

void ave_add(ave_track* t, double x, double y, double dir, double range) {
  t->x[t->next] = (float)x, t->y[t->next] = (float)y, t->dir[t->next] = (float)dir;
  t->range[t->next] = (float)range;
  t->next = (t->next + 1) % AVE_HISTORY;
  if (t->n < AVE_HISTORY) ++t->n;
}

int ave_steady(const ave_track* t, double travel, double tol) {
  if (t->n < 2) return 0;
  const int last = (t->next + AVE_HISTORY - 1) % AVE_HISTORY;
  if (t->range[last] < 0) return 0;
  const double ux = cos(t->dir[last]), uy = sin(t->dir[last]);
  double lo = t->range[last], hi = lo;
  for (int k = 1; k < t->n; ++k) {
    const int i = (last + AVE_HISTORY - k) % AVE_HISTORY;
    if (t->range[i] < 0 || fabs(iwfw_wrap(t->dir[i] - t->dir[last])) > 0.05) return 0;
    lo = fmin(lo, t->range[i]), hi = fmax(hi, t->range[i]);
    if (hi - lo > tol) return 0;
    const double along = (t->x[last] - t->x[i]) * ux + (t->y[last] - t->y[i]) * uy;
    if (along >= travel) return 1;
  }
  return 0;
}
