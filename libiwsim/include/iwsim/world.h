/* SPDX-License-Identifier: MIT */
/* The world: a map, robots, and the deterministic fixed-step simulation.
 *
 * Model and state are separate: the map, the definition and the robots' definitions are fixed once
 * added; iws_world_step() changes only the state. A step takes no time argument: it advances by
 * def.dt. Nothing reads a clock. The same definition, seed and inputs give a bit-identical
 * iws_world_hash() on every run, with every supported compiler and optimisation level.
 *
 * One step:
 *   1. motors: each wheel's output follows out = (1-c)*in + c*out_prev, in clamped to +-0.15;
 *   2. next poses for every Simulated/Door robot (explicit Euler, v = MaxSpeed*(oL+oR)/0.3,
 *      omega = (vR-vL)/Height); Real robots take the pose set with iws_world_set_pose;
 *   3. collisions: a Simulated/Door move is not made when its next body would touch a wall, the
 *      lab's limits, or another body at its current or next pose (all robots move simultaneously,
 *      so the order robots were added never matters); Real robots always move, their contacts are
 *      reported;
 *   4. sensors from the new poses; messages said before the step are delivered.
 *
 * No heap allocation happens inside iws_world_step, iws_world_set_*, or any query. Robots are
 * addressed by id; every per-robot array is kept in ascending id order. */
#ifndef IWSIM_WORLD_H
#define IWSIM_WORLD_H

#include "base.h"
#include "map.h"
#include "robot.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct iws_world iws_world;

typedef struct iws_world_def {
  double dt;             /* s, > 0: the fixed step. Default 0.1 (the seed's cycle) */
  uint64_t seed;         /* seeds every noise stream. Default 1 */
  int noise;             /* 1: noise as each sensor defines it; 0: every noise off. Default 1 */
  double message_range;  /* m: a message reaches robots whose centre is within it. Default 8 */
  int max_robots;        /* capacity, fixed at creation, 1..IWS_MAX_ROBOTS. Default 64 */
  double cell_size;      /* m, > 0: spatial index cell, a hint: doubled as needed to keep the
                            index under 2^20 cells. Results never depend on it. Default 2 */
  int threads;           /* threads a step runs on, 1..IWS_MAX_THREADS, started with the world.
                            Results, the state hash included, are the same for every count.
                            Default 1 */
} iws_world_def;

#define IWS_MAX_THREADS 64

IWS_API iws_world_def iws_world_def_default(void);

/** Builds a world over a copy of `map` (the map can be destroyed afterwards). *out only on success. */
IWS_API iws_status iws_world_create(const iws_world_def* def, const iws_map* map, iws_world** out,
                                    iws_error* err);
IWS_API void iws_world_destroy(iws_world* world);

/** Adds a robot (the definition is checked and copied; sensor_count 0 gets Table 4.5's defaults).
 *  id 0 takes the lowest free id. Refused: a taken id, a full world, a bad definition. Its start
 *  pose is def->x, y, dir; a start pose that touches something is allowed and reported as a
 *  collision in the next step. */
IWS_API iws_status iws_world_add_robot(iws_world* world, const iws_robot_def* def, int* out_id,
                                       iws_error* err);
/** Adds n robots at once, all or none: every definition is checked first (and the ids together:
 *  none taken, none twice), then all are added; out_ids (may be NULL) gets their ids. Adding
 *  costs amortised constant time per robot when ids are 0 or ascending past the world's. */
IWS_API iws_status iws_world_add_robots(iws_world* world, const iws_robot_def* defs, int n,
                                        int* out_ids, iws_error* err);
IWS_API iws_status iws_world_remove_robot(iws_world* world, int id);
IWS_API int iws_world_robot_count(const iws_world* world);
/** Ids of the robots in ascending order; returns the count (writes at most cap). */
IWS_API int iws_world_robot_ids(const iws_world* world, int* ids, int cap);
/** The definition a robot was added with (sensors filled in), or NULL; valid until it is removed. */
IWS_API const iws_robot_def* iws_world_robot_def(const iws_world* world, int id);

/** Motor powers for the next steps (clamped to +-0.15; they stay until changed). */
IWS_API iws_status iws_world_set_motors(iws_world* world, int id, double left, double right);
/** The pose a Real robot takes at the next step: m, m, rad. */
IWS_API iws_status iws_world_set_pose(iws_world* world, int id, double x, double y, double dir);
/** hold 1: the robot keeps its pose from the next step on, until released with 0. Its motors go
 *  on following their commands (their outputs still filter), its sensors still read, and it is
 *  still an obstacle; a Real robot's given pose is ignored while held. Ciber-Rato's referee
 *  freezes a robot so when it has finished. */
IWS_API iws_status iws_world_hold(iws_world* world, int id, int hold);
/** Places any robot at a pose now (a teleport outside the step, e.g. for tests and scenarios);
 *  resets its motor outputs. */
IWS_API iws_status iws_world_place(iws_world* world, int id, double x, double y, double dir);
/** A message (1..IWS_MESSAGE_MAX_SEND bytes) broadcast during the next step; a later one in the
 *  same step replaces it. */
IWS_API iws_status iws_world_say(iws_world* world, int id, const void* text, size_t len);

/** Advances the world by def.dt. Never fails, never allocates. */
IWS_API void iws_world_step(iws_world* world);
/** Reads every robot's sensors at its current pose without a step: nothing moves, time does not
 *  advance, motors are untouched (a server sends live readings while stopped, as Ciber-Rato's
 *  does). The noise is drawn from copies of the robots' streams, so what follows is the same
 *  whether or not, and however often, the world was sensed: two senses in a row read alike. */
