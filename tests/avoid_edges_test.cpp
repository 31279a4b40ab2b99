// SPDX-License-Identifier: MIT
// The avoid firmware's edge echoes (firmware_shim/examples/avoid_edges.h): a reading that keeps
// its range while the sonar comes nearer along its axis is an edge echo; one that comes nearer
// with the sonar, a turn, a lost echo or too short a run is not.
#include <cmath>

#include "support.hpp"

extern "C" {
#include "avoid_edges.h"
}

namespace {

// Sonar k cm along a line at `heading`, looking along it, reading range(k).
template <typename Range>
ave_track approach(int steps, double step, double heading, Range range) {
  ave_track t;
  ave_reset(&t);
  for (int k = 0; k < steps; ++k)
    ave_add(&t, 1.0 + k * step * std::cos(heading), 2.0 + k * step * std::sin(heading), heading,
            range(k));
  return t;
}

}  // namespace

TEST_CASE("avoid edges: a range kept while the sonar comes 8 cm nearer is an edge echo") {
  // A wall beside the way met by the cone's edge: 0.50 m every time, give or take the noise.
  const double noise[] = {0.0, 0.01, -0.01, 0.02, 0.0, -0.01, 0.01, 0.0};
  const auto t = approach(8, 0.015, 0.3, [&](int k) { return 0.5 + noise[k]; });
  CHECK(ave_steady(&t, 0.08, 0.04));
  CHECK_FALSE(ave_steady(&t, 0.08, 0.02));  // the noise is wider than that
  CHECK_FALSE(ave_steady(&t, 0.15, 0.04));  // 10.5 cm is all it came
}

TEST_CASE("avoid edges: what the sonar comes nearer to is not an edge echo") {
  // Straight ahead the range falls with the travel; 30 degrees off it falls by 0.87 of it.
  const auto ahead = approach(10, 0.015, 0, [](int k) { return 1.0 - 0.015 * k; });
  const auto off_axis = approach(10, 0.015, 0, [](int k) { return 1.0 - 0.013 * k; });
  CHECK_FALSE(ave_steady(&ahead, 0.08, 0.04));
  CHECK_FALSE(ave_steady(&off_axis, 0.08, 0.04));
}

TEST_CASE("avoid edges: backing away, turning or a lost echo breaks the run") {
  const auto away = approach(10, -0.015, 0, [](int) { return 0.5; });
  CHECK_FALSE(ave_steady(&away, 0.08, 0.04));
  ave_track turned;
  ave_reset(&turned);
  for (int k = 0; k < 10; ++k) ave_add(&turned, 0.015 * k, 0, 0.01 * k, 0.5);  // 0.09 rad in all
  CHECK_FALSE(ave_steady(&turned, 0.08, 0.04));
  auto lost = approach(10, 0.015, 0, [](int k) { return k == 6 ? -1.0 : 0.5; });
  CHECK_FALSE(ave_steady(&lost, 0.08, 0.04));  // the run since the lost echo is 3 cm
  CHECK(ave_steady(&lost, 0.025, 0.04));
  auto none = approach(10, 0.015, 0, [](int k) { return k == 9 ? -1.0 : 0.5; });
  CHECK_FALSE(ave_steady(&none, 0.01, 0.04));  // no echo now
}

TEST_CASE("avoid edges: only the last 16 readings are held") {
  const auto t = approach(40, 0.005, 0, [](int) { return 0.5; });
  CHECK_FALSE(ave_steady(&t, 0.08, 0.04));  // 15 steps of 5 mm: 7.5 cm
  CHECK(ave_steady(&t, 0.07, 0.04));
}
