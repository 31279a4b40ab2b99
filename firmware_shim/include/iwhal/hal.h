/* SPDX-License-Identifier: MIT */
/* The chair HAL: everything a wheelchair's controller firmware may use, and nothing else.
 *
 * Firmware is a function `void main_fn(void)` that runs a control loop and calls iwh_wait_cycle()
 * once per cycle. Exactly one backend is linked per executable: the simulated one (iwhal_sim:
 * firmware time is simulation time; each wait advances the world one step; nothing reads the wall
 * clock) or the serial one (iwhal_serial: the chair's boards over a tty, iwbridge's pty or the
 * real ones). Firmware state belongs in the main function's locals: the simulated backend runs
 * several instances in one process. firmware_shim/README.md: write, register, test, run.
 *
 * Resolution, the same in every backend: motor commands and joystick axes in steps of 1/10000,
 * proximity values as integers in [0, 65535].
 *
 * Units: motor commands are fractions of full power in [-1, 1] (positive drives forward); sonar
 * channels report millimetres; IR channels report raw ADC counts (the firmware linearises them);
 * encoders report cumulative ticks; the joystick reports x (right) and y (forward) in [-1, 1]. */
#ifndef IWHAL_HAL_H
#define IWHAL_HAL_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Time since the firmware started: ms and us (cycle starts: a multiple of the cycle period). */
uint32_t iwh_time_ms(void);
uint64_t iwh_time_us(void);
/** The control cycle's period, us. */
uint32_t iwh_cycle_us(void);

/** Motor power for the next cycle, left and right, each clamped to [-1, 1]. Kept until changed. */
void iwh_motors(float left, float right);

typedef enum iwh_prox_kind {
  IWH_PROX_SONAR_MM = 0, /* value in millimetres */
  IWH_PROX_IR_RAW = 1    /* value in raw ADC counts (an IR's characteristic curve) */
} iwh_prox_kind;

typedef enum iwh_prox_status {
  IWH_PROX_OK = 0,
  IWH_PROX_NO_ECHO = 1, /* nothing seen (out of range, or the echo was lost); value is 0 */
  IWH_PROX_FAULT = 2    /* the channel does not exist */
} iwh_prox_status;

typedef struct iwh_proximity {
  iwh_prox_status status;
  int32_t value; /* mm or ADC counts, see iwh_proximity_kind */
} iwh_proximity;

/** How many proximity channels the chair has (numbered 0..n-1 in its sensor order). */
int iwh_proximity_channels(void);
iwh_prox_kind iwh_proximity_kind(int channel);
/** The channel's reading from the start of this cycle. */
iwh_proximity iwh_proximity_read(int channel);

/** Cumulative encoder ticks of wheel 0 (left) or 1 (right); positive forward. */
int32_t iwh_encoder(int wheel);

/** 1 while the bumper is pressed (the chair touched something in the last cycle). */
int iwh_bumper(void);

/** The joystick: x to the right, y forward, each in [-1, 1]. */
void iwh_joystick(float* x, float* y);

/** A numeric configuration value set for this firmware instance, or `fallback`. */
float iwh_param(const char* name, float fallback);

/** A line for the log sink (printf format; the backend adds time and robot). */
void iwh_log(const char* fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;

/** Ends this cycle: motor commands take effect, time advances one period, new readings come. */
void iwh_wait_cycle(void);

#ifdef __cplusplus
}
#endif
#endif
