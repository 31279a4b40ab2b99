/* SPDX-License-Identifier: MIT */
/* Waypoint following with reactive obstacle avoidance, from what a real chair has: wheel encoder
 * odometry and its proximity sensors (no GPS, no map). Behaviours in the spirit of the seed's
 * subsumption controller, each overriding the one below it:
 *   1. goal seeking: steer towards the current waypoint (odometry pose);
 *   2. side keeping: steer away from a near side; between two near sides, keep to the middle;
 *   3. avoidance: something ahead slows the chair and turns it towards the freer side;
 *   4. stop: something very close ahead: turn in place towards the freer side.
 * Sensor layout: the seed's prototype (Fig 5.12): channels 0/1 ahead (left/right), 2/4 left,
 * 3/5 right, 6/7 behind. Sonars in mm (no echo reads as far).
 *
 * Parameters: x0 y0 dir0 (start pose, m and rad), wheel_radius, ticks_per_rev, track (m): the
 * chair's configuration; waypoints, wpK_x, wpK_y (m); speed (fraction of full power, default
 * 0.6); reach (m, default 0.4: a waypoint counts as reached within it). */
#include <math.h>

#include "examples.h"
#include "iwhal/hal.h"

#define MAX_WAYPOINTS 32
#define FAR_M 9.0

static double sonar_m(int ch) {
  if (ch >= iwh_proximity_channels()) return FAR_M;
  iwh_proximity p = iwh_proximity_read(ch);
  if (p.status != IWH_PROX_OK || iwh_proximity_kind(ch) != IWH_PROX_SONAR_MM) return FAR_M;
  return p.value * 0.001;
}

static double wrap(double a) {
  while (a > IWFW_PI) a -= 2 * IWFW_PI;
  while (a <= -IWFW_PI) a += 2 * IWFW_PI;
  return a;
}

static double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }
static double min2(double a, double b) { return a < b ? a : b; }

void iwfw_avoid_main(void) {
  double x = iwh_param("x0", 0), y = iwh_param("y0", 0), th = iwh_param("dir0", 0);
  const double per_tick =
      2 * IWFW_PI * iwh_param("wheel_radius", 0.17f) / iwh_param("ticks_per_rev", 1024);
  const double track = iwh_param("track", 0.66f);
  const double speed = iwh_param("speed", 0.6f);
  const double reach = iwh_param("reach", 0.4f);
  int n = (int)iwh_param("waypoints", 0);
  double wx[MAX_WAYPOINTS], wy[MAX_WAYPOINTS];
  if (n > MAX_WAYPOINTS) n = MAX_WAYPOINTS;
  for (int k = 0; k < n; ++k) {
    char nx[16] = "wp", ny[16] = "wp";
    int len = 2, v = k;
    char digits[8];
    int nd = 0;
    do {
      digits[nd++] = (char)('0' + v % 10);
      v /= 10;
    } while (v);
    while (nd) nx[len] = ny[len] = digits[--nd], ++len;
    nx[len] = ny[len] = '_';
    nx[len + 1] = 'x', ny[len + 1] = 'y';
    nx[len + 2] = ny[len + 2] = '\0';
    wx[k] = iwh_param(nx, (float)x);
    wy[k] = iwh_param(ny, (float)y);
  }
  int32_t last_l = iwh_encoder(0), last_r = iwh_encoder(1);
  int next = 0;
  double freer = 0; /* the side judged freer: +1 left, -1 right */
  iwh_log("avoid: %d waypoint(s)", n);
  for (;;) {
    /* Odometry from the encoders (midpoint heading). */
    const int32_t el = iwh_encoder(0), er = iwh_encoder(1);
    const double dl = (el - last_l) * per_tick, dr = (er - last_r) * per_tick;
    last_l = el, last_r = er;
    const double ds = 0.5 * (dl + dr), dth = (dr - dl) / track;
    x += ds * cos(th + 0.5 * dth);
    y += ds * sin(th + 0.5 * dth);
    th = wrap(th + dth);

    if (next < n && hypot(wx[next] - x, wy[next] - y) < reach) {
      iwh_log("avoid: waypoint %d reached at (%.2f, %.2f) by odometry", next, x, y);
      ++next;
    }
    if (next >= n) { /* done: hold still */
      iwh_motors(0, 0);
      iwh_wait_cycle();
      continue;
    }
    /* 1. goal seeking */
    const double err = wrap(atan2(wy[next] - y, wx[next] - x) - th);
    double v = speed * clamp(1.0 - fabs(err) / 1.2, 0.15, 1.0);
    double w = clamp(0.6 * err, -0.35, 0.35);

    const double fl = sonar_m(0), fr = sonar_m(1), front = min2(fl, fr);
    const double left = min2(sonar_m(2), sonar_m(4)), right = min2(sonar_m(3), sonar_m(5));
    /* 2. side keeping */
    const double side = 0.45;
    if (left < side && right < side) w = clamp(1.5 * (left - right), -0.3, 0.3);
    else if (left < side) w = min2(w, -0.8 * (side - left));
    else if (right < side) w = -min2(-w, -0.8 * (side - right));
    /* 3. avoidance and 4. stop */
    const double slow = 1.4, stop = 0.35;
    /* The freer side changes only when the other side is clearly freer: near an obstacle the two
     * often score alike, and a choice that flips every cycle turns the chair back and forth in
     * place (with noise-free sensors, forever). */
    const double score = (left + fl) - (right + fr);
    if (score > 0.1) freer = 1.0;
    else if (score < -0.1) freer = -1.0;
    else if (freer == 0) freer = score >= 0 ? 1.0 : -1.0;
    if (front < slow) {
      const double urgency = clamp((slow - front) / (slow - stop), 0.0, 1.0);
      v *= 1.0 - 0.7 * urgency;
      w = clamp(w + freer * 0.35 * urgency, -0.4, 0.4);
      if (front < stop) {
        v = 0;
        w = freer * 0.3;
      }
    }
    iwh_motors((float)clamp(v - w, -1, 1), (float)clamp(v + w, -1, 1));
    iwh_wait_cycle();
  }
}
