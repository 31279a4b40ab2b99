// SPDX-License-Identifier: MIT
// Named worlds used by `iwsim bench` and by the tests (written once, used by both), and the
// reactive wandering controller that drives their chairs.
#pragma once
#include <string>
#include <vector>

#include "iwsim/iwsim.h"

namespace iwcli {

struct Case {
  iws_world* world = nullptr;
  std::vector<int> ids;  // robot ids, ascending
  ~Case() { iws_world_destroy(world); }
};

// Names: "liacc-1" (the prototype chair of Fig 5.12 with SRF08 sonars in IW_LIACC), "crowd-100",
// "crowd-1000", "crowd-10k" (prototype chairs with 8 SRF08 sonars set to 3 m, no compass or GPS, in
// maps/generated/crowd_world.xml; 10k at 4 m^2 a chair), "crowd-100k" (the same density in
// maps/generated/crowd_world_640.xml).
// `maps` is the maps folder; `threads` the world's step threads (iws_world_def.threads). False
// with *err set when the case is unknown or a map fails.
bool build_case(const std::string& name, const std::string& maps, uint64_t seed, Case* out,
                std::string* err, int threads = 1);
// The cases `iwsim bench` runs by default (the large crowd-10k and crowd-100k only when named).
const std::vector<std::string>& case_names();

// Sets every chair's motors from its own sonar readings only: go ahead, veer away from a near
// side, spin towards the open side when the front is blocked.
void wander(iws_world* world, const std::vector<int>& ids);

}  // namespace iwcli
