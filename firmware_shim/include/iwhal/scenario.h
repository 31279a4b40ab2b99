/* SPDX-License-Identifier: MIT */
/* Scenarios: a map, plus the robots that run firmware, obstacles the map does not have,
 * checkpoints, joystick scripts, the seed, noise and a time limit. The format is documented in
 * maps/scenarios/README.md. Loading refuses bad input with "FILE:LINE:COL: what is wrong". */
#ifndef IWHAL_SCENARIO_H
#define IWHAL_SCENARIO_H

#include "iwhal/sim_control.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct iwh_scenario iwh_scenario;

typedef struct iwh_checkpoint {
  double x, y;   /* m */
  double radius; /* m: reached when a robot's centre is within it */
} iwh_checkpoint;

/** A firmware that scenarios may name (`Firmware="avoid"`). */
typedef struct iwh_firmware_entry {
  const char* name;
  iwh_firmware_main main;
} iwh_firmware_entry;

iwh_scenario* iwh_scenario_load(const char* path, iws_error* err);
void iwh_scenario_destroy(iwh_scenario* sc);

const char* iwh_scenario_name(const iwh_scenario* sc);
/** The scenario's map, its obstacles included; owned by the scenario. */
const iws_map* iwh_scenario_map(const iwh_scenario* sc);
double iwh_scenario_time_limit(const iwh_scenario* sc); /* s */
uint64_t iwh_scenario_seed(const iwh_scenario* sc);
int iwh_scenario_checkpoint_count(const iwh_scenario* sc);
iwh_checkpoint iwh_scenario_checkpoint(const iwh_scenario* sc, int i);

/** The firmware name robot `robot_id` runs ("" for none); valid while the scenario lives. */
const char* iwh_scenario_robot_firmware(const iwh_scenario* sc, int robot_id);

/** The parameters robot `robot_id`'s firmware gets ("name=value,...": its configuration, then its
 *  waypoints and <Param>s), into out (cap bytes). Returns the length, or -1 (unknown robot, too
 *  long). The same string whether the firmware runs in-process or over the serial backend. */
int iwh_scenario_firmware_params(const iwh_scenario* sc, int robot_id, char* out, size_t cap);

/** The scripted joystick of robot `robot_id` at time t_us (0, 0 before any event). */
void iwh_scenario_joystick(const iwh_scenario* sc, int robot_id, uint64_t t_us, float* x, float* y);

typedef struct iwh_run_options {
  int override_seed; /* 1: use `seed` instead of the scenario's */
  uint64_t seed;
  int noise;         /* -1: as the scenario says; 0: every noise off; 1: on */
  int external_robot; /* a robot whose firmware runs elsewhere (over the bridge): not attached */
  int max_robots;     /* 0: room for the scenario's robots; more: for robots added later (a world
                         server's agents) */
} iwh_run_options;

/** A simulation of the scenario with its firmware attached (looked up by name in `table`). The
 *  caller owns the result (iwh_sim_destroy). */
iwh_sim* iwh_scenario_start(const iwh_scenario* sc, const iwh_firmware_entry* table, int n,
                            const iwh_run_options* opts, iws_error* err);
/** Applies the joystick events due at time t_us (call before each cycle). */
void iwh_scenario_script(const iwh_scenario* sc, iwh_sim* sim, uint64_t t_us);

#ifdef __cplusplus
}
#endif
#endif
