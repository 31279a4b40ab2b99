/* SPDX-License-Identifier: MIT */
/* Waypoint following around obstacles, from what a real chair has: wheel encoder odometry and its
 * sonars (no GPS, no map given). Each cycle it
 *   1. integrates odometry (midpoint heading);
 *   2. adds every sonar reading to a small local map (avoid_map.h: the sector nearer than the echo
 *      is cleared, the arc at the echo marked; echoes the side walls explain, avoid_walls.h, and
 *      edge echoes, avoid_edges.h, that keep their range while the sonar comes nearer, mark
 *      nothing);
 *   3. keeps a way to the waypoint over the map (avoid_nav.h) and a manoeuvre along it, a few
 *      metres of short arcs forwards and backwards found by a search with the chair's true
 *      rectangle (avoid_search.h), which it drives step by step and plans again when it ends, is
 *      blocked by what the sonars show, strays, or would take the chair on nearer than `guard`
 *      m to anything. Unconfirmed echoes count only near the chair and `ahead` m straight ahead
 *      of it; when that finds no manoeuvre, it plans again with them counted only `ahead_near` m
 *      ahead (a gap beside a box cannot be seen empty until the chair is in it: the wide cones
 *      read the box's corner across it);
 *   4. when no manoeuvre is found, backs off along the backward arc that leaves the best way on,
 *      then plans again;
 *   5. when it has come no nearer the waypoint for `give_up` s or backed off more than
 *      `max_backs` times since it last did, or the run's time is nearly out, stops, says so in
 *      its log and holds still (it never drives into what it has seen).
 *
 * Parameters (the scenario gives the chair's configuration, see maps/scenarios/README.md): x0 y0
 * dir0 (start pose), wheel_radius, ticks_per_rev, track, length, com, sensors and sK_x sK_y sK_dir
 * sK_cone (the sonar layout; without them the seed's prototype of Fig 5.12); waypoints, wpK_x,
 * wpK_y; time_limit (s); speed (fraction of full power, default 0.6); reach (m, default 0.4: a
 * waypoint counts as reached within it); margin (m, default 0.03: the least room it keeps);
 * guard (m, default 0.02, as in 3.); ahead (m, default 0.4) and ahead_near (m, default 0.3), as
 * in 3.; creep (fraction of speed for a plan found with ahead_near, default 1) and slow_floor
 * (the least fraction of speed kept when the room is under 0.25 m, default 1): at 1 neither
 * slows it, which passes most courses (firmware_shim/README.md); field_margin (m, default
 * -0.08: the field's obstacles are grown by the half width plus this, less than the chair
 * needs, so that the field only guides and the rectangle judges); wall_reach (m, default 2: how
 * much of a traced side wall, either side of the chair, is an obstacle); cross_step (m or rad,
 * default 0.1: how far apart the places a crossing is counted from must be); edge_travel (m,
 * default 0.08; 0: no edge echoes), edge_tol (m, default 0.04) and edge_reach (m, default 0.8):
 * an echo within edge_reach that stays within edge_tol while the sonar comes edge_travel nearer is
 * an edge echo; give_up (s, default 60); max_backs (default 20); debug (1: every cycle's state in
 * the log; 2: also the traced wall lines and the obstacle points the planner saw each time it
 * planned).
 *
 * Memory, all static, about 2.61 MB (`size` of the objects): the map (360 KB), the field (105 KB
 * and 345 KB of working arrays), the planner (1.7 MB), the cycle's obstacle points (45 KB), the
 * sonars' edge tracks (4 KB). CPU: see firmware_shim/README.md. */
#include <math.h>
#include <stdio.h>

#include "avoid_edges.h"
#include "avoid_map.h"
#include "avoid_nav.h"
#include "avoid_plan.h"
#include "avoid_search.h"
#include "avoid_walls.h"
#include "examples.h"
#include "iwhal/hal.h"

