/* SPDX-License-Identifier: MIT */
#include "avoid_plan.h"

#include <math.h>

#include "examples.h"

static int bucket_of(const avp_points* pts, double x, double y) {
  const int bx = (int)floor((x - pts->bx0) / AVP_BUCKET), by = (int)floor((y - pts->by0) / AVP_BUCKET);
  if (bx < 0 || by < 0 || bx >= AVP_BUCKETS || by >= AVP_BUCKETS) return -1;
  return by * AVP_BUCKETS + bx;
}

void avp_gather(const avm_map* m, const avp_body* b, avp_pose p, double radius, double near,
                double ahead_len, int max_age, const avp_line* lines, int n_lines,
                avp_points* out) {
  static float tx[AVP_MAX_POINTS], ty[AVP_MAX_POINTS];
  static int16_t tb[AVP_MAX_POINTS];
  int n = 0;
  out->bx0 = p.x - 0.5 * AVP_BUCKETS * AVP_BUCKET;
  out->by0 = p.y - 0.5 * AVP_BUCKETS * AVP_BUCKET;
  if (radius > 0.5 * AVP_BUCKETS * AVP_BUCKET) radius = 0.5 * AVP_BUCKETS * AVP_BUCKET;
  int ix0, iy0, ix1, iy1;
  avm_cells_near(m, p.x, p.y, radius, &ix0, &iy0, &ix1, &iy1);
  const double r2 = radius * radius;
  const double c = cos(p.dir), s = sin(p.dir);
  for (int iy = iy0; iy <= iy1 && n < AVP_MAX_POINTS; ++iy)
    for (int ix = ix0; ix <= ix1 && n < AVP_MAX_POINTS; ++ix) {
      const int st = avm_state(m, ix, iy, max_age);
      if (st == AVM_FREE) continue;
      double px, py;
      avm_point(m, ix, iy, &px, &py);
      const double dx = px - p.x, dy = py - p.y;
      if (dx * dx + dy * dy > r2) continue;
      if (st == AVM_UNCONFIRMED) {
        const double a = dx * c + dy * s, l = -dx * s + dy * c;
        const double oa = a > b->front ? a - b->front : (a < -b->back ? -b->back - a : 0.0);
        const double ol = fabs(l) > b->half ? fabs(l) - b->half : 0.0;
        /* Near the body, or straight ahead of it within `ahead_len`: what the chair would drive
         * into is taken as real until a reading shows it is not. */
        const int ahead = a > b->front && a < b->front + ahead_len && fabs(l) <= b->half + 0.05;
        if (oa * oa + ol * ol > near * near && !ahead) continue;
      }
      const int k = bucket_of(out, px, py);
      if (k < 0) continue;
      tx[n] = (float)px, ty[n] = (float)py, tb[n] = (int16_t)k;
      ++n;
    }
  /* The traced walls, every cell's width along them, except where the floor has been seen
   * empty lately (an opening in the wall). */
  for (int k = 0; k < n_lines; ++k) {
    const avp_line* ln = &lines[k];
    const double len = hypot(ln->x1 - ln->x0, ln->y1 - ln->y0);
    const int steps = (int)fmin(400.0, ceil(len / AVM_CELL));
    for (int i = 0; i <= steps && n < AVP_MAX_POINTS; ++i) {
      const double f = steps ? (double)i / steps : 0.0;
      const double px = ln->x0 + f * (ln->x1 - ln->x0), py = ln->y0 + f * (ln->y1 - ln->y0);
      if ((px - p.x) * (px - p.x) + (py - p.y) * (py - p.y) > radius * radius) continue;
      if (avm_seen_empty(m, px, py)) continue;
      const int bk = bucket_of(out, px, py);
      if (bk < 0) continue;
      tx[n] = (float)px, ty[n] = (float)py, tb[n] = (int16_t)bk;
      ++n;
    }
  }
  /* A counting sort into the buckets. */
  for (int k = 0; k <= AVP_BUCKETS * AVP_BUCKETS; ++k) out->start[k] = 0;
  for (int i = 0; i < n; ++i) ++out->start[tb[i] + 1];
  for (int k = 0; k < AVP_BUCKETS * AVP_BUCKETS; ++k) out->start[k + 1] += out->start[k];
  static uint16_t fill[AVP_BUCKETS * AVP_BUCKETS];
  for (int k = 0; k < AVP_BUCKETS * AVP_BUCKETS; ++k) fill[k] = out->start[k];
  for (int i = 0; i < n; ++i) {
    const int at = fill[tb[i]]++;
    out->x[at] = tx[i], out->y[at] = ty[i];
  }
  out->n = n;
}

/* The smallest squared distance from the body at p to a point in the buckets its box (grown by
 * `reach`) touches, stopping early below `stop2`. */
