// SPDX-License-Identifier: MIT
// Proximity output models and the presets of real parts (see ../../shared notes in docs).
#include <cmath>
#include <cstring>

#include "enum_value.hpp"
#include "error.hpp"
#include "iwsim/sensor.h"

using iws::deg2rad;
using iws::fail;

namespace {

iws_proximity_model blank(iws_output_kind kind, double min_r, double max_r, double no_return) {
  iws_proximity_model m;
  std::memset(&m, 0, sizeof m);
  m.kind = kind;
  m.min_range = min_r;
  m.max_range = max_r;
  m.no_return = no_return;
  return m;
}

const char* const kNames[IWS_PRESET_COUNT] = {"ciberrato-ir", "srf08", "hc-sr04", "gp2d12",
                                              "distance"};
const double kConesDeg[IWS_PRESET_COUNT] = {60, 55, 30, 10, 60};

}  // namespace

extern "C" {

iws_proximity_model iws_proximity_model_preset(iws_sensor_preset preset) {
  switch (preset) {
    case IWS_PRESET_SRF08: {
      // Devantech SRF08: ranges reported in cm; 3 cm to 6 m at the driver's default gain; 0 when
      // no echo came back. Noise: 1 cm sigma (assumed; the data sheet gives none).
      iws_proximity_model m = blank(IWS_OUTPUT_DISTANCE, 0.03, 6.0, 0.0);
      m.noise_sd = 0.01;
      m.quantum = 0.01;
      return m;
    }
    case IWS_PRESET_HCSR04: {
      // HC-SR04: 2 cm to 4 m, 3 mm resolution; sigma 1.5 cm as simulator reviewers advise.
      iws_proximity_model m = blank(IWS_OUTPUT_DISTANCE, 0.02, 4.0, 0.0);
      m.noise_sd = 0.015;
      m.quantum = 0.003;
      return m;
    }
    case IWS_PRESET_GP2D12: {
      // Sharp GP2D12 on a 10-bit ADC: raw = 52/d + 12 over 0.10..0.80 m (d in m); below 40
      // counts a reading means nothing in range. Sigma 2 counts (assumed).
      iws_proximity_model m = blank(IWS_OUTPUT_CURVE, 0.10, 0.80, 40.0);
      m.noise_sd = 2.0;
      m.quantum = 1.0;
      m.curve_points = IWS_MAX_CURVE_POINTS;
      for (int i = 0; i < IWS_MAX_CURVE_POINTS; ++i) {
        // Rows evenly spaced in 1/d, where the curve is straight.
        double inv0 = 1.0 / 0.10, inv1 = 1.0 / 0.80;
        double inv = inv0 + (inv1 - inv0) * i / (IWS_MAX_CURVE_POINTS - 1);
        m.curve_distance[i] = 1.0 / inv;
        m.curve_value[i] = 52.0 * inv + 12.0;
      }
      m.curve_distance[0] = 0.10;
      m.curve_distance[IWS_MAX_CURVE_POINTS - 1] = 0.80;
      return m;
    }
    case IWS_PRESET_DISTANCE:
      return blank(IWS_OUTPUT_DISTANCE, 0.0, 10.0, -1.0);
    case IWS_PRESET_CIBERRATO_IR:
    default: {
      // Ciber-Rato IR (seed Table 3.1): 1/d, 100 when d <= 0.01, sigma 0.1, resolution 0.1.
      // Beyond 20 m the ideal value (< 0.05) already rounds to 0, so 20 m is its range here.
      iws_proximity_model m = blank(IWS_OUTPUT_CIBERRATO, 0.0, 20.0, 0.0);
      m.noise_sd = 0.1;
      m.quantum = 0.1;
      return m;
    }
  }
}

double iws_sensor_preset_cone(iws_sensor_preset p) {
  return deg2rad(kConesDeg[(unsigned)p < IWS_PRESET_COUNT ? p : 0]);
}

const char* iws_sensor_preset_name(iws_sensor_preset p) {
  return (unsigned)p < IWS_PRESET_COUNT ? kNames[p] : "unknown";
}

int iws_sensor_preset_from_name(const char* name) {
  if (!name) return -1;
  for (int i = 0; i < IWS_PRESET_COUNT; ++i)
    if (!std::strcmp(name, kNames[i])) return i;
  return -1;
}

double iws_proximity_model_output(const iws_proximity_model* m, double d) {
  switch (m->kind) {
    case IWS_OUTPUT_CIBERRATO:
      return d <= 0.01 ? 100.0 : 1.0 / d;
    case IWS_OUTPUT_CURVE: {
      const int n = m->curve_points;
      if (n < 1) return m->no_return;
      if (d <= m->curve_distance[0]) return m->curve_value[0];
      for (int i = 1; i < n; ++i)
        if (d <= m->curve_distance[i]) {
          double d0 = m->curve_distance[i - 1], d1 = m->curve_distance[i];
          double t = (d - d0) / (d1 - d0);
          return m->curve_value[i - 1] + t * (m->curve_value[i] - m->curve_value[i - 1]);
        }
      return m->curve_value[n - 1];
    }
    case IWS_OUTPUT_DISTANCE:
    default:
      return d;
  }
}

iws_status iws_proximity_model_check(const iws_proximity_model* m, iws_error* err) {
  if (!m) return fail(err, IWS_ERR_ARGUMENT, "sensor model is NULL");
  const int kind = iws::enum_value(m->kind);
  if (kind != IWS_OUTPUT_DISTANCE && kind != IWS_OUTPUT_CIBERRATO && kind != IWS_OUTPUT_CURVE)
    return fail(err, IWS_ERR_VALUE, "sensor model kind %d is unknown", kind);
  if (!(m->min_range >= 0) || !std::isfinite(m->min_range))
    return fail(err, IWS_ERR_VALUE, "min_range %g must be finite and >= 0", m->min_range);
  if (!(m->max_range > m->min_range) || !std::isfinite(m->max_range))
    return fail(err, IWS_ERR_VALUE, "max_range %g must be finite and > min_range %g", m->max_range,
                m->min_range);
  if (!std::isfinite(m->no_return))
    return fail(err, IWS_ERR_VALUE, "no_return value is not finite");
  if (!(m->noise_sd >= 0) || !std::isfinite(m->noise_sd))
    return fail(err, IWS_ERR_VALUE, "noise_sd %g must be finite and >= 0", m->noise_sd);
  if (!(m->noise_rel >= 0) || !std::isfinite(m->noise_rel))
    return fail(err, IWS_ERR_VALUE, "noise_rel %g must be finite and >= 0", m->noise_rel);
  if (!(m->quantum >= 0) || !std::isfinite(m->quantum))
    return fail(err, IWS_ERR_VALUE, "quantum %g must be finite and >= 0", m->quantum);
  if (!(m->dropout >= 0 && m->dropout <= 1))
    return fail(err, IWS_ERR_VALUE, "dropout %g must be a probability in [0, 1]", m->dropout);
  if (m->kind == IWS_OUTPUT_CURVE) {
    if (m->curve_points < 2 || m->curve_points > IWS_MAX_CURVE_POINTS)
      return fail(err, IWS_ERR_VALUE, "a curve needs 2..%d rows, got %d", IWS_MAX_CURVE_POINTS,
                  m->curve_points);
    for (int i = 0; i < m->curve_points; ++i) {
      if (!std::isfinite(m->curve_distance[i]) || !std::isfinite(m->curve_value[i]))
        return fail(err, IWS_ERR_VALUE, "curve row %d is not finite", i);
      if (i > 0 && !(m->curve_distance[i] > m->curve_distance[i - 1]))
        return fail(err, IWS_ERR_VALUE, "curve distances must ascend strictly (row %d: %g after %g)",
                    i, m->curve_distance[i], m->curve_distance[i - 1]);
    }
  }
  return IWS_OK;
}

}  // extern "C"
