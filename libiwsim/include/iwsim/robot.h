/* SPDX-License-Identifier: MIT */
/* Robot definitions: the seed's wheelchair body (Table 4.3), motors, sensors (Table 4.4) and
 * encoders.
 *
 * Body: a rectangle. `width` is its length along the heading, `height` its size across (the track:
 * the wheels are `height` apart). The centre of movement (the robot's origin, on the wheel axis)
 * lies `com * width` behind the front edge and `(1 - com) * width` ahead of the rear edge, so the
 * corners in the robot frame (x forward, y left) are (com*W, +-H/2) and (-(1-com)*W, +-H/2)
 * (seed Table 4.1). Sensor positions and angles are in the robot frame. */
#ifndef IWSIM_ROBOT_H
#define IWSIM_ROBOT_H

#include "base.h"
#include "sensor.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum iws_robot_type {
  IWS_ROBOT_SIMULATED = 0, /* moved by the world from motor powers */
  IWS_ROBOT_REAL = 1,      /* takes the pose it is given; collisions reported, not prevented */
  IWS_ROBOT_DOOR = 2       /* moved like a Simulated robot (a door is a robot turning on a hinge) */
} iws_robot_type;

/* A body's outline. The seed's chairs are rectangles; Ciber-Rato's robots are discs. */
typedef enum iws_body_shape {
  IWS_BODY_RECTANGLE = 0, /* width along the heading, height across, COM as in Table 4.1 */
  IWS_BODY_DISC = 1       /* diameter `width`, centred on the centre of movement (com unused);
                             `height` is then only the wheel track */
} iws_body_shape;

/* How a proximity sensor finds its obstacle. */
typedef enum iws_sensor_geometry {
  IWS_GEOMETRY_CONE = 0,     /* the exact nearest point of anything inside the cone */
  IWS_GEOMETRY_CIBERRATO = 1 /* Ciber-Rato's: walls and rectangles by three rays (the axis and
                                both edges of the cone) and by their corners inside the cone;
                                discs exactly */
} iws_sensor_geometry;

#define IWS_MOTOR_MAX_POWER 0.15 /* motor powers are clamped to [-0.15, 0.15] */

typedef struct iws_proximity_def {
  int id;                    /* unique within the robot, >= 0 */
  double x, y;               /* m, robot frame: mounting point */
  double angle;              /* rad, robot frame: cone axis */
  double cone;               /* rad, full aperture in ]0, pi[ */
  iws_proximity_model model; /* output model (default: the Ciber-Rato IR preset) */
  iws_sensor_geometry geometry; /* default IWS_GEOMETRY_CONE */
} iws_proximity_def;

typedef struct iws_encoder_def {
  double wheel_radius;    /* m, > 0. Default 0.17 (assumed; the seed gives none) */
  int ticks_per_rev;      /* > 0. Default 1024 (assumed) */
  double slip_sd;         /* fraction, >= 0: each step's wheel travel is scaled by 1 + N(0, slip_sd).
                             Default 0 */
} iws_encoder_def;

/* Which of the non-proximity sensors a robot carries (iws_nav_def.sensors). A real chair often has
 * only its proximity sensors and encoders; leaving the others out also saves their noise draws. */
#define IWS_SENSE_COMPASS 1u
#define IWS_SENSE_GPS 2u
#define IWS_SENSE_BEACON 4u
#define IWS_SENSE_GROUND 8u
#define IWS_SENSE_ALL 15u

/** Which targets the ground sensor reports. */
typedef enum iws_ground_rule {
  IWS_GROUND_CENTRE = 0,     /* the seed's: the target's disc holds the centre of movement */
  IWS_GROUND_WHOLE_BODY = 1  /* Ciber-Rato's: the target's disc holds the whole body */
} iws_ground_rule;

