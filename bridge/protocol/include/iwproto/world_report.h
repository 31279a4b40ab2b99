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

/* ---- faults of a chair's boards: the one implementation for the simulated HAL and iwbridge,
 * so a faulty run is the same in-process and over the wire ---- */
typedef enum iwp_fault_kind {
  IWP_FAULT_NONE = 0,
  IWP_FAULT_STUCK = 1,        /* the channel reads `value` (mm or counts) */
  IWP_FAULT_DROPOUT = 2,      /* the channel reports no echo */
  IWP_FAULT_NOISE = 3,        /* Gaussian noise of deviation `value` is added to an echo */
  IWP_FAULT_ENCODER_SLIP = 4, /* a wheel's encoder loses the fraction `fraction` of its ticks */
  IWP_FAULT_WEAK_MOTOR = 5    /* a wheel's motor delivers the fraction `fraction` of its command */
} iwp_fault_kind;

typedef struct iwp_board_faults {
  iws_rng rng; /* the noise, from (world seed, robot id) */
  struct {
    iwp_fault_kind kind;
    int32_t value;
  } ch[IWS_MAX_SENSORS];
  double slip[2], lost[2]; /* encoder slip: the fraction lost, ticks lost so far */
  int64_t last_ticks[2];
  float strength[2];       /* weak motor: the fraction delivered (1: healthy) */
} iwp_board_faults;

/** No fault; `ticks` are the encoders' counts now. */
void iwp_board_faults_init(iwp_board_faults* f, uint64_t world_seed, int robot_id,
                           const int64_t ticks[2]);
/** Sets (or, with NONE, clears) a channel's fault. -1 for a bad channel or kind. */
int iwp_board_fault_channel(iwp_board_faults* f, int channel, iwp_fault_kind kind, int32_t value);
/** Sets wheel 0, 1 or both (-1): ENCODER_SLIP or WEAK_MOTOR with `fraction` in [0, 1], or NONE
 *  (clears both). -1 for a bad wheel, kind or fraction. */
int iwp_board_fault_wheel(iwp_board_faults* f, int wheel, iwp_fault_kind kind, double fraction);
/** The channels with their faults (noise drawn in channel order). */
void iwp_board_faults_channels(iwp_board_faults* f, iwp_channel* ch, int n);
/** The encoders the boards report for the world's `ticks` (once per cycle). */
void iwp_board_faults_encoders(iwp_board_faults* f, const int64_t ticks[2], int64_t out[2]);
/** The world power (in [-IWS_MOTOR_MAX_POWER, +]) a HAL command in [-1, 1] (steps of 1/10000)
 *  drives wheel `wheel` with: the boards' exact conversion, the weak motor applied. */
double iwp_board_motor_power(const iwp_board_faults* f, int wheel, float command);

#ifdef __cplusplus
}
#endif
#endif