static double nearest2(const avp_body* b, const avp_points* pts, avp_pose p, double reach,
                       double stop2) {
  const double c = cos(p.dir), s = sin(p.dir);
  /* The box around the rectangle. */
  const double ex = fabs(c) * 0.5 * (b->front + b->back) + fabs(s) * b->half + reach;
  const double ey = fabs(s) * 0.5 * (b->front + b->back) + fabs(c) * b->half + reach;
  const double mid = 0.5 * (b->front - b->back);
  const double cx = p.x + c * mid, cy = p.y + s * mid;
  int bx0 = (int)floor((cx - ex - pts->bx0) / AVP_BUCKET), bx1 = (int)floor((cx + ex - pts->bx0) / AVP_BUCKET);
  int by0 = (int)floor((cy - ey - pts->by0) / AVP_BUCKET), by1 = (int)floor((cy + ey - pts->by0) / AVP_BUCKET);
  if (bx0 < 0) bx0 = 0;
  if (by0 < 0) by0 = 0;
  if (bx1 >= AVP_BUCKETS) bx1 = AVP_BUCKETS - 1;
  if (by1 >= AVP_BUCKETS) by1 = AVP_BUCKETS - 1;
  double best2 = reach * reach;
  for (int by = by0; by <= by1; ++by)
    for (int bx = bx0; bx <= bx1; ++bx) {
      const int k = by * AVP_BUCKETS + bx;
      for (int i = pts->start[k]; i < pts->start[k + 1]; ++i) {
        const double dx = pts->x[i] - p.x, dy = pts->y[i] - p.y;
        const double a = dx * c + dy * s, l = -dx * s + dy * c; /* robot frame: ahead, left */
        const double oa = a > b->front ? a - b->front : (a < -b->back ? -b->back - a : 0.0);
        const double ol = fabs(l) > b->half ? fabs(l) - b->half : 0.0;
        const double d2 = oa * oa + ol * ol;
        if (d2 < best2) {
          best2 = d2;
          if (d2 < stop2) return d2;
        }
      }
    }
  return best2;
}

double avp_clearance(const avp_body* b, const avp_points* pts, avp_pose p, double cap) {
  return sqrt(nearest2(b, pts, p, cap, 0.0));
}

int avp_free(const avp_body* b, const avp_points* pts, avp_pose p, double margin) {
  return nearest2(b, pts, p, margin, margin * margin) >= margin * margin;
}

avp_pose avp_along(avp_pose p, double k, double s) {
  avp_pose q;
  if (fabs(k) < 1e-9) {
    q.x = p.x + s * cos(p.dir), q.y = p.y + s * sin(p.dir), q.dir = p.dir;
  } else {
    const double dth = k * s;
    q.x = p.x + (sin(p.dir + dth) - sin(p.dir)) / k;
    q.y = p.y - (cos(p.dir + dth) - cos(p.dir)) / k;
    q.dir = iwfw_wrap(p.dir + dth);
  }
  return q;
}

double avp_to_go(const avn_field* nav, double guide, avp_goal g, avp_pose p) {
  const double x = p.x + guide * cos(p.dir), y = p.y + guide * sin(p.dir);
  const double crow = hypot(g.x - x, g.y - y);
  if (!nav) return crow;
  const double v = avn_cost(nav, g.x, g.y, x, y);
  return v >= AVN_BLOCKED ? crow + 3.0 : v;
}

avp_backoff avp_choose_backward(const avp_body* b, const avp_points* pts, avp_pose p, avp_goal g,
                                const avn_field* nav, double guide, double horizon, double margin) {
  static const double ks[] = {-1.2, -0.5, 0.0, 0.5, 1.2};
  avp_backoff best = {0, 0, 0};
  double best_score = -1e9;
  const double room0 = avp_clearance(b, pts, p, margin);
  if (room0 < margin) margin = fmax(0.0, room0 - 0.005); /* get out, never nearer */
  for (unsigned i = 0; i < sizeof ks / sizeof ks[0]; ++i) {
    double free_len = 0, room = 1e9;
    avp_pose end = p;
    for (double s = 0.05; s <= horizon + 1e-9; s += 0.05) {
      const avp_pose q = avp_along(p, ks[i], -s);
      const double c = avp_clearance(b, pts, q, 0.4);
      if (c < margin) break;
      free_len = s, end = q;
      if (c < room) room = c;
    }
    if (free_len < 0.1) continue;
    /* Room to go on from where it ends, and a way on that is not dearer. */
    const double score = fmin(room, 0.4) + 0.3 * free_len - 0.2 * avp_to_go(nav, guide, g, end);
    if (score > best_score) best_score = score, best.valid = 1, best.curvature = ks[i],
                            best.free_length = free_len;
  }
  return best;
}
