/* SPDX-License-Identifier: MIT */
#include "iwproto/merge.h"

static int usable(iwp_channel c, int fresh) { return fresh && c.status != IWP_PROX_INVALID; }

iwp_channel iwp_merge(iwp_channel real, int real_fresh, iwp_channel virt, int virt_fresh) {
  iwp_channel out = {real.kind, IWP_PROX_INVALID, 0};
  const int r = usable(real, real_fresh) && real.status == IWP_PROX_OK;
  const int v = usable(virt, virt_fresh) && virt.status == IWP_PROX_OK && virt.kind == real.kind;
  if (r || v) {
    out.status = IWP_PROX_OK;
    if (r && v) {
      const int nearer_is_smaller = real.kind == 0;
      const int real_nearer = nearer_is_smaller ? real.value <= virt.value : real.value >= virt.value;
      out.value = real_nearer ? real.value : virt.value;
    } else {
      out.value = r ? real.value : virt.value;
    }
    return out;
  }
  if (usable(real, real_fresh) && real.status == IWP_PROX_NO_ECHO) out.status = IWP_PROX_NO_ECHO;
  return out;
}
