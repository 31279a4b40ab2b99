/* SPDX-License-Identifier: MIT */
/* Maps: Ciber-Rato / Intellwheels Lab files, Grid files and Parameters files.
 *
 * Units: metres for lengths and positions, radians for angles inside the API. Files use metres and
 * degrees (Grid Dir). World frame: x right, y up, angles counter-clockwise from +x; the lab spans
 * [0, width] x [0, height] and its outer limits are walls.
 *
 * Loading: every loader refuses a file larger than IWS_MAX_FILE_BYTES, a DOCTYPE (entities are never
 * expanded), malformed XML, a root of another kind, missing or non-numeric attributes, NaN or
 * infinity, negative sizes and walls of fewer than 3 corners; the message is
 * "FILE:LINE:COL: what is wrong", and nothing is returned. */
#ifndef IWSIM_MAP_H
#define IWSIM_MAP_H

#include "base.h"

#ifdef __cplusplus
extern "C" {
#endif

/** An immutable-once-built lab: size, walls, beacons, targets. Owned by the caller; a world copies
 *  what it needs at creation, so a map may be destroyed after iws_world_create. */
typedef struct iws_map iws_map;

typedef struct iws_beacon {
  double x, y;   /* m, world frame */
  double height; /* m; walls at least this tall hide the beacon */
} iws_beacon;

typedef struct iws_target {
  double x, y;   /* m, world frame */
  double radius; /* m; the ground sensor reports a target when the robot's centre (or its whole
                    body, by the robot's ground rule) is within it */
} iws_target;

/** An empty map of the given size (m, both > 0) with only its outer limits. NULL on bad sizes or
 *  out of memory (err says which). */
IWS_API iws_map* iws_map_create(const char* name, double width, double height, iws_error* err);
IWS_API void iws_map_destroy(iws_map* map);

/** Adds a wall polygon of n >= 3 corners (m), concave allowed, either orientation, of the given
 *  height (m, >= 0). The corners are copied. */
IWS_API iws_status iws_map_add_wall(iws_map* map, double height, const iws_vec2* corners, int n,
                                    iws_error* err);
/** Adds an axis-aligned box [x0,x1] x [y0,y1] (m) as a wall of the given height. */
IWS_API iws_status iws_map_add_box(iws_map* map, double height, double x0, double y0, double x1,
                                   double y1, iws_error* err);
IWS_API iws_status iws_map_add_beacon(iws_map* map, iws_beacon beacon, iws_error* err);
IWS_API iws_status iws_map_add_target(iws_map* map, iws_target target, iws_error* err);

/** Loads a Lab file (wall polygons and/or `Row Pos Pattern` rows). *out is set only on success. */
IWS_API iws_status iws_map_load_lab(const char* path, iws_map** out, iws_error* err);
/** The same from a buffer; `source` names it in messages (e.g. "<datagram>"). */
IWS_API iws_status iws_map_load_lab_buffer(const char* data, size_t len, const char* source,
                                           iws_map** out, iws_error* err);

IWS_API const char* iws_map_name(const iws_map* map); /* valid while the map lives */
IWS_API double iws_map_width(const iws_map* map);     /* m */
IWS_API double iws_map_height(const iws_map* map);    /* m */
IWS_API int iws_map_wall_count(const iws_map* map);   /* excluding the outer limits */
/** Wall i's height (m) and corner count; corners (m) are copied into out[0..min(n, cap)). Returns
 *  the corner count, or -1 for a bad index. Row-format walls are returned as their rectangles. */
IWS_API int iws_map_wall(const iws_map* map, int i, double* height, iws_vec2* out, int cap);
IWS_API int iws_map_beacon_count(const iws_map* map);
IWS_API iws_beacon iws_map_beacon(const iws_map* map, int i);
IWS_API int iws_map_target_count(const iws_map* map);
IWS_API iws_target iws_map_target(const iws_map* map, int i);

/* ---- Grid files: start positions ---- */

typedef struct iws_grid_position {
  double x, y; /* m, world frame */
  double dir;  /* rad, as written in the file converted from degrees (not normalised) */
} iws_grid_position;

#define IWS_MAX_GRID_POSITIONS 256
typedef struct iws_grid {
  int count;
  iws_grid_position positions[IWS_MAX_GRID_POSITIONS];
} iws_grid;

IWS_API iws_status iws_grid_load(const char* path, iws_grid* out, iws_error* err);
IWS_API iws_status iws_grid_load_buffer(const char* data, size_t len, const char* source,
                                        iws_grid* out, iws_error* err);

/* ---- Parameters files (Ciber-Rato simulation parameters) ---- */

typedef struct iws_params {
  int sim_time;              /* cycles; 0 = untimed. Default 1800 */
  int cycle_time_ms;         /* ms. Default 50 */
  int key_time;              /* Default 1350 */
  double compass_noise;      /* deg (sigma). Default 2 */
  double beacon_noise;       /* deg (sigma). Default 2 */
  double obstacle_noise;     /* IR value units (sigma). Default 0.1 */
  double motors_noise;       /* percent (sigma of a multiplicative factor). Default 1.5 */
  int gps;                   /* 0/1. Default 0 */
  double gps_lin_noise;      /* m (sigma). Default 0.5 */
  double gps_dir_noise;      /* deg (sigma). Default 5 */
  int beacon_sensor;         /* 0/1. Default 0 */
  int compass_sensor;        /* 0/1. Default 1 */
  int score_sensor;          /* 0/1. Default 0 */
  int n_requests_per_cycle;  /* Default 0 */
  int obstacle_requestable, beacon_requestable, ground_requestable, compass_requestable,
      collision_requestable; /* 0/1. Default 0 */
  int obstacle_latency, beacon_latency, ground_latency, compass_latency,
      collision_latency;     /* cycles. Default 0 */
  double beacon_aperture;    /* rad (half aperture). Default pi */
  int return_time_penalty, arrival_time_penalty, collision_wall_penalty, collision_robot_penalty,
      target_reward, home_reward;
  char lab[256];             /* Lab path named in the file, or "" */
  char grid[256];            /* Grid path named in the file, or "" */
} iws_params;

IWS_API iws_params iws_params_default(void);
/** Loads a Parameters file over `out`'s current values (attributes missing from the file keep
 *  them, as Ciber-Rato does); start from iws_params_default(). */
IWS_API iws_status iws_params_load(const char* path, iws_params* out, iws_error* err);
IWS_API iws_status iws_params_load_buffer(const char* data, size_t len, const char* source,
                                          iws_params* out, iws_error* err);

/* ---- Any of the three ---- */

typedef enum iws_file_kind {
  IWS_FILE_UNKNOWN = 0,
  IWS_FILE_LAB = 1,
  IWS_FILE_GRID = 2,
  IWS_FILE_PARAMS = 3
} iws_file_kind;

/** The kind of a file by its root element (Lab, Grid, Parameters), after checking it is well-formed
 *  XML; IWS_FILE_UNKNOWN with err set otherwise. */
IWS_API iws_file_kind iws_file_detect(const char* path, iws_error* err);
IWS_API const char* iws_file_kind_name(iws_file_kind kind); /* "lab", "grid", "parameters" */

#ifdef __cplusplus
}
#endif
#endif
