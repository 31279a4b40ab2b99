/* SPDX-License-Identifier: MIT */
/* Manual driving: the joystick's forward (y) and turn (x) become wheel powers, within a speed limit
 * and an acceleration limit, as a powered chair's controller does.
 *
 * Parameters (iwh_param): max (fraction of full power, default 0.8), turn (share of the range
 * given to turning, default 0.5), accel (fraction of full power per second, default 1.0). */
#include "iwhal/hal.h"

/* Moves `current` towards `target` by at most `step`. */
static float slew(float current, float target, float step) {
  if (target > current + step) return current + step;
  if (target < current - step) return current - step;
  return target;
}

void iwfw_joystick_main(void) {
  const float max = iwh_param("max", 0.8f);
  const float turn = iwh_param("turn", 0.5f);
  const float step = iwh_param("accel", 1.0f) * (float)iwh_cycle_us() * 1e-6f;
  float left = 0, right = 0;
  for (;;) {
    float x, y;
    iwh_joystick(&x, &y);
    float l = y + turn * x, r = y - turn * x;
    /* Keep the mix inside [-1, 1] without changing its direction, then apply the limit. */
    const float big = (l > 1 || l < -1 || r > 1 || r < -1) ? (l * l > r * r ? (l > 0 ? l : -l)
                                                                           : (r > 0 ? r : -r))
                                                           : 1.0f;
    l = l / big * max;
    r = r / big * max;
    left = slew(left, l, step);
    right = slew(right, r, step);
    iwh_motors(left, right);
    iwh_wait_cycle();
  }
}
