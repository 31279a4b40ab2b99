/* SPDX-License-Identifier: MIT */
/* The automatic door of the seed's Fig 5.5. A door is a robot: a normal door turns on its hinge
 * (COM 0.99, left = -right), a revolving one about its middle (COM 0.5, left = -right), a sliding
 * one moves along itself (left = right). States:
 *   CLOSED  -> OPENING when a proximity sensor sees something within `detect`;
 *   OPENING -> OPEN after a 90 degree turn (or a slide of `travel` m), which starts a timer;
 *   OPEN    -> CLOSING once nothing has been seen for `hold` seconds;
 *   CLOSING -> CLOSED back at the start; -> OPENING if something is seen again;
 *   on a collision the movement stops, waits `wait` seconds, then resumes.
 * The door knows how far it has moved from its own encoders.
 *
 * Parameters: kind (0 normal, 1 sliding, 2 revolving; default 0), direction (+1 opens
 * counter-clockwise or forwards, -1 the other way; default +1), power (fraction, default 0.15),
 * detect (m, default 2.0: what a closed or open door reacts to), keep (m, default 0.3: what a
 * moving door reacts to), hold (s, default 5), wait (s, default 1), travel (m, sliding; default
 * 1.0), and the chair configuration parameters (wheel_radius, ticks_per_rev, track). */
#include <math.h>

#include "examples.h"
#include "iwhal/hal.h"

enum { CLOSED, OPENING, OPEN, CLOSING };
static const char* const kNames[] = {"closed", "opening", "open", "closing"};

static int sees_something(double detect_m) {
  for (int ch = 0; ch < iwh_proximity_channels(); ++ch) {
    iwh_proximity p = iwh_proximity_read(ch);
    if (p.status == IWH_PROX_OK && iwh_proximity_kind(ch) == IWH_PROX_SONAR_MM &&
        p.value * 0.001 < detect_m)
      return 1;
  }
  return 0;
}

void iwfw_door_main(void) {
  const int kind = (int)iwh_param("kind", 0);
  const float dir = iwh_param("direction", 1) >= 0 ? 1.0f : -1.0f;
  const float power = iwh_param("power", 0.15f);
  const double detect = iwh_param("detect", 2.0f);
  const double keep = iwh_param("keep", 0.3f);
  const uint64_t hold_us = (uint64_t)(iwh_param("hold", 5.0f) * 1e6f);
  const uint64_t wait_us = (uint64_t)(iwh_param("wait", 1.0f) * 1e6f);
  const double per_tick =
      2 * IWFW_PI * iwh_param("wheel_radius", 0.17f) / iwh_param("ticks_per_rev", 1024);
  const double track = iwh_param("track", 0.1f);
  /* How far open: a turn (rad) from the encoders' difference, or a slide (m) from their mean. */
  const double full = kind == 1 ? iwh_param("travel", 1.0f) : IWFW_PI / 2;
  const int32_t l0 = iwh_encoder(0), r0 = iwh_encoder(1);
  int state = CLOSED;
  uint64_t last_seen = 0, paused_until = 0;
  for (;;) {
    const double dl = (iwh_encoder(0) - l0) * per_tick, dr = (iwh_encoder(1) - r0) * per_tick;
    const double opened = dir * (kind == 1 ? 0.5 * (dl + dr) : (dr - dl) / track);
    const uint64_t now = iwh_time_us();
    /* The sensors ride on the leaf. Closed (they face both sides of the doorway) and open (they
     * look along the wall) they watch out to `detect`; while the leaf swings they sweep over its
     * own wall, so then only something at the leaf (`keep`) counts. */
    const int seen = sees_something(state == CLOSED || state == OPEN ? detect : keep);
    if (seen) last_seen = now;
    const int prev = state;
    if (state == CLOSED && seen) state = OPENING;
    else if (state == OPENING && opened >= full) state = OPEN, last_seen = now;  /* the timer starts */
    else if (state == OPEN && !seen && now - last_seen >= hold_us) state = CLOSING;
    else if (state == CLOSING && seen) state = OPENING;
    else if (state == CLOSING && opened <= 0) state = CLOSED;
    if (state != prev) iwh_log("door: %s", kNames[state]);
    if ((state == OPENING || state == CLOSING) && iwh_bumper() && now >= paused_until) {
      iwh_log("door: collision, waiting");
      paused_until = now + wait_us;
    }
    float l = 0, r = 0;
    if (now >= paused_until && (state == OPENING || state == CLOSING)) {
      /* Slow down over the last 0.3 rad (or 0.3 m) so the leaf stops where it should. */
      const double left_to_go = state == OPENING ? full - opened : opened;
      const double taper = left_to_go < 0.3 ? (left_to_go < 0.045 ? 0.15 : left_to_go / 0.3) : 1.0;
      const float p = (state == OPENING ? dir : -dir) * power * (float)taper;
      if (kind == 1) l = r = p;       /* sliding: along itself */
      else l = -p, r = p;             /* normal and revolving: turning */
    }
    iwh_motors(l, r);
    iwh_wait_cycle();
  }
}
