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

// Sleeps until now_us() reaches t (returns early on a signal, so a caller can look at its flags).
inline void sleep_until_us(int64_t t) {
  struct timespec ts;
  ts.tv_sec = (time_t)(t / 1000000);
  ts.tv_nsec = (long)(t % 1000000) * 1000;
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
}

}  // namespace iwb
