// SPDX-License-Identifier: MIT
// The public face of the simulation's generator (iwsim/rng.h): the same code as the world's.
#include "iwsim/rng.h"

#include <cstring>
#include <type_traits>

#include "rng.hpp"

static_assert(sizeof(iws_rng) == sizeof(iws::Rng), "iws_rng mirrors iws::Rng");
static_assert(std::is_trivially_copyable<iws::Rng>::value, "copied byte for byte");

namespace {
iws::Rng in(const iws_rng* r) {
  iws::Rng x;
  std::memcpy(&x, r, sizeof x);
  return x;
}
void out(const iws::Rng& x, iws_rng* r) { std::memcpy(r, &x, sizeof x); }
}  // namespace

extern "C" {

iws_rng iws_rng_seeded(uint64_t seed, uint64_t stream) {
  iws_rng r;
  out(iws::Rng::seeded(seed, stream), &r);
  return r;
}

uint64_t iws_rng_next(iws_rng* r) {
  iws::Rng x = in(r);
  const uint64_t v = x.next();
  out(x, r);
  return v;
}

double iws_rng_uniform(iws_rng* r) {
  iws::Rng x = in(r);
  const double v = x.uniform();
  out(x, r);
  return v;
}

double iws_rng_gaussian(iws_rng* r) {
  iws::Rng x = in(r);
  const double v = x.gaussian();
  out(x, r);
  return v;
}

uint64_t iws_splitmix64(uint64_t* x) { return iws::splitmix64(x); }

}  // extern "C"
