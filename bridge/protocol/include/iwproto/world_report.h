/* SPDX-License-Identifier: MIT */
/* A robot's readings as the chair's boards report them: the one conversion from iwsim's world to
 * the boards' values, used by the simulated HAL backend and by iwbridge, so firmware sees the same
 * numbers in-process and over the wire.
 *   - a distance-model sensor is a sonar: millimetres, or no echo;
 *   - a curve or Ciber-Rato model is an IR: raw counts (a Ciber-Rato 1/d value in steps of 0.1
 *     becomes counts of 0.1); the ADC always reads something;
 *   - values are clamped to [0, 65535]. */
#ifndef IWPROTO_WORLD_REPORT_H
#define IWPROTO_WORLD_REPORT_H

#include "iwproto/protocol.h"
#include "iwsim/iwsim.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Fills ch[0..n) with robot `id`'s proximity channels; returns n (0 for an unknown robot). */
int iwp_world_channels(const iws_world* world, int id, iwp_channel* ch, int cap);

#ifdef __cplusplus
}
#endif
#endif