#define MAX_WAYPOINTS 32
#define MAX_SONARS 16
#define LOOK_TURN 0.3 /* rad: a look's turn in place */
#define EXPLAIN_TOL 0.06 /* m: an echo this near a confirmed cell is that cell's */
#define SONAR_FAR 2.0 /* m: a reading beyond this (or none) clears this far and marks nothing */

typedef struct sonar {
  double x, y, dir, cone; /* robot frame: m, m, rad, rad */
} sonar;

/* The prototype chair's layout (Fig 5.12): 0/1 ahead, 2/4 left, 3/5 right, 6/7 behind. */
static const sonar kPrototype[8] = {
    {0.72, 0.24, 0, 1.0471975511965976},     {0.72, -0.24, 0, 1.0471975511965976},
    {0.54, 0.24, IWFW_PI / 2, 1.0471975511965976}, {0.54, -0.24, -IWFW_PI / 2, 1.0471975511965976},
    {0.05, 0.28, IWFW_PI / 2, 1.0471975511965976}, {0.05, -0.28, -IWFW_PI / 2, 1.0471975511965976},
    {-0.03, 0.28, IWFW_PI, 1.0471975511965976},    {-0.03, -0.28, IWFW_PI, 1.0471975511965976}};

static avm_map g_map;
static avw_walls g_walls;
static avn_field g_nav;
static avs_plan g_plan;
static avp_points g_points;
static ave_track g_edges[MAX_SONARS];

static double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

static float param_k(const char* fmt, int k, float fallback) {
  char name[32];
  snprintf(name, sizeof name, fmt, k);
  return iwh_param(name, fallback);
}

/* A count parameter, bounded before it becomes an int (a float of 1e30 or NaN must not). */
static int param_count(const char* name, int max) {
  const float v = iwh_param(name, 0);
  return v >= 1 ? (v < (float)max ? (int)v : max) : 0;
}

/* A length parameter in [lo, hi], else the fallback. */
static double param_in(const char* name, double fallback, double lo, double hi) {
  const double v = iwh_param(name, (float)fallback);
  if (v >= lo && v <= hi) return v;
  iwh_log("avoid: parameter %s out of [%g, %g]: %g used", name, lo, hi, fallback);
  return fallback;
}

/* The sonar layout from the parameters, else the prototype's. Returns how many; a sonar whose
 * place or cone makes no sense (beyond 5 m, a cone outside ]0, pi[) gets cone 0 and is not read. */
static int read_layout(sonar* out) {
  const int n = param_count("sensors", MAX_SONARS);
  if (n == 0) {
    for (int k = 0; k < 8; ++k) out[k] = kPrototype[k];
    return 8;
  }
  for (int k = 0; k < n; ++k) {
    out[k].x = param_k("s%d_x", k, 0), out[k].y = param_k("s%d_y", k, 0);
    out[k].dir = param_k("s%d_dir", k, 0), out[k].cone = param_k("s%d_cone", k, 1.0f);
    if (!(fabs(out[k].x) <= 5 && fabs(out[k].y) <= 5 && fabs(out[k].dir) <= 8 &&
          out[k].cone > 0 && out[k].cone < IWFW_PI)) {
      iwh_log("avoid: sonar %d's layout makes no sense: not used", k);
      out[k].cone = 0;
    }
  }
  return n;
}

/* Whether world point (x, y) is inside sonar `so`'s cone (the chair at p). */
static int in_cone(const sonar* so, avp_pose p, double x, double y) {
  const double c = cos(p.dir), s = sin(p.dir);
  const double sx = p.x + c * so->x - s * so->y, sy = p.y + s * so->x + c * so->y;
  const double off = iwfw_wrap(atan2(y - sy, x - sx) - (p.dir + so->dir));
  return fabs(off) <= 0.5 * so->cone;
}