typedef struct iws_nav_def {
  unsigned sensors;      /* IWS_SENSE_* bits. Default IWS_SENSE_ALL. Encoders are always on */
  double compass_noise;  /* rad, sigma. Default 2 deg (seed Table 3.1) */
  double gps_noise;      /* m, sigma of each GPS coordinate. Default 0.5 */
  double gps_dir_noise;  /* rad, sigma of the GPS heading. Default 5 deg */
  double beacon_noise;   /* rad, sigma. Default 2 deg */
  double beacon_aperture; /* rad, half aperture: beacons farther off the heading are not seen.
                             Default pi */
  double motor_noise;    /* fraction, sigma of a multiplicative factor on each motor output
                            (Ciber-Rato MotorsNoise / 100). Default 0 */
  iws_ground_rule ground_rule; /* Default IWS_GROUND_CENTRE */
} iws_nav_def;

typedef struct iws_robot_def {
  char name[IWS_MAX_NAME + 1];
  int id;                    /* >= 1; 0 asks the world for the lowest free id */
  iws_robot_type type;
  double width;              /* m, > 0, along the heading. Default 1.0 */
  double height;             /* m, > 0, across (wheel track). Default 1.0 */
  double com;                /* fraction in ]0, 1[. Default 0.5 */
  double x, y;               /* m, world frame: start position of the centre of movement */
  double dir;                /* rad, world frame: start heading */
  double max_speed;          /* m/s, > 0: speed at full power on both wheels. Default 0.5 */
  double acceleration_curve; /* in [0, 1[: motor filter out = (1-c)*in + c*out_prev. Default 0.5 */
  int sensor_count;          /* 0..IWS_MAX_SENSORS; 0 gives the seed's Table 4.5 defaults */
  iws_proximity_def sensors[IWS_MAX_SENSORS];
  iws_encoder_def encoder;
  iws_nav_def nav;
  iws_body_shape shape;      /* default IWS_BODY_RECTANGLE */
} iws_robot_def;

/** A definition with the seed's defaults (Table 4.3), no sensors (so Table 4.5 applies), pose 0. */
IWS_API iws_robot_def iws_robot_def_default(void);
/** The seed's prototype chair of Fig 5.12 (H 0.66, W 1.04, COM 0.81, MaxSpeed 0.5, curve 0.2,
 *  eight sensors, cone 60), with the given sensor model on all eight. */
IWS_API iws_robot_def iws_robot_def_prototype(iws_sensor_preset preset);
/** A sensor with the given preset's model and cone. */
IWS_API iws_proximity_def iws_proximity_def_preset(int id, double x, double y, double angle,
                                                   iws_sensor_preset preset);
/** Fills def->sensors with the Table 4.5 defaults for its body (4 sensors, Ciber-Rato IR, cone 60). */
IWS_API void iws_robot_def_default_sensors(iws_robot_def* def);

/** Checks every value and says which is wrong and why (COM outside ]0,1[, a curve of 1 that would
 *  never move, a cone outside ]0,180[ deg, duplicate sensor ids, ...). */
IWS_API iws_status iws_robot_def_check(const iws_robot_def* def, iws_error* err);

/** Parses a seed-style registration `<Robot Name Id Width Height COM X Y DIR Type MaxSpeed
 *  AccelerationCurve>` with `<IRSensor Id X Y Angle Cone [Model] [Noise]/>` children, in degrees
 *  and metres as in the seed. Accepts the seed's aliases (Heigth, COMass, CenterOfMovement,
 *  AccerelationCurve). Missing attributes keep their defaults; `has_pose` (optional) tells whether X
 *  and Y were given. iwsim's extensions: `Shape="Rectangle|Disc"` and
 *  `Ground="Centre|WholeBody"` on the robot, `Geometry="cone|ciberrato"` on a sensor. The result
 *  has passed iws_robot_def_check. */
IWS_API iws_status iws_robot_def_parse(const char* data, size_t len, const char* source,
                                       iws_robot_def* out, int* has_pose, iws_error* err);
IWS_API iws_status iws_robot_def_load(const char* path, iws_robot_def* out, int* has_pose,
                                      iws_error* err);


#ifdef __cplusplus
}
#endif
#endif