IWS_API void iws_world_sense(iws_world* world);

typedef enum iws_proximity_status {
  IWS_PROX_OK = 0,
  IWS_PROX_NO_RETURN = 1, /* nothing within max_range in the cone */
  IWS_PROX_TOO_CLOSE = 2, /* nearer than min_range; value is that at min_range */
  IWS_PROX_DROPOUT = 3    /* a reading lost to the dropout probability */
} iws_proximity_status;

typedef struct iws_proximity_reading {
  int id;                      /* the sensor's id */
  iws_proximity_status status;
  double value;                /* output units of the sensor's model, with noise */
  double distance;             /* m: the true minimum distance in the cone, or -1 when nothing is
                                  within max_range (ground truth, no noise) */
} iws_proximity_reading;

/* Bits of iws_robot_state::contact. A Ciber-Rato referee charges a wall and a robot differently. */
enum {
  IWS_CONTACT_WALL = 1, /* a wall or the lab's outer limits */
  IWS_CONTACT_BODY = 2  /* another robot's body (a door leaf, a Real chair, a placed box) */
};

typedef struct iws_robot_state {
  int id;
  iws_robot_type type;
  double x, y, dir;            /* m, m, rad in ]-pi, pi]: pose of the centre of movement */
  double v, omega;             /* m/s, rad/s: the speeds of the last step's attempted move */
  double motor_in[2];          /* power commanded, left/right, in [-0.15, 0.15] */
  double motor_out[2];         /* power output after the acceleration curve, left/right */
  int collision;               /* 1 when the last step's move touched something */
  int contact;                 /* what it touched: IWS_CONTACT_* bits, 0 when collision is 0 */
  uint32_t collisions;         /* contacts so far (rising edges of `collision`) */
  double path_length;          /* m travelled by the centre of movement */
  int64_t encoder_ticks[2];    /* left/right, cumulative */
  double compass;              /* rad, with noise */
  double gps_x, gps_y, gps_dir; /* m, m, rad, with noise */
  int beacon_count;            /* how many entries of beacon_visible/beacon_angle are used (<= 8) */
  int beacon_visible[8];       /* 1 when beacon i is in sight */
  double beacon_angle[8];      /* rad, relative to the heading, with noise (when visible) */
  int ground;                  /* index of the last target whose disc holds the robot (its
                                  centre, or its whole body: iws_nav_def.ground_rule), or -1 */
  int proximity_count;
  iws_proximity_reading proximity[IWS_MAX_SENSORS];
} iws_robot_state;

/** A robot's state after the last step; NULL for an unknown id. Valid until the next call that
 *  changes the world (step, add, remove, restore); do not store. */
IWS_API const iws_robot_state* iws_world_robot_state(const iws_world* world, int id);

typedef struct iws_message {
  int from;              /* sender id */
  uint16_t length;       /* bytes */
  const char* text;      /* not NUL-terminated; valid until the next step */
} iws_message;

/** Messages received in the last step, in ascending sender id; returns the count (at most cap are
 *  written). At most IWS_MESSAGE_MAX_RECEIVE bytes are received per step; later ones are dropped
 *  and counted. */
IWS_API int iws_world_messages(const iws_world* world, int id, iws_message* out, int cap);

/** Whether a body of `def`'s size at pose (x, y, dir) (m, m, rad) would be free of the walls, the
 *  lab's limits and every robot's current body: 1 free, 0 touching, -1 on bad arguments. For
 *  placing robots; it is not used by the step. */
IWS_API int iws_world_pose_is_free(const iws_world* world, const iws_robot_def* def, double x,
                                   double y, double dir);
/** Whether robot `id`'s body at pose (x, y, dir) (m, m, rad) would be free of the walls, the lab's
 *  limits and every other robot's current body (its own is not counted): 1 free, 0 touching, -1
 *  on bad arguments or an unknown id. For moving a robot with iws_world_place. */
IWS_API int iws_world_pose_is_free_for(const iws_world* world, int id, double x, double y,
                                       double dir);

/** Corner k (0..3, seed Table 4.1 order) of robot `id`'s body in the world frame, m (for a disc,
 *  of the square around it). */
IWS_API iws_status iws_world_robot_corners(const iws_world* world, int id, iws_vec2 out[4]);

typedef struct iws_world_counters {
  uint64_t steps;              /* steps taken */
  uint64_t blocked_moves;      /* Simulated/Door moves refused for a collision */
  uint64_t real_contacts;      /* steps in which a Real robot's given pose touched something */
  uint64_t messages_sent, messages_delivered, messages_dropped;
} iws_world_counters;

IWS_API iws_world_counters iws_world_get_counters(const iws_world* world);
IWS_API double iws_world_time(const iws_world* world); /* s: steps * dt */
IWS_API const iws_world_def* iws_world_get_def(const iws_world* world);

/** A 64-bit hash of the whole state (poses, motors, noise generators, counters, readings), in id
 *  order. Equal hashes mean equal states bit for bit (up to hash collisions). */
IWS_API uint64_t iws_world_hash(const iws_world* world);

/** Snapshot of the whole state into buf; returns the bytes needed (write happens only when cap is
 *  enough). A snapshot restores only into a world with the same robots (ids and definitions: body,
 *  sensors, encoders, navigation sensors and their noise; not the start pose) and the same snapshot
 *  format; otherwise IWS_ERR_STATE and the world is left unchanged. */
IWS_API size_t iws_world_snapshot(const iws_world* world, void* buf, size_t cap);
IWS_API iws_status iws_world_restore(iws_world* world, const void* buf, size_t len, iws_error* err);

#ifdef __cplusplus
}
#endif
#endif