/* The points at range ra from sonar a and rb from sonar b that both cones hold: 0, 1 or 2. */
static int crossing(const sonar* a, double ra, const sonar* b, double rb, avp_pose p, double* px,
                    double* py) {
  const double c = cos(p.dir), s = sin(p.dir);
  const double ax = p.x + c * a->x - s * a->y, ay = p.y + s * a->x + c * a->y;
  const double bx = p.x + c * b->x - s * b->y, by = p.y + s * b->x + c * b->y;
  const double dx = bx - ax, dy = by - ay, d = hypot(dx, dy);
  if (d < 1e-6 || d > ra + rb || d < fabs(ra - rb)) return 0;
  const double along = (ra * ra - rb * rb + d * d) / (2 * d);
  const double h = sqrt(fmax(0.0, ra * ra - along * along));
  const double mx = ax + along * dx / d, my = ay + along * dy / d;
  int n = 0;
  for (int k = -1; k <= 1; k += 2) {
    const double x = mx + k * h * -dy / d, y = my + k * h * dx / d;
    if (in_cone(a, p, x, y) && in_cone(b, p, x, y)) px[n] = x, py[n] = y, ++n;
  }
  return n;
}

/* Wheel powers for travelling at fraction v of full power on an arc of curvature k (1/m). */
static void drive_arc(double v, double k, double track) {
  double l = v * (1 - k * track / 2), r = v * (1 + k * track / 2);
  const double big = fmax(fabs(l), fabs(r));
  if (big > 1) l /= big, r /= big;
  iwh_motors((float)l, (float)r);
}

