// SPDX-License-Identifier: MIT
// Scenarios: loading (and refusing bad ones), and the seed's slalom driven by the avoid firmware.
#include <algorithm>
#include <cstdio>
#include <vector>
#include <fstream>
#include <string>

#include "iwhal/scenario.h"
#include "support.hpp"

using namespace iwtest;
using Catch::Matchers::Contains;

namespace {

struct Result {
  bool reached = false;
  uint32_t collisions = 0;
  double time = 0;
  uint64_t hash = 0;
};

void quiet(void*, int, uint64_t, const char*) {}

// Runs a scenario's first robot until it reaches the last checkpoint or the time limit.
Result run(const std::string& path, uint64_t seed, int noise) {
  iws_error err;
  err.message[0] = 0;
  iws_scenario* sc = iws_scenario_load(path.c_str(), &err);
  INFO(err.message);
  REQUIRE(sc);
  iwh_run_options opts{1, seed, noise, 0, 0};
  iwh_sim* sim = iwh_scenario_start(sc, &opts, &err);
  REQUIRE(sim);
  iwh_sim_set_log(sim, quiet, nullptr);
  const iws_world* w = iwh_sim_world(sim);
  const int ncp = iws_scenario_checkpoint_count(sc);
  const double dt = iws_world_get_def(w)->dt;
  Result r;
  int reached = 0;
  for (long c = 0; c <= std::lround(iws_scenario_time_limit(sc) / dt) && reached < ncp; ++c) {
    const iws_robot_state* s = iws_world_robot_state(w, 1);
    const iws_checkpoint cp = iws_scenario_checkpoint(sc, reached);
    if (std::hypot(s->x - cp.x, s->y - cp.y) <= cp.radius) {
      ++reached;
      r.time = (double)c * dt;
      continue;
    }
    iwh_scenario_script(sc, sim, iwh_sim_time_us(sim));
    iwh_sim_run(sim, 1);
  }
  r.reached = reached == ncp;
  r.collisions = iws_world_robot_state(w, 1)->collisions;
  r.hash = iws_world_hash(w);
  iwh_sim_destroy(sim);
  iws_scenario_destroy(sc);
  return r;
}

const std::string kSlalom = std::string(IWSIM_MAPS) + "/scenarios/liacc_slalom.xml";

}  // namespace

TEST_CASE("slalom (7.3): avoid reaches checkpoint 2 with 0 collisions, seeds 1..20, no noise",
          "[scenario][slalom]") {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    INFO("seed " << seed);
    const Result r = run(kSlalom, seed, 0);
    CHECK(r.reached);
    CHECK(r.collisions == 0);
  }
}

TEST_CASE("slalom (7.3): avoid reaches checkpoint 2 with 0 collisions, seeds 1..20, sonar noise",
          "[scenario][slalom]") {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    INFO("seed " << seed);
    const Result r = run(kSlalom, seed, 1);
    CHECK(r.reached);
    CHECK(r.collisions == 0);
    CHECK(r.time < 120.0);
  }
}

TEST_CASE("scenario: the same seed gives the same hash, another seed (with noise) another",
          "[scenario][determinism]") {
  const Result a = run(kSlalom, 5, 1), b = run(kSlalom, 5, 1), c = run(kSlalom, 6, 1);
  CHECK(a.hash == b.hash);
  CHECK(a.hash != c.hash);
}

