// SPDX-License-Identifier: MIT
#include "iwproto/world_report.h"

#include <cmath>
#include <cstring>

namespace {
uint16_t clamp_u16(long v) { return (uint16_t)(v < 0 ? 0 : (v > 65535 ? 65535 : v)); }
}  // namespace

extern "C" int iwp_world_channels(const iws_world* world, int id, iwp_channel* ch, int cap) {
  const iws_robot_state* s = iws_world_robot_state(world, id);
  const iws_robot_def* d = iws_world_robot_def(world, id);
  if (!s || !d) return 0;
  const int n = s->proximity_count < cap ? s->proximity_count : cap;
  for (int k = 0; k < n; ++k) {
    const iws_proximity_reading& r = s->proximity[k];
    const iws_output_kind kind = d->sensors[k].model.kind;
    const bool seen = r.status == IWS_PROX_OK || r.status == IWS_PROX_TOO_CLOSE;
    if (kind == IWS_OUTPUT_DISTANCE) {
      ch[k] = seen ? iwp_channel{0, IWP_PROX_OK, clamp_u16(std::lround(r.value * 1000.0))}
                   : iwp_channel{0, IWP_PROX_NO_ECHO, 0};
    } else {
      const double scale = kind == IWS_OUTPUT_CIBERRATO ? 10.0 : 1.0;
      ch[k] = iwp_channel{1, IWP_PROX_OK, clamp_u16(std::lround(r.value * scale))};
    }
  }
  return n;
}

extern "C" {

void iwp_board_faults_init(iwp_board_faults* f, uint64_t world_seed, int robot_id,
                           const int64_t ticks[2]) {
  std::memset(f, 0, sizeof *f);
  f->rng = iws_rng_seeded(world_seed, 0xFA17000000ull + (uint64_t)robot_id);
  for (int w = 0; w < 2; ++w) {
    f->last_ticks[w] = ticks[w];
    f->strength[w] = 1.0f;
  }
}

int iwp_board_fault_channel(iwp_board_faults* f, int channel, iwp_fault_kind kind, int32_t value) {
  if (!f || channel < 0 || channel >= IWS_MAX_SENSORS || kind < IWP_FAULT_NONE || kind > IWP_FAULT_NOISE)
    return -1;
  f->ch[channel].kind = kind;
  f->ch[channel].value = value;
  return 0;
}

int iwp_board_fault_wheel(iwp_board_faults* f, int wheel, iwp_fault_kind kind, double fraction) {
  if (!f || wheel < -1 || wheel > 1 || !(fraction >= 0 && fraction <= 1)) return -1;
  if (kind != IWP_FAULT_NONE && kind != IWP_FAULT_ENCODER_SLIP && kind != IWP_FAULT_WEAK_MOTOR) return -1;
  for (int w = 0; w < 2; ++w) {
    if (wheel >= 0 && w != wheel) continue;
    if (kind == IWP_FAULT_NONE || kind == IWP_FAULT_ENCODER_SLIP)
      f->slip[w] = kind == IWP_FAULT_NONE ? 0 : fraction;  // ticks already lost stay lost
    if (kind == IWP_FAULT_NONE || kind == IWP_FAULT_WEAK_MOTOR)
      f->strength[w] = kind == IWP_FAULT_NONE ? 1.0f : (float)fraction;
  }
  return 0;
}

void iwp_board_faults_channels(iwp_board_faults* f, iwp_channel* ch, int n) {
  for (int k = 0; k < n && k < IWS_MAX_SENSORS; ++k) {
    const int32_t v = f->ch[k].value;
    switch (f->ch[k].kind) {
      case IWP_FAULT_STUCK:
        ch[k].status = IWP_PROX_OK;
        ch[k].value = (uint16_t)(v < 0 ? 0 : (v > 65535 ? 65535 : v));
        break;
      case IWP_FAULT_DROPOUT:
        ch[k].status = IWP_PROX_NO_ECHO;
        ch[k].value = 0;
        break;
      case IWP_FAULT_NOISE:
        if (ch[k].status == IWP_PROX_OK) {
          const long x = (long)ch[k].value + std::lround(v * iws_rng_gaussian(&f->rng));
          ch[k].value = (uint16_t)(x < 0 ? 0 : (x > 65535 ? 65535 : x));
        }
        break;
      default: break;
    }
  }
}

void iwp_board_faults_encoders(iwp_board_faults* f, const int64_t ticks[2], int64_t out[2]) {
  for (int w = 0; w < 2; ++w) {  // each cycle's new ticks lose the slip fraction (none: exact)
    if (f->slip[w] > 0) f->lost[w] += (double)(ticks[w] - f->last_ticks[w]) * f->slip[w];
    f->last_ticks[w] = ticks[w];
    out[w] = ticks[w] - (int64_t)std::llround(f->lost[w]);
  }
}

double iwp_board_motor_power(const iwp_board_faults* f, int wheel, float command) {
  const float c = f ? command * f->strength[wheel & 1] : command;
  return (double)std::lround(c * 10000.0f) / 10000.0 * IWS_MOTOR_MAX_POWER;
}

}  // extern "C"