void iwfw_avoid_main(void) {
  avp_pose pose = {iwh_param("x0", 0), iwh_param("y0", 0), iwh_param("dir0", 0)};
  const double per_tick =
      2 * IWFW_PI * iwh_param("wheel_radius", 0.17f) / iwh_param("ticks_per_rev", 1024);
  const double track = param_in("track", 0.66, 0.05, 10);
  const double length = param_in("length", 1.04, 0.05, 10), com = param_in("com", 0.81, 0.01, 0.99);
  const avp_body body = {com * length, (1 - com) * length, track / 2};
  const double speed = iwh_param("speed", 0.6f);
  const double reach = iwh_param("reach", 0.4f);
  const double give_up = iwh_param("give_up", 60.0f);
  const double time_limit = iwh_param("time_limit", 1e9f);
  const double margin = param_in("margin", 0.03, 0, 0.5);
  const double ahead_far = param_in("ahead", 0.4, 0, 2), ahead_near = param_in("ahead_near", 0.3, 0, 2);
  const double creep = param_in("creep", 1.0, 0.1, 1);
  const double field_margin = param_in("field_margin", -0.08, -0.3, 0.5);
  const double wall_reach = param_in("wall_reach", 2.0, 0, 3);
  const double cross_step = param_in("cross_step", 0.1, 0.01, 1);
  const double edge_travel = param_in("edge_travel", 0.08, 0, 2);
  const double edge_tol = param_in("edge_tol", 0.04, 0, 0.5);
  const double edge_reach = param_in("edge_reach", 0.8, 0, 6);
  const double guard = param_in("guard", 0.02, 0, 0.2);
  const double slow_floor = param_in("slow_floor", 1.0, 0.1, 1);
  const int max_backs = (int)param_in("max_backs", 20, 0, 1e6);
  const float debug_level = iwh_param("debug", 0); /* compared, never cast: it may be NaN */
  const int debug = debug_level >= 2 ? 2 : (debug_level >= 1 ? 1 : 0);
  const double dt = iwh_cycle_us() * 1e-6;
  const avs_settings plan_set = {margin, fmax(0.0, body.front - body.half), 2.5, reach, 6000};
  sonar sonars[MAX_SONARS];
  const int ns = read_layout(sonars);
  const int n = param_count("waypoints", MAX_WAYPOINTS);
  avp_goal wp[MAX_WAYPOINTS];
  for (int k = 0; k < n; ++k)
    wp[k].x = param_k("wp%d_x", k, (float)pose.x), wp[k].y = param_k("wp%d_y", k, (float)pose.y);

  avm_reset(&g_map, pose.x, pose.y);
  for (int k = 0; k < MAX_SONARS; ++k) ave_reset(&g_edges[k]);
  avw_reset(&g_walls);
  int32_t last_l = iwh_encoder(0), last_r = iwh_encoder(1);
  int next = 0, stopped = 0, lost = 0, recoveries = 0, backs_since_best = 0, nav_for = -1;
  int step = 0, planned = 0, plan_age = 0; /* the plan being driven: its step, its age (cycles) */
  int creeping = 0; /* the plan was found with unconfirmed echoes ahead taken as real only near */
  int looks = 0, last_look = 0;            /* looks since the last plan; the side of the last */
  double look_left = 0, look_from = 0;     /* a look's turn to make (rad) and where it began */
  avp_pose step_from = pose;               /* where the current step began */
  avp_pose cross_from = pose;              /* where crossings were last counted */
  double step_done = 0, back_left = 0, best_dist = 1e9, since_best = 0, t = 0;
  iwh_log("avoid: %d waypoint(s), %d sonar(s)", n, ns);
  for (;; iwh_wait_cycle(), t += dt) {
    /* 1. Odometry. */
    const int32_t el = iwh_encoder(0), er = iwh_encoder(1);
    const double dl = (el - last_l) * per_tick, dr = (er - last_r) * per_tick;
    last_l = el, last_r = er;
    const double ds = 0.5 * (dl + dr), dth = (dr - dl) / track;
    pose.x += ds * cos(pose.dir + 0.5 * dth);
    pose.y += ds * sin(pose.dir + 0.5 * dth);
    pose.dir = iwfw_wrap(pose.dir + dth);
    if (!(fabs(pose.x) < 1e6 && fabs(pose.y) < 1e6 && fabs(pose.dir) < 4)) {
      /* Encoders or parameters that make no sense: hold still, touch nothing. */
      if (!lost) iwh_log("avoid: odometry out of range (%g, %g): stopped", pose.x, pose.y);
      lost = 1;
    }
    if (lost) {
      iwh_motors(0, 0);
      continue;
    }

    /* 2. The map. */
    ++g_map.cycle;
    avm_follow(&g_map, pose.x, pose.y);
    const double c = cos(pose.dir), s = sin(pose.dir);
    double range[MAX_SONARS];
    int explained[MAX_SONARS] = {0};
    for (int k = 0; k < ns; ++k) {
      range[k] = -2; /* not a sonar, or no such channel */
      if (k >= iwh_proximity_channels() || iwh_proximity_kind(k) != IWH_PROX_SONAR_MM ||
          sonars[k].cone <= 0)
        continue;
      const iwh_proximity p = iwh_proximity_read(k);
      if (p.status == IWH_PROX_FAULT) continue;
      range[k] = p.status == IWH_PROX_OK ? p.value * 0.001 : -1;
      if (range[k] > SONAR_FAR) range[k] = -1; /* too far to matter: clear up to SONAR_FAR only */
    }
    /* Sideways sonars first: they trace the walls that explain the others' far echoes. */
    for (int pass = 0; pass < 2; ++pass) {
      if (pass == 1) avw_fit(&g_walls, pose.x, pose.y, 2.0);
      for (int k = 0; k < ns; ++k) {
        const sonar* so = &sonars[k];
        const int sideways = fabs(cos(so->dir)) < 0.5;
        if (range[k] < -1.5 || sideways != (pass == 0)) continue;
        const double sx = pose.x + c * so->x - s * so->y, sy = pose.y + s * so->x + c * so->y;
        const double dir = pose.dir + so->dir;
        /* A sideways sonar's arc is trusted only near (a wall or box side beside the chair); farther,
         * as when the chair has turned towards something, it is as ambiguous as any. */
        int how = sideways && range[k] >= 0 && range[k] <= 0.5 ? AVM_MARK_TRUSTED : AVM_MARK;
        if (sideways && range[k] >= 0 && range[k] < 1.2) {
          const int side = sin(so->dir) > 0 ? 0 : 1;
          const double ax = sx + range[k] * cos(dir), ay = sy + range[k] * sin(dir);
          avw_add(&g_walls, side, ax, ay);
          /* On the side's wall line: the echo came from the wall straight across. */
          const double off = avw_offset(&g_walls, side, ax, ay);
          if (off >= 0 && off < 0.03) avm_mark(&g_map, ax, ay);
        }
        double wx, wy;
        const int wall = !sideways && range[k] >= 0 &&
                         avw_explains(&g_walls, sx, sy, dir, so->cone, range[k], 0.06, &wx, &wy);
        if (!sideways) ave_add(&g_edges[k], sx, sy, dir, range[k]);
        if (!wall && !sideways && range[k] >= 0 && range[k] <= edge_reach && edge_travel > 0 &&
            ave_steady(&g_edges[k], edge_travel, edge_tol)) {
          /* The echo is at one edge of the cone: the one beside the chair's way, if only one is
           * (a surface along the way, a thin one in it, is not how walls and boxes stand). */
          int outside = 0;
          for (int e = -1; e <= 1; e += 2) {
            const double a = dir + e * 0.5 * so->cone;
            const double ex = sx + range[k] * cos(a), ey = sy + range[k] * sin(a);
            const double lat = -(ex - pose.x) * s + (ey - pose.y) * c;
            if (fabs(lat) > body.half + 0.02) ++outside;
          }
          if (outside == 1) {
            avm_reading(&g_map, AVM_CLEAR_ONLY, sx, sy, dir, so->cone, range[k], SONAR_FAR);
            explained[k] = 1;
            continue;
          }
        }
        const int known = !wall && !sideways &&
                          avm_explains(&g_map, sx, sy, dir, so->cone, range[k], EXPLAIN_TOL, 300);
        avm_reading(&g_map, wall || known ? AVM_CLEAR_ONLY : how, sx, sy, dir, so->cone, range[k],
                    SONAR_FAR);
        /* The wall where the cone met it, ahead of the chair; only a long line's (a box's side,
         * under a metre, must not be drawn on beyond the box). */
        if (wall && avw_long(&g_walls, wx, wy)) avm_mark(&g_map, wx, wy);
        explained[k] = wall;
      }
    }
    /* Where two echoes of this cycle can both have come from: their circles' crossing inside both
     * cones (a box's corner, or its face between two sonars that both see it); counted only from
     * places `cross_step` m or rad apart (0.1), so that a false crossing (two sonars reading two
     * things, as in a gap between a box and a wall), which moves with the chair, falls in another
     * cell each time it is counted. */
    const int moved = hypot(pose.x - cross_from.x, pose.y - cross_from.y) > cross_step ||
                      fabs(iwfw_wrap(pose.dir - cross_from.dir)) > cross_step;
    if (moved) cross_from = pose;
    for (int a = 0; a < ns && moved; ++a)
      for (int b = a + 1; b < ns; ++b) {
        if (range[a] < 0 || range[b] < 0 || explained[a] || explained[b]) continue;
        double px[2], py[2];
        const int np = crossing(&sonars[a], range[a], &sonars[b], range[b], pose, px, py);
        for (int i = 0; i < np; ++i) avm_crossing(&g_map, px[i], py[i], 3);
      }

    if (next < n && hypot(wp[next].x - pose.x, wp[next].y - pose.y) < reach) {
      iwh_log("avoid: waypoint %d reached at (%.2f, %.2f) by odometry", next, pose.x, pose.y);
      ++next;
      best_dist = 1e9, since_best = 0, recoveries = 0, planned = 0;
    }
    if (next >= n || stopped) { /* done, or no way: hold still */
      iwh_motors(0, 0);
      continue;
    }
    /* 5. Giving up. */
    const double dist = hypot(wp[next].x - pose.x, wp[next].y - pose.y);
    if (dist < best_dist - 0.2) best_dist = dist, since_best = 0, backs_since_best = 0;
    else since_best += dt;
    if (since_best > give_up || backs_since_best > max_backs || t > time_limit - 2.0) {
      iwh_log("avoid: %s to waypoint %d: stopped at (%.2f, %.2f) after %d back-off(s)",
              t > time_limit - 2.0 ? "out of time" : "no way through found", next, pose.x, pose.y,
              recoveries);
      stopped = 1;
      iwh_motors(0, 0);
      continue;
    }

    /* 3. The way on and the manoeuvre. */
    if (g_map.cycle % 3 == 1 || nav_for != next) {
      avn_compute(&g_nav, &g_map, wp[next].x, wp[next].y, body.half + field_margin, 0.2, 2.0, 300);
      nav_for = next;
    }
    /* A plan found with the nearer look ahead (creeping) is checked against that view too. */
    if (!planned) creeping = 0;
    avp_line lines[2];
    int n_lines = 0;
    for (int k = 0; k < 2; ++k)
      n_lines += avw_segment(&g_walls, k, pose.x, pose.y, wall_reach, &lines[n_lines].x0,
                             &lines[n_lines].y0, &lines[n_lines].x1, &lines[n_lines].y1);
    avp_gather(&g_map, &body, pose, 3.4, 0.3, creeping ? ahead_near : ahead_far, 300, lines,
               n_lines, &g_points);
    if (planned) {
      ++plan_age;
      const double now = avp_clearance(&body, &g_points, pose, margin);
      const double keep = fmin(margin * 0.75, fmax(0.0, now - 0.01));
      /* Every step left must stay free of what the sonars show now. */
      for (int k = step; k < g_plan.n && planned; ++k)
        if (!avp_free(&body, &g_points, g_plan.step[k].to, keep)) planned = 0;
      if (plan_age > 40) planned = 0; /* plan again from where the chair really is */
    }
    if (!planned && back_left <= 0 && look_left == 0) {
      int found =
          avs_search(&body, &g_points, &g_nav, pose, wp[next], &plan_set, &g_plan) && g_plan.n > 0;
      if (!found) {
        /* What blocks may be only the wings of echoes ahead (a gap beside a box cannot be seen
         * empty from afar): try again taking those as real only near, and creep. */
        avp_gather(&g_map, &body, pose, 3.4, 0.3, ahead_near, 300, lines, n_lines, &g_points);
        found = avs_search(&body, &g_points, &g_nav, pose, wp[next], &plan_set, &g_plan) &&
                g_plan.n > 0;
        creeping = found;
        if (found && debug) iwh_log("avoid: creeping from (%.2f, %.2f)", pose.x, pose.y);
      }
      if (debug >= 2) {
        for (int k = 0; k < n_lines; ++k)
          iwh_log("avoid: line %.3f %.3f %.3f %.3f", lines[k].x0, lines[k].y0, lines[k].x1,
                  lines[k].y1);
        for (int i = 0; i < g_points.n; ++i)
          iwh_log("avoid: point %.3f %.3f", g_points.x[i], g_points.y[i]);
      }
      if (found) {
        planned = 1, step = 0, plan_age = 0, step_from = pose, step_done = 0, looks = 0;
        if (debug) iwh_log("avoid: plan of %d steps (%d states)", g_plan.n, g_plan.expanded);
      } else if (looks < 2) {
        /* Look first: a turn in place sweeps the front cones over what they could not tell from
         * here (a gap beside a box reads as the box from afar); the better-placed side first. */
        const double keep = fmin(margin, fmax(0.0, avp_clearance(&body, &g_points, pose, margin) - 0.005));
        double best = 1e9;
        int side = 0;
        for (int k = -1; k <= 1; k += 2) {
          int ok = 1;
          avp_pose q = pose;
          for (int i = 1; i <= 3 && ok; ++i) {
            q.dir = iwfw_wrap(pose.dir + k * LOOK_TURN * i / 3);
            ok = avp_free(&body, &g_points, q, keep);
          }
          const double cost = avp_to_go(&g_nav, plan_set.guide, wp[next], q);
          if (ok && k != last_look && cost < best) best = cost, side = k;
        }
        ++looks;
        if (side) {
          look_left = side * LOOK_TURN, look_from = pose.dir, last_look = side;
          iwh_log("avoid: no manoeuvre from (%.2f, %.2f): looking %s", pose.x, pose.y,
                  side > 0 ? "left" : "right");
        }
      } else {
        back_left = 0.3, ++recoveries, ++backs_since_best, looks = 0, last_look = 0;
        iwh_log("avoid: no manoeuvre from (%.2f, %.2f) (%d states): backing off", pose.x, pose.y,
                g_plan.expanded);
      }
    }
    if (look_left != 0) { /* turning in place to look */
      if (fabs(iwfw_wrap(pose.dir - look_from)) >= fabs(look_left) - 0.02) {
        look_left = 0;
        iwh_motors(0, 0);
      } else {
        const double w = look_left > 0 ? 0.25 : -0.25;
        iwh_motors((float)-w, (float)w);
      }
      continue;
    }
    if (!planned) { /* 4. Backing off. */
      const avp_backoff bk = avp_choose_backward(&body, &g_points, pose, wp[next], &g_nav,
                                                 plan_set.guide, 0.3, margin);
      if (!bk.valid || back_left <= 0) {
        back_left = 0;
        iwh_motors(0, 0);
      } else {
        drive_arc(-0.5 * speed, bk.curvature, track);
        back_left -= fabs(ds);
      }
      continue;
    }
    /* Driving the plan's step; the next one when it is done. */
    const avs_step* st = &g_plan.step[step];
    step_done = st->direction ? hypot(pose.x - step_from.x, pose.y - step_from.y)
                              : fabs(iwfw_wrap(pose.dir - step_from.dir));
    if (step_done >= (st->direction ? st->length : fabs(st->turn)) - 0.01) {
      const double off = hypot(pose.x - st->to.x, pose.y - st->to.y);
      if (++step >= g_plan.n || off > 0.1 || fabs(iwfw_wrap(pose.dir - st->to.dir)) > 0.12) {
        planned = 0; /* the next cycle plans again */
        iwh_motors(0, 0);
        continue;
      }
      st = &g_plan.step[step];
      step_from = pose;
    }
    const double room = avp_clearance(&body, &g_points, pose, 0.3);
    /* The guard: never go on nearer than `guard` m to what the sonars show, whatever the plan
     * (it was made from an older view, and the chair follows its arcs only roughly). */
    if (guard > 0 && room < 2 * guard) {
      const double turn = st->turn > 0 ? 0.05 : -0.05;
      const avp_pose ahead = st->direction == 0 ? (avp_pose){pose.x, pose.y, iwfw_wrap(pose.dir + turn)}
                                                : avp_along(pose, st->curvature, st->direction * 0.04);
      const double next_room = avp_clearance(&body, &g_points, ahead, 0.3);
      if (next_room < guard && next_room < room) {
        if (debug)
          iwh_log("avoid: guard at (%.2f, %.2f): room %.3f, %.3f ahead", pose.x, pose.y, room,
                  next_room);
        planned = 0;
        iwh_motors(0, 0);
        continue;
      }
    }
    if (st->direction == 0) {
      const double w = st->turn > 0 ? 0.25 : -0.25;
      iwh_motors((float)-w, (float)w);
    } else {
      const double v = (st->direction > 0 ? speed : -0.5 * speed) *
                       clamp(room / 0.25, slow_floor, 1.0) * (creeping ? creep : 1.0);
      drive_arc(v, st->curvature, track);
    }
    if (debug)
      iwh_log("avoid: (%.2f, %.2f, %.1f) step %d/%d dir %d k %.2f room %.2f", pose.x, pose.y,
              pose.dir * 180 / IWFW_PI, step, g_plan.n, st->direction, st->curvature, room);
  }
}
