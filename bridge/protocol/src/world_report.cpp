// SPDX-License-Identifier: MIT
#include "iwproto/world_report.h"

#include <cmath>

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
