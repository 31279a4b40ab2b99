/* SPDX-License-Identifier: MIT */
/* Proximity sensor output models and presets.
 *
 * A proximity sensor measures the exact minimum distance d (m) from its mounting point to any wall or
 * other body inside its cone (full aperture `cone`, rad, in ]0, pi[) and within `max_range`. The
 * output model turns d into the value a real part reports:
 *   - IWS_OUTPUT_DISTANCE:  value = d (m);
 *   - IWS_OUTPUT_CIBERRATO: value = 1/d, or 100 when d <= 0.01 (the Ciber-Rato IR model);
 *   - IWS_OUTPUT_CURVE:     value = the table curve_value interpolated linearly at d over
 *                           curve_distance (ascending, m), clamped to the first/last row.
 * Then, in this order: noise value += N(0, noise_sd) + value * N(0, noise_rel) (output units);
 * quantisation to a multiple of `quantum` (0 = off, round half away from zero); with probability
 * `dropout` the reading is lost and reports `no_return`.
 * Beyond max_range (nothing seen) the reading is IWS_PROX_NO_RETURN with value `no_return` and no
 * noise. Nearer than min_range it is IWS_PROX_TOO_CLOSE and reports the value at min_range. */
#ifndef IWSIM_SENSOR_H
#define IWSIM_SENSOR_H

#include "base.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum iws_output_kind {
  IWS_OUTPUT_DISTANCE = 0,
  IWS_OUTPUT_CIBERRATO = 1,
  IWS_OUTPUT_CURVE = 2
} iws_output_kind;

typedef struct iws_proximity_model {
  iws_output_kind kind;
  double min_range;  /* m, >= 0 */
  double max_range;  /* m, > min_range */
  double no_return;  /* output units: reported when nothing is in range or on dropout */
  double noise_sd;   /* output units, >= 0: additive Gaussian sigma */
  double noise_rel;  /* fraction, >= 0: multiplicative Gaussian sigma (value * N(0, noise_rel)) */
  double quantum;    /* output units, >= 0: quantisation step, 0 = none */
  double dropout;    /* probability in [0, 1] that a reading is lost */
  int curve_points;  /* rows used in the curve table (IWS_OUTPUT_CURVE), 2..IWS_MAX_CURVE_POINTS */
  double curve_distance[IWS_MAX_CURVE_POINTS]; /* m, strictly ascending */
  double curve_value[IWS_MAX_CURVE_POINTS];    /* output units */
} iws_proximity_model;

typedef enum iws_sensor_preset {
  IWS_PRESET_CIBERRATO_IR = 0, /* 1/d, sigma 0.1, quantum 0.1 (seed Table 3.1); cone 60 deg */
  IWS_PRESET_SRF08 = 1,        /* sonar, metres, 0.03..6.0 m, 1 cm steps, no echo = 0; cone 55 deg */
  IWS_PRESET_HCSR04 = 2,       /* sonar, metres, 0.02..4.0 m, sigma 0.015 m, no echo = 0; cone 30 */
  IWS_PRESET_GP2D12 = 3,       /* Sharp IR, raw 10-bit ADC counts 52/d + 12, 0.10..0.80 m; cone 10 */
  IWS_PRESET_DISTANCE = 4,     /* ideal: metres, 0..10 m, no noise, no return = -1; cone 60 */
  IWS_PRESET_COUNT = 5
} iws_sensor_preset;

/** The model of a preset (noise included; iws_world_def.noise = 0 switches all noise off). */
IWS_API iws_proximity_model iws_proximity_model_preset(iws_sensor_preset preset);
/** The preset's typical full cone aperture, rad. */
IWS_API double iws_sensor_preset_cone(iws_sensor_preset preset);
/** Lower-case name ("ciberrato-ir", "srf08", "hc-sr04", "gp2d12", "distance"), static. */
IWS_API const char* iws_sensor_preset_name(iws_sensor_preset preset);
/** The preset with that name; -1 if none. */
IWS_API int iws_sensor_preset_from_name(const char* name);

/** The noise-free output of `model` for a true distance d (m) inside its range. */
IWS_API double iws_proximity_model_output(const iws_proximity_model* model, double d);

/** Checks a model's ranges and table; IWS_OK or IWS_ERR_VALUE with the reason in err. */
IWS_API iws_status iws_proximity_model_check(const iws_proximity_model* model, iws_error* err);

#ifdef __cplusplus
}
#endif
#endif
