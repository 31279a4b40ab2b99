// SPDX-License-Identifier: MIT
// The simulation's own random numbers: xoshiro256** seeded through SplitMix64, with a Marsaglia
// polar Gaussian. Fully specified, so every compiler and standard library gives the same numbers;
// the state lives in the world (hashed and snapshotted), never in a global.
#pragma once
#include <cmath>
#include <cstdint>

namespace iws {

inline uint64_t splitmix64(uint64_t* x) {
  uint64_t z = (*x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

struct Rng {
  uint64_t s[4];
  double spare;     // the polar method's second value
  int32_t has_spare;
  int32_t pad;

  static Rng seeded(uint64_t seed, uint64_t stream) {
    Rng r;
    uint64_t x = seed ^ (stream * 0xD1B54A32D192ED03ull);
    for (auto& v : r.s) v = splitmix64(&x);
    r.spare = 0;
    r.has_spare = 0;
    r.pad = 0;
    return r;
  }

  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  uint64_t next() {
    const uint64_t result = rotl(s[1] * 5, 7) * 9;
    const uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
  }

  // Uniform in [0, 1), 53 bits.
  double uniform() { return (double)(next() >> 11) * (1.0 / 9007199254740992.0); }

  // Standard normal (mean 0, deviation 1).
  double gaussian() {
    if (has_spare) {
      has_spare = 0;
      return spare;
    }
    double u, v, s2;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s2 = u * u + v * v;
    } while (s2 >= 1.0 || s2 == 0.0);
    double m = std::sqrt(-2.0 * std::log(s2) / s2);
    spare = v * m;
    has_spare = 1;
    return u * m;
  }
};

}  // namespace iws
