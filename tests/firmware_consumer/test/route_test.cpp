// SPDX-License-Identifier: MIT
// The firmware team's test: the slalom with their `route` firmware, judged by the scenario's
// pass rule, and a fault that must make it stop rather than touch anything.
#define CATCH_CONFIG_FAST_COMPILE
#include <catch2/catch.hpp>

#include "iwhal/scenario.h"

TEST_CASE("route drives the slalom within the pass rule") {
  iws_error err;
  iws_scenario* sc = iws_scenario_load(ROUTE_SCENARIO, &err);
  REQUIRE(sc != nullptr);
  iwh_run* run = iwh_run_start(sc, nullptr, &err);
  INFO(err.message);
  REQUIRE(run != nullptr);
  iwh_run_to_end(run);
  REQUIRE(iwh_run_robot_count(run) == 1);
  const iwh_robot_result r = iwh_run_result(run, 0);
  INFO(r.reason);
  CHECK(r.passed == 1);
  CHECK(r.checkpoints == 2);
  CHECK(r.collisions == 0);
  CHECK(r.last_checkpoint < 90.0);
  CHECK(iwh_run_passed(run) == 1);
  iwh_run_destroy(run);
  iws_scenario_destroy(sc);
}

TEST_CASE("with its front sonars stuck near, route stops: no checkpoint, no collision") {
  iws_error err;
  iws_scenario* sc = iws_scenario_load(ROUTE_SCENARIO, &err);
  REQUIRE(sc != nullptr);
  REQUIRE(iws_scenario_add_fault(sc, "kind=stuck,robot=1,channel=0,value=100,from=5", "test", &err) == IWS_OK);
  iwh_run* run = iwh_run_start(sc, nullptr, &err);
  REQUIRE(run != nullptr);
  iwh_run_to_end(run);
  const iwh_robot_result r = iwh_run_result(run, 0);
  CHECK(r.passed == 0);
  CHECK(r.checkpoints == 1);
  CHECK(r.collisions == 0);
  CHECK(r.x < 13.0);  // stopped soon after 5 s
  iwh_run_destroy(run);
  iws_scenario_destroy(sc);
}
