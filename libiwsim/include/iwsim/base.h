/* SPDX-License-Identifier: MIT */
/* iwsim base: export macro, version, status codes and the caller-owned error buffer.
 *
 * Error channels (never mixed):
 *  - fallible calls (loading a file, adding a robot) return an iws_status and, when the caller
 *    passes an iws_error, fill it with a readable message ("FILE:LINE:COL: what is wrong" for files);
 *  - trouble inside a step never fails the step: it is counted in the state (iws_world_counters);
 *  - programming errors (NULL world, unknown id) return IWS_ERR_ARGUMENT and change nothing. */
#ifndef IWSIM_BASE_H
#define IWSIM_BASE_H

#include <stdarg.h>

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32) && defined(IWSIM_SHARED)
#  ifdef IWSIM_BUILDING
#    define IWS_API __declspec(dllexport)
#  else
#    define IWS_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__)
#  define IWS_API __attribute__((visibility("default")))
#else
#  define IWS_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define IWS_VERSION_MAJOR 0
#define IWS_VERSION_MINOR 1
#define IWS_VERSION_PATCH 0

/** The library's version as "MAJOR.MINOR.PATCH"; a static string. */
IWS_API const char* iws_version(void);

typedef enum iws_status {
  IWS_OK = 0,
  IWS_ERR_ARGUMENT = 1, /* a NULL pointer, an unknown robot id, a buffer too small */
  IWS_ERR_IO = 2,       /* a file could not be opened or read */
  IWS_ERR_PARSE = 3,    /* malformed XML, or a document of the wrong kind */
  IWS_ERR_VALUE = 4,    /* a value out of its range (the message names it and the range) */
  IWS_ERR_LIMIT = 5,    /* a stated limit was exceeded (file size, robots, sensors, corners) */
  IWS_ERR_STATE = 6,    /* a snapshot that does not match this world's layout or version */
  IWS_ERR_MEMORY = 7    /* allocation failed while building (never inside a step) */
} iws_status;

/** A short name for a status ("ok", "parse error", ...); a static string. */
IWS_API const char* iws_status_name(iws_status status);

/** Caller-owned error buffer. Fallible calls write a NUL-terminated message into it when they fail
 *  (and leave it untouched on success). Passing NULL for an iws_error* is always allowed. */
typedef struct iws_error {
  iws_status status;
  char message[512];
} iws_error;

/** Fills `err` (if not NULL) with `status` and a printf-style message, for programs and libraries
 *  built on iwsim that report errors the same way; returns `status`. */
IWS_API iws_status iws_error_set(iws_error* err, iws_status status, const char* fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/** iws_error_set with a va_list. */
IWS_API iws_status iws_error_vset(iws_error* err, iws_status status, const char* fmt, va_list ap);

/** A point or vector in the plane, m. */
typedef struct iws_vec2 {
  double x, y;
} iws_vec2;

/** Size limits, stated once. Files larger than IWS_MAX_FILE_BYTES are refused unread. */
#define IWS_MAX_FILE_BYTES (4u * 1024u * 1024u)
#define IWS_MAX_SENSORS 32          /* proximity sensors per robot */
#define IWS_MAX_ROBOTS 1048576      /* robots in one world, and the largest robot Id: at about
                                       24 KB a robot, 2^20 robots need some 25 GB */
#define IWS_MAX_NAME 20             /* robot and map name length, characters, excluding the NUL */
#define IWS_MAX_CORNERS 4096        /* corners of one wall */
#define IWS_MAX_MAP_CORNERS 262144  /* corners of all a map's walls together */
#define IWS_MAX_LAB_SIZE 1e6        /* m: largest lab width or height */
#define IWS_MAX_COORD 1e7           /* m: largest |coordinate| of a pose, a beacon, a target; a
                                       wall corner lies within its lab's size of the lab */
#define IWS_MAX_BODY_SIZE 1e3       /* m: largest body Width or Height, or sensor offset */
#define IWS_MAX_RANGE 1e4           /* m: largest proximity sensor MaxRange */
#define IWS_MAX_SPEED 100.0         /* m/s: largest MaxSpeed */
#define IWS_MIN_WHEEL_RADIUS 1e-3   /* m: encoder wheel radius in [1e-3, 10] */
#define IWS_MAX_WHEEL_RADIUS 10.0
#define IWS_MAX_CURVE_POINTS 16     /* rows of a characteristic-curve table */
#define IWS_MESSAGE_MAX_SEND 100    /* bytes in one robot-to-robot message */
#define IWS_MESSAGE_MAX_RECEIVE 400 /* bytes a robot receives in one step */

#ifdef __cplusplus
}
#endif
#endif
