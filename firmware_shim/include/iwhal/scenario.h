/* SPDX-License-Identifier: MIT */
/* Running a scenario (iwsim/scenario.h) with its firmware on the simulated HAL backend: the test
 * API a firmware project's tests use, and what `iwsim run` does.
 *
 *   IWH_FIRMWARE("mine", my_firmware_main)          // in the firmware's .c file (iwhal/firmware.h)
 *   iws_scenario* sc = iws_scenario_load("slalom.xml", &err);    // Firmware="mine" in a Robot
 *   iwh_run* run = iwh_run_start(sc, NULL, &err);
 *   iwh_run_to_end(run);
 *   if (!iwh_run_passed(run)) ... iwh_run_result(run, i).reason ...
 *
 * A run owns its simulation and world; it borrows the scenario, which must outlive it. */
#ifndef IWHAL_SCENARIO_H
#define IWHAL_SCENARIO_H

#include "iwhal/sim_control.h"
#include "iwsim/scenario.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct iwh_run_options {
  int override_seed; /* 1: use `seed` instead of the scenario's */
  uint64_t seed;
  int noise;          /* -1: as the scenario says; 0: every noise off; 1: on */
  int external_robot; /* a robot whose firmware runs elsewhere (over the bridge): not attached */
  int max_robots;     /* 0: room for the scenario's robots; more: for robots added later (a world
                         server's agents) */
} iwh_run_options;

/** iwh_run_options as the scenario says (seed, noise), nothing external. */
iwh_run_options iwh_run_options_default(void);

/** A simulation of the scenario with its firmware attached, each robot's Firmware name found
 *  with iwh_firmware_find (a name found nowhere: "FILE:LINE:COL: robot N: no firmware named"). The
 *  caller owns the result (iwh_sim_destroy). `opts` may be NULL. */
iwh_sim* iwh_scenario_start(const iws_scenario* sc, const iwh_run_options* opts, iws_error* err);
/** Applies what is due at time t_us (call before each cycle): joystick events, and the faults
 *  that start or end (the sensor and wheel kinds; the frame and board kinds are iwbridge's). */
void iwh_scenario_script(const iws_scenario* sc, iwh_sim* sim, uint64_t t_us);

/* ---- a run judged by the scenario's pass rule ---- */
typedef struct iwh_run iwh_run;

typedef struct iwh_robot_result {
  int robot_id;
  int is_door;            /* doors are judged on collisions only */
  int checkpoints;        /* reached, in order */
  int checkpoint_total;   /* the scenario's */
  double last_checkpoint; /* s: when the last one was reached; -1 if not */
  unsigned collisions;
  double path_length;     /* m */
  double x, y, dir;       /* final pose: m, m, rad */
  int passed;             /* 1: within the pass rule */
  char reason[192];       /* why it failed ("" when it passed) */
} iwh_robot_result;

iwh_run* iwh_run_start(const iws_scenario* sc, const iwh_run_options* opts, iws_error* err);
void iwh_run_destroy(iwh_run* run);
iwh_sim* iwh_run_sim(iwh_run* run);
/** Runs one cycle (script, firmware, step) and checks the checkpoints. 0 if nothing ran (every
 *  firmware has ended), else 1. */
int iwh_run_cycle(iwh_run* run);
/** 1 once every robot that has a route has reached its last checkpoint, or time is up. */
int iwh_run_finished(const iwh_run* run);
/** Cycles until finished; returns the cycles run. */
long iwh_run_to_end(iwh_run* run);
long iwh_run_cycles(const iwh_run* run);
double iwh_run_time(const iwh_run* run); /* s */

/** Robots in ascending id, judged now. */
int iwh_run_robot_count(const iwh_run* run);
iwh_robot_result iwh_run_result(const iwh_run* run, int i);
/** When robot i reached checkpoint k (s), or -1. */
double iwh_run_checkpoint_time(const iwh_run* run, int i, int k);
/** 1 when every robot passes. */
int iwh_run_passed(const iwh_run* run);

#ifdef __cplusplus
}
#endif
#endif
