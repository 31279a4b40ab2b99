/* SPDX-License-Identifier: MIT */
/* The example firmware's entry points (each a HAL firmware main function). */
#ifndef IWFW_EXAMPLES_H
#define IWFW_EXAMPLES_H
/* pi as glibc's M_PI spells it (M_PI itself is not ISO C). */
#define IWFW_PI 3.14159265358979323846

/* An angle (rad) into ]-pi, pi]. */
static inline double iwfw_wrap(double a) {
  while (a > IWFW_PI) a -= 2 * IWFW_PI;
  while (a <= -IWFW_PI) a += 2 * IWFW_PI;
  return a;
}

#ifdef __cplusplus
extern "C" {
#endif
void iwfw_joystick_main(void); /* joystick.c: manual driving with speed and acceleration limits */
void iwfw_avoid_main(void);    /* avoid.c: waypoints by odometry with reactive avoidance */
void iwfw_door_main(void);     /* door.c: the automatic door of the seed's Fig 5.5 */
#ifdef __cplusplus
}
#endif
#endif
