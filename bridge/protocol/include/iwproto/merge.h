/* SPDX-License-Identifier: MIT */
/* The augmented-reality merge (the seed's Fig 5.10): per proximity channel, a real reading (the
 * chair's sensor) and a virtual one (the world's, for the chair's pose) become the one the control
 * software sees, by the conservative rule: never report an obstacle farther than a valid source
 * saw it.
 *
 * A source is usable when its reading is fresh (the caller decides, from its age) and not
 * IWP_PROX_INVALID. Then:
 *   1. if any usable source gives a distance, the nearest one wins (status OK);
 *   2. else, if the real source is usable and says no echo, no echo (the virtual one agrees, or is
 *      stale or invalid: real-only);
 *   3. else invalid: nothing can vouch that the way is clear (a broken real sensor is never
 *      covered by a virtual "no echo").
 * "Nearest" is the smaller value for millimetre channels (kind 0) and the larger for raw IR
 * counts (kind 1, where counts grow as the obstacle nears). Both readings must be of the
 * channel's kind; the real reading's kind is the result's. */
#ifndef IWPROTO_MERGE_H
#define IWPROTO_MERGE_H

#include "iwproto/protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

iwp_channel iwp_merge(iwp_channel real, int real_fresh, iwp_channel virt, int virt_fresh);

#ifdef __cplusplus
}
#endif
#endif