TEST_CASE("scenario: bad scenarios give FILE:LINE:COL and no scenario", "[scenario][broken]") {
  struct Case { const char* text; const char* message; };
  const Case cases[] = {
      {"<Scenario Name=\"x\"/>", "1:1: <Scenario> is missing the attribute Map"},
      {"<Scenario Map=\"nowhere.xml\"/>", "1:11: Map: "},
      {"<Scenario Map=\"MAP\">\n  <Robot Name=\"r\" X=\"10\" Y=\"6\" COM=\"2\"/>\n</Scenario>",
       "2:32: COM=2 is outside ]0, 1["},
      {"<Scenario Map=\"MAP\">\n  <Robot Name=\"r\"/>\n</Scenario>",
       "2:3: <Robot> needs a start pose (X, Y)"},
      {"<Scenario Map=\"MAP\">\n  <Checkpoint X=\"1\" Y=\"q\"/>\n</Scenario>",
       "2:21: <Checkpoint> attribute Y=\"q\" is not a finite number"},
      {"<Scenario Map=\"MAP\">\n<Obstacle X0=\"2\" Y0=\"2\" X1=\"1\" Y1=\"3\"/>\n</Scenario>",
       "2:1: <Obstacle>: box [2,1] x [2,3] is empty"},
      {"<Scenario Noise=\"Loud\" Map=\"MAP\"/>", "1:11: Noise=\"Loud\" is not On or Off"},
      {"<Scenario Map=\"MAP\"><Joystick Robot=\"1\" Time=\"2\"/>"
       "<Joystick Robot=\"1\" Time=\"1\"/></Scenario>",
       "events must be in time order"},
  };
  // Written to the build folder; MAP stands for the seed map's absolute path.
  const std::string path = std::string(IWSIM_TEST_TMP) + "/broken_scenario.xml";
  const std::string map = std::string(IWSIM_MAPS) + "/IW_LIACC.xml";
  for (const Case& c : cases) {
    {
      std::string text = c.text;
      for (size_t at; (at = text.find("MAP")) != std::string::npos;) text.replace(at, 3, map);
      std::ofstream f(path);
      f << text;
    }
    iws_error err;
    err.message[0] = 0;
    INFO(c.text);
    iws_scenario* sc = iws_scenario_load(path.c_str(), &err);
    CHECK(sc == nullptr);
    CHECK_THAT(err.message, Contains(path));
    CHECK_THAT(err.message, Contains(c.message));
    iws_scenario_destroy(sc);
  }
  std::remove(path.c_str());
}

TEST_CASE("scenario: an unknown firmware name is refused when starting", "[scenario][broken]") {
  const std::string path = std::string(IWSIM_TEST_TMP) + "/unknown_fw.xml";
  {
    std::ofstream f(path);
    f << "<Scenario Map=\"" << IWSIM_MAPS << "/IW_LIACC.xml\">\n"
      << "  <Robot Name=\"r\" X=\"10\" Y=\"6.1\" Firmware=\"autopilot\"/>\n</Scenario>\n";
  }
  iws_error err;
  iws_scenario* sc = iws_scenario_load(path.c_str(), &err);
  REQUIRE(sc);
  CHECK(iwh_scenario_start(sc, nullptr, &err) == nullptr);
  CHECK_THAT(err.message, Contains("no firmware named \"autopilot\""));
  iws_scenario_destroy(sc);
}

namespace {

struct DoorRun {
  iws_scenario* sc = nullptr;
  iwh_sim* sim = nullptr;
  std::vector<std::string> log;
  explicit DoorRun(uint64_t seed) {
    iws_error err;
    sc = iws_scenario_load((std::string(IWSIM_MAPS) + "/scenarios/door.xml").c_str(), &err);
    REQUIRE(sc);
    iwh_run_options opts{1, seed, -1, 0, 0};
    sim = iwh_scenario_start(sc, &opts, &err);
    REQUIRE(sim);
    iwh_sim_set_log(sim, [](void* user, int, uint64_t t, const char* line) {
      static_cast<DoorRun*>(user)->log.push_back(std::to_string(t / 100000) + ":" + line);
    }, this);
  }
  ~DoorRun() {
    iwh_sim_destroy(sim);
    iws_scenario_destroy(sc);
  }
  void cycle() {
    iwh_scenario_script(sc, sim, iwh_sim_time_us(sim));
    iwh_sim_run(sim, 1);
  }
  const iws_robot_state& door() { return state(iwh_sim_world(sim), 1); }
  const iws_robot_state& chair() { return state(iwh_sim_world(sim), 2); }
};

double door_angle_deg(const iws_robot_state& s) { return s.dir * 180.0 / kPi; }

}  // namespace

