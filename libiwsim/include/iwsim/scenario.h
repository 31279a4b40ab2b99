/* SPDX-License-Identifier: MIT */
/* Scenarios: a map, plus the robots (each may name the firmware that drives it), obstacles the map
 * does not have, checkpoints, joystick scripts, what passing means, declared faults, the seed,
 * noise and a time limit. The format is documented in maps/scenarios/README.md. Loading refuses
 * bad input with "FILE:LINE:COL: what is wrong".
 *
 * This is the file format and the world it describes; running firmware on it is the HAL's
 * (iwhal/scenario.h). Ownership: a scenario owns its map and every string it returns; all are
 * valid until iws_scenario_destroy. */
#ifndef IWSIM_SCENARIO_H
#define IWSIM_SCENARIO_H

#include <stddef.h>
#include <stdint.h>

#include "base.h"
#include "map.h"
#include "world.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct iws_scenario iws_scenario;

#define IWS_MAX_CHECKPOINTS 1024 /* checkpoints of one scenario */
#define IWS_MAX_FAULTS 256       /* faults of one scenario, declared and added together */

typedef struct iws_checkpoint {
  double x, y;   /* m, world frame */
  double radius; /* m: reached when a robot's centre is within it */
} iws_checkpoint;

/** What passing means for a robot (<Pass>; a robot's own <Pass> overrides the scenario's). */
typedef struct iws_pass_rule {
  int max_collisions; /* at most this many collisions (default 0) */
  int reach_all;      /* 1: every checkpoint reached, in order (default 1); a door is never
                         asked to reach checkpoints */
  double within;      /* s: the last checkpoint reached by then (default: the time limit) */
} iws_pass_rule;

typedef enum iws_fault_kind {
  IWS_FAULT_STUCK = 1,         /* a proximity channel reads `value` (mm or counts) */
  IWS_FAULT_DROPOUT = 2,       /* a proximity channel reports no echo */
  IWS_FAULT_NOISE = 3,         /* Gaussian noise of deviation `value` (mm or counts) is added */
  IWS_FAULT_ENCODER_SLIP = 4,  /* a wheel's encoder loses the fraction `value` of its ticks */
  IWS_FAULT_WEAK_MOTOR = 5,    /* a wheel's motor delivers the fraction `value` of its command */
  IWS_FAULT_FRAME_LOSS = 6,    /* (iwbridge) each board frame is lost with probability `value` */
  IWS_FAULT_FRAME_CORRUPT = 7, /* (iwbridge) each board frame has a byte flipped with probability
                                  `value` (the receiver's CRC check drops it) */
  IWS_FAULT_BOARD_SILENT = 8   /* (iwbridge) the boards send nothing */
} iws_fault_kind;

/** A fault, active while from <= t < to (simulation time, s). */
typedef struct iws_fault {
  iws_fault_kind kind;
  int robot;   /* robot id */
  int channel; /* proximity channel (STUCK, DROPOUT, NOISE); wheel 0 left, 1 right, -1 both
                  (ENCODER_SLIP, WEAK_MOTOR); unused otherwise */
  double value;
  double from, to; /* s; to = INFINITY: to the end */
} iws_fault;

IWS_API iws_scenario* iws_scenario_load(const char* path, iws_error* err);
/** A scenario from memory (`len` bytes, at most IWS_MAX_FILE_BYTES); `source` names it in
 *  messages; a relative Map is looked for in `base_dir` (NULL: the working directory). */
IWS_API iws_scenario* iws_scenario_load_buffer(const char* data, size_t len, const char* source,
                                               const char* base_dir, iws_error* err);
IWS_API void iws_scenario_destroy(iws_scenario* sc);

IWS_API const char* iws_scenario_name(const iws_scenario* sc);
/** The scenario's map, its obstacles included. */
IWS_API const iws_map* iws_scenario_map(const iws_scenario* sc);
IWS_API double iws_scenario_time_limit(const iws_scenario* sc); /* s */
IWS_API double iws_scenario_cycle_time(const iws_scenario* sc); /* s */
IWS_API uint64_t iws_scenario_seed(const iws_scenario* sc);
IWS_API int iws_scenario_checkpoint_count(const iws_scenario* sc);
IWS_API iws_checkpoint iws_scenario_checkpoint(const iws_scenario* sc, int i);

/** Robots in file order: how many, and the id of the i-th. */
IWS_API int iws_scenario_robot_count(const iws_scenario* sc);
IWS_API int iws_scenario_robot_id(const iws_scenario* sc, int i);
/** The firmware name robot `robot_id` runs ("" for none). */
IWS_API const char* iws_scenario_robot_firmware(const iws_scenario* sc, int robot_id);
/** FILE:LINE:COL of robot `robot_id`'s Firmware attribute ("" for none), for messages. */
IWS_API const char* iws_scenario_robot_firmware_at(const iws_scenario* sc, int robot_id);
/** The pass rule for robot `robot_id` (its own <Pass>, else the scenario's, else the defaults). */
IWS_API iws_pass_rule iws_scenario_pass_rule(const iws_scenario* sc, int robot_id);

/** The parameters robot `robot_id`'s firmware gets ("name=value,...": its configuration, then its
 *  waypoints and <Param>s), into out (cap bytes). Returns the length, or -1 (unknown robot, too
 *  long). The same string whether the firmware runs in-process or over the serial backend. */
IWS_API int iws_scenario_firmware_params(const iws_scenario* sc, int robot_id, char* out, size_t cap);

/** The scripted joystick of robot `robot_id` at time t_us (0, 0 before any event). Returns 1 when
 *  an event at or before t_us set it, 0 when the robot has none yet. */
IWS_API int iws_scenario_joystick(const iws_scenario* sc, int robot_id, uint64_t t_us, float* x,
                                  float* y);

/** Declared faults (<Fault>), then those added with iws_scenario_add_fault, in that order. */
IWS_API int iws_scenario_fault_count(const iws_scenario* sc);
IWS_API iws_fault iws_scenario_fault(const iws_scenario* sc, int i);
/** Adds a fault written as "kind=stuck,robot=1,channel=0,value=500,from=10,to=20" (the <Fault>
 *  attributes in lower case; see maps/scenarios/README.md). `source` names it in messages
 *  (e.g. "--fault"). */
IWS_API iws_status iws_scenario_add_fault(iws_scenario* sc, const char* text, const char* source,
                                          iws_error* err);
IWS_API const char* iws_fault_kind_name(iws_fault_kind kind); /* "stuck", "dropout", ... */

typedef struct iws_scenario_world_options {
  int override_seed; /* 1: use `seed` instead of the scenario's */
  uint64_t seed;
  int noise;      /* -1: as the scenario says; 0: every noise off; 1: on */
  int max_robots; /* 0: room for the scenario's robots; more: for robots added later */
} iws_scenario_world_options;

/** A world of the scenario's map and robots (no firmware), owned by the caller. `opts` may be
 *  NULL. */
IWS_API iws_status iws_scenario_create_world(const iws_scenario* sc,
                                             const iws_scenario_world_options* opts,
                                             iws_world** out, iws_error* err);

#ifdef __cplusplus
}
#endif
#endif
