// SPDX-License-Identifier: MIT
// How a process reports its load: CPU time used and percentiles of its cycles' lateness. The
// world server and its benchmark floor (bench/udp_floor.cpp) measure themselves alike with these.
// Figures only: nothing here feeds a simulation.
#pragma once
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace iwb {

// The process's CPU time so far (user and system, all threads), us.
inline int64_t cpu_us() {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return (int64_t)(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1000000 + ru.ru_utime.tv_usec +
         ru.ru_stime.tv_usec;
}

// The p-th percentile (0..100) of v (sorted here); 0 when empty.
inline int64_t percentile(std::vector<int64_t>& v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[(size_t)std::llround(p / 100.0 * (double)(v.size() - 1))];
}

}  // namespace iwb