TEST_CASE("door (7.4): open before the chair arrives, passed with 0 collisions, closed after",
          "[scenario][door]") {
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    INFO("seed " << seed);
    DoorRun run(seed);
    double angle_when_chair_arrived = -1;
    for (int c = 0; c < 400; ++c) {
      run.cycle();
      // The chair's front reaches the wall line y = 3.9.
      if (angle_when_chair_arrived < 0 && run.chair().y + 0.81 * 1.04 >= 3.9)
        angle_when_chair_arrived = door_angle_deg(run.door());
    }
    CHECK(angle_when_chair_arrived >= 88.0);
    CHECK(run.chair().y > 6.0);  // through the doorway
    CHECK(run.chair().collisions == 0);
    CHECK(run.door().collisions == 0);
    // Long after the chair has gone (hold 4 s), the door is closed again.
    CHECK(std::fabs(door_angle_deg(run.door())) < 3.0);
    bool closed_again = false;
    for (const std::string& l : run.log) closed_again |= l.find("door: closed") != std::string::npos;
    CHECK(closed_again);
  }
}

TEST_CASE("door (7.4): a body parked in its sweep stops it; it waits and resumes",
          "[scenario][door]") {
  DoorRun run(1);
  iws_world* w = iwh_sim_world_mutable(run.sim);
  // Send the chair away, and park a box inside the door's swing (a Real body stays where it is).
  iwh_sim_set_joystick(run.sim, 2, 0, 0);
  REQUIRE(iws_world_place(w, 2, 2.0, 1.5, 0) == IWS_OK);
  // Inside the swing (0.88 m from the hinge; the leaf is 0.99 m) and in view of the closed door.
  iws_robot_def box = robot(5.8, 4.5, 0, 0.2, 0.2);
  box.type = IWS_ROBOT_REAL;
  box.id = 3;
  add(w, box);
  for (int c = 0; c < 80; ++c) run.cycle();  // 8 s: it tries, hits, waits, tries again
  const double stuck_at = door_angle_deg(run.door());
  CHECK(stuck_at > 5.0);
  CHECK(stuck_at < 80.0);
  CHECK(run.door().collisions >= 2);  // resumed after waiting, and met the box again
  int waits = 0;
  for (const std::string& l : run.log) waits += l.find("collision, waiting") != std::string::npos;
  CHECK(waits >= 2);
  REQUIRE(iws_world_remove_robot(w, 3) == IWS_OK);  // the box is taken away
  for (int c = 0; c < 40; ++c) run.cycle();
  CHECK(door_angle_deg(run.door()) >= 88.0);  // it resumed and opened
}

TEST_CASE("manual: the scripted joystick drive reaches the corridor's end with 0 collisions",
          "[scenario][manual]") {
  const std::string path = std::string(IWSIM_MAPS) + "/scenarios/manual_corridor.xml";
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    INFO("seed " << seed);
    const Result r = run(path, seed, 1);
    CHECK(r.reached);
    CHECK(r.collisions == 0);
  }
}

TEST_CASE("scenario: a run's script leaves alone the joystick of a robot it has no event for",
          "[scenario]") {
  const std::string xml =
      "<Scenario Map=\"IW_LIACC.xml\" Noise=\"Off\" TimeLimit=\"10\">"
      "<Robot Name=\"C\" Id=\"1\" Height=\"0.66\" Width=\"1.04\" COM=\"0.81\" MaxSpeed=\"0.5\" "
      "AccelerationCurve=\"0.2\" X=\"10.0\" Y=\"6.1\" DIR=\"0\" Firmware=\"joystick\"/></Scenario>";
  iws_error err{};
  iws_scenario* sc = iws_scenario_load_buffer(xml.data(), xml.size(), "mem", maps_dir().c_str(), &err);
  INFO(err.message);
  REQUIRE(sc != nullptr);
  float x = 5, y = 5;
  CHECK(iws_scenario_joystick(sc, 1, 0, &x, &y) == 0);  // no event: 0, 0, and says so
  CHECK((x == 0 && y == 0));
  iwh_run* run = iwh_run_start(sc, nullptr, &err);
  REQUIRE(run != nullptr);
  REQUIRE(iwh_sim_set_joystick(iwh_run_sim(run), 1, 0, 1) == IWS_OK);  // the test drives it
  for (int k = 0; k < 30; ++k) iwh_run_cycle(run);
  CHECK(iwh_run_result(run, 0).x > 10.5);
  iwh_run_destroy(run);
  iws_scenario_destroy(sc);
}
