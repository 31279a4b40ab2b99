/* SPDX-License-Identifier: MIT */
/* Test-only control of the simulated HAL backend: attach firmware to robots of an iwsim world,
 * script the joystick, inject sensor faults, read the motor outputs, step N cycles, read ground
 * truth. Never included by firmware.
 *
 * Lockstep: iwh_sim_run(sim, n) runs n control cycles. In each, every attached firmware instance
 * (in ascending robot id) runs until its next iwh_wait_cycle(); then their motor commands are
 * applied and the world steps once (dt). Instances run as coroutines on their own stacks, so the
 * whole run is one thread and fully deterministic. */
#ifndef IWHAL_SIM_CONTROL_H
#define IWHAL_SIM_CONTROL_H

#include <stddef.h>
#include <stdint.h>

#include "iwhal/firmware.h"
#include "iwsim/iwsim.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct iwh_sim iwh_sim;

/** A simulation over `world`, which it takes over (destroyed with the sim). NULL on error. */
iwh_sim* iwh_sim_create(iws_world* world, iws_error* err);
void iwh_sim_destroy(iwh_sim* sim);

/** Runs `fw` as robot `robot_id`'s firmware. `params` is "name=value,name=value" (numbers) for
 *  iwh_param, or NULL. One firmware per robot. */
iws_status iwh_sim_attach(iwh_sim* sim, int robot_id, iwh_firmware_main fw, const char* params,
                          iws_error* err);

/** Runs n control cycles. Returns the number run: fewer only if firmware was attached and every
 *  instance has ended. With no firmware attached, the world simply steps n times. */
int iwh_sim_run(iwh_sim* sim, int cycles);

/** Sets the joystick robot `robot_id`'s firmware reads (x right, y forward, clamped to [-1, 1]). */
iws_status iwh_sim_set_joystick(iwh_sim* sim, int robot_id, float x, float y);

typedef enum iwh_fault {
  IWH_FAULT_NONE = 0,     /* clears the channel's fault */
  IWH_FAULT_STUCK = 1,    /* the channel reads `value` every cycle */
  IWH_FAULT_DROPOUT = 2,  /* the channel reports no echo */
  IWH_FAULT_NOISE = 3,    /* Gaussian noise of deviation `value` (mm or counts) is added */
  IWH_FAULT_ENCODER_SLIP = 4, /* (wheels) the encoder loses the fraction `fraction` of its ticks */
  IWH_FAULT_WEAK_MOTOR = 5    /* (wheels) the motor delivers the fraction `fraction` of its command */
} iwh_fault;

/** Injects a fault on a proximity channel of robot `robot_id`. */
iws_status iwh_sim_fault(iwh_sim* sim, int robot_id, int channel, iwh_fault fault, int32_t value);

/** Injects a fault on wheel 0 (left), 1 (right) or -1 (both) of robot `robot_id`: ENCODER_SLIP or
 *  WEAK_MOTOR with `fraction` in [0, 1], or NONE to clear both. From the next cycle on. */
iws_status iwh_sim_wheel_fault(iwh_sim* sim, int robot_id, int wheel, iwh_fault fault,
                               double fraction);

/** The motor command the firmware gave last, in [-1, 1]. */
iws_status iwh_sim_motors(const iwh_sim* sim, int robot_id, float* left, float* right);

/** 1 while robot `robot_id`'s firmware is running, 0 once its main function returned. */
int iwh_sim_running(const iwh_sim* sim, int robot_id);

/** Ground truth: the world (read it with iws_world_robot_state and friends). */
const iws_world* iwh_sim_world(const iwh_sim* sim);
/** The world, to change ground truth from a test (place or remove a body). Do not step it. */
iws_world* iwh_sim_world_mutable(iwh_sim* sim);
/** Firmware time, us (cycles run times the period). */
uint64_t iwh_sim_time_us(const iwh_sim* sim);

/** Where iwh_log lines go (default: stderr as "t=SECONDS robot ID: LINE"). `line` is valid for
 *  the call only. */
typedef void (*iwh_log_sink)(void* user, int robot_id, uint64_t time_us, const char* line);
void iwh_sim_set_log(iwh_sim* sim, iwh_log_sink sink, void* user);

#ifdef __cplusplus
}
#endif
#endif
