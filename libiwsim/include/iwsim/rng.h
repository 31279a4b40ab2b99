/* SPDX-License-Identifier: MIT */
/* The simulation's random numbers, for programs around it (generated worlds, fault noise,
 * campaigns) that must be as reproducible as the world: xoshiro256** seeded through SplitMix64,
 * with a Marsaglia polar Gaussian. Fully specified, so every compiler and C library gives the same
 * numbers; the state is the caller's (no global). The world's own noise uses the same generator. */
#ifndef IWSIM_RNG_H
#define IWSIM_RNG_H

#include <stdint.h>

#include "base.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct iws_rng {
  uint64_t s[4];
  double spare; /* the polar method's second value */
  int32_t has_spare;
  int32_t pad;
} iws_rng;

/** A generator for (seed, stream): different streams of one seed are independent. */
IWS_API iws_rng iws_rng_seeded(uint64_t seed, uint64_t stream);
IWS_API uint64_t iws_rng_next(iws_rng* r);     /* 64 random bits */
IWS_API double iws_rng_uniform(iws_rng* r);    /* in [0, 1), 53 bits */
IWS_API double iws_rng_gaussian(iws_rng* r);   /* mean 0, deviation 1 */
/** SplitMix64: advances *x and returns the next value (a good deterministic hash of a counter). */
IWS_API uint64_t iws_splitmix64(uint64_t* x);

#ifdef __cplusplus
}
#endif
#endif
