/* SPDX-License-Identifier: MIT */
/* A firmware from outside iwsim's tree: follows a route of waypoints by wheel odometry and stops
 * for anything closer than `stop_m` ahead. It sees only the HAL (iwhal/hal.h), as on the chair.
 *
 * Parameters: x0 y0 dir0, wheel_radius, ticks_per_rev, track (the chair's configuration, given by
 * the scenario); waypoints, wpK_x, wpK_y (m); speed (fraction of full power, default 0.5);
 * stop_m (default 0.25). */
#include <math.h>
#include <stdio.h>

#include "iwhal/firmware.h"
#include "iwhal/hal.h"

#define ROUTE_PI 3.14159265358979323846
#define ROUTE_MAX 16

static double wrap(double a) {
  while (a > ROUTE_PI) a -= 2 * ROUTE_PI;
  while (a <= -ROUTE_PI) a += 2 * ROUTE_PI;
  return a;
}

static double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

static double ahead_m(void) {
  double best = 9.0;
  for (int ch = 0; ch < iwh_proximity_channels() && ch < 2; ++ch) {
    const iwh_proximity p = iwh_proximity_read(ch);
    if (p.status == IWH_PROX_OK && iwh_proximity_kind(ch) == IWH_PROX_SONAR_MM && p.value * 0.001 < best)
      best = p.value * 0.001;
  }
  return best;
}

void route_main(void) {
  double x = iwh_param("x0", 0), y = iwh_param("y0", 0), th = iwh_param("dir0", 0);
  const double per_tick = 2 * ROUTE_PI * iwh_param("wheel_radius", 0.17f) / iwh_param("ticks_per_rev", 1024);
  const double track = iwh_param("track", 0.66f), speed = iwh_param("speed", 0.5f);
  const double stop_m = iwh_param("stop_m", 0.25f);
  int n = (int)iwh_param("waypoints", 0);
  double wx[ROUTE_MAX], wy[ROUTE_MAX];
  if (n > ROUTE_MAX) n = ROUTE_MAX;
  for (int k = 0; k < n; ++k) {
    char name[16];
    snprintf(name, sizeof name, "wp%d_x", k);
    wx[k] = iwh_param(name, (float)x);
    snprintf(name, sizeof name, "wp%d_y", k);
    wy[k] = iwh_param(name, (float)y);
  }
  int32_t last_l = iwh_encoder(0), last_r = iwh_encoder(1);
  int next = 0, stopped = 0;
  for (;;) {
    const int32_t el = iwh_encoder(0), er = iwh_encoder(1);
    const double dl = (el - last_l) * per_tick, dr = (er - last_r) * per_tick;
    last_l = el, last_r = er;
    const double ds = 0.5 * (dl + dr), dth = (dr - dl) / track;
    x += ds * cos(th + 0.5 * dth);
    y += ds * sin(th + 0.5 * dth);
    th = wrap(th + dth);
    if (next < n && hypot(wx[next] - x, wy[next] - y) < 0.2) {
      iwh_log("route: waypoint %d at (%.2f, %.2f)", next, x, y);
      ++next;
    }
    double v = 0, w = 0;
    if (next < n) {
      const double err = wrap(atan2(wy[next] - y, wx[next] - x) - th);
      v = speed * clamp(1.0 - fabs(err) / 0.8, 0.0, 1.0);
      w = clamp(0.8 * err, -0.3, 0.3);
    }
    if (ahead_m() < stop_m) {
      if (!stopped) iwh_log("route: something %.2f m ahead: stopped", ahead_m());
      stopped = 1;
      v = 0;
    } else {
      stopped = 0;
    }
    iwh_motors((float)clamp(v - w, -1, 1), (float)clamp(v + w, -1, 1));
    iwh_wait_cycle();
  }
}

IWH_FIRMWARE("route", route_main);
