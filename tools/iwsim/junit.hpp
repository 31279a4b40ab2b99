// SPDX-License-Identifier: MIT
// `iwsim run --junit`: the run as JUnit XML, which CI systems read. One test suite (the
// scenario); a test case per robot (the pass rule) and per robot and checkpoint (reached within
// the rule's time). Times are simulated seconds, so the file is the same on every machine.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "iwhal/scenario.h"

namespace iwcli {

struct JunitRobot {
  iwh_robot_result result;
  std::string name;
  std::vector<double> times;  // per checkpoint: when reached (s), or -1
  double within;              // s: the pass rule's time for them
};

struct JunitRun {
  std::string path, scenario;
  uint64_t seed, hash;
  double time;  // s simulated
  std::vector<JunitRobot> robots;
};

// Writes the file; false with the reason otherwise.
bool write_junit(const char* path, const JunitRun& run, std::string* why);

}  // namespace iwcli
