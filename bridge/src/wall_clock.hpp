// SPDX-License-Identifier: MIT
// The wall clock of the bridge's and the server's processes, for pacing real-time runs only. The
// world never reads it: simulation time is steps * dt.
#pragma once
#include <time.h>

#include <cstdint>

namespace iwb {

// Monotonic microseconds (not the time of day; never goes back).
inline int64_t now_us() {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (int64_t)t.tv_sec * 1000000 + t.tv_nsec / 1000;
}

}  // namespace iwb
