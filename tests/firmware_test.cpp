// SPDX-License-Identifier: MIT
// The chair HAL over the simulated backend: lockstep time, motors, sensors as the firmware sees
// them, faults, several instances, and the joystick example firmware.
#include <string>
#include <vector>

#include "examples.h"
#include "iwhal/hal.h"
#include "iwhal/sim_control.h"
#include "support.hpp"

using namespace iwtest;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

struct SimDeleter { void operator()(iwh_sim* s) const { iwh_sim_destroy(s); } };
using SimPtr = std::unique_ptr<iwh_sim, SimDeleter>;

// A sim over a fresh world holding the given robots (the sim owns the world).
SimPtr make_sim(const iws_map* map, const std::vector<iws_robot_def>& robots, bool noise = false,
                uint64_t seed = 1) {
  WorldPtr w = make_world(map, noise, seed);
  for (const iws_robot_def& d : robots) add(w.get(), d);
  iws_error err;
  SimPtr sim(iwh_sim_create(w.release(), &err));
  REQUIRE(sim);
  return sim;
}

void attach(iwh_sim* sim, int id, iwh_firmware_main fw, const char* params = nullptr) {
  iws_error err{};
  const iws_status st = iwh_sim_attach(sim, id, fw, params, &err);
  INFO(err.message);
  REQUIRE(st == IWS_OK);
}

std::vector<uint64_t> g_times;
void clock_fw() {
  for (;;) {
    g_times.push_back(iwh_time_us());
    iwh_wait_cycle();
  }
}

float g_cmd[2];
void constant_fw() {
  for (;;) {
    iwh_motors(g_cmd[0], g_cmd[1]);
    iwh_wait_cycle();
  }
}

std::vector<iwh_proximity> g_reads;
std::vector<iwh_prox_kind> g_kinds;
std::vector<int32_t> g_enc;
std::vector<int> g_bump;
void sensing_fw() {
  const float drive = iwh_param("drive", 1.0f);
  for (;;) {
    for (int k = 0; k < iwh_proximity_channels(); ++k) {
      g_reads.push_back(iwh_proximity_read(k));
      g_kinds.push_back(iwh_proximity_kind(k));
    }
    g_enc.push_back(iwh_encoder(0));
    g_bump.push_back(iwh_bumper());
    iwh_motors(drive, drive);
    iwh_wait_cycle();
  }
}

void reading_fw() {  // reads channel 0 every cycle and stays put
  for (;;) {
    g_reads.push_back(iwh_proximity_read(0));
    iwh_wait_cycle();
  }
}

void counting_fw() {
  const int every = (int)iwh_param("every", 1);
  int count = 0;  // each instance's own, on its own stack
  for (;;) {
    if (++count % every == 0) iwh_log("count %d", count);
    iwh_wait_cycle();
  }
}

void short_fw() {
  iwh_motors(1, 1);
  for (int i = 0; i < 3; ++i) iwh_wait_cycle();
}

}  // namespace

TEST_CASE("hal: each wait advances the world one step and the clock one period", "[hal]") {
  MapPtr map = empty_map(20, 20);
  SimPtr sim = make_sim(map.get(), {robot(10, 10, 0)});
  g_times.clear();
  attach(sim.get(), 1, clock_fw);
  CHECK(iwh_sim_run(sim.get(), 5) == 5);
  CHECK(g_times == std::vector<uint64_t>{0, 100000, 200000, 300000, 400000});
  CHECK(iwh_sim_time_us(sim.get()) == 500000);
  CHECK(iws_world_get_counters(iwh_sim_world(sim.get())).steps == 5);
}

TEST_CASE("hal: firmware motor commands drive the world exactly like direct powers", "[hal]") {
  MapPtr map = load_map(maps_dir() + "/ThesisExampleMap.xml");
  iws_robot_def d = iws_robot_def_prototype(IWS_PRESET_SRF08);
  d.x = 3, d.y = 7;
  SimPtr sim = make_sim(map.get(), {d}, true, 4);
  g_cmd[0] = 1.0f, g_cmd[1] = 0.5f;
  attach(sim.get(), 1, constant_fw);
  iwh_sim_run(sim.get(), 150);
  WorldPtr direct = make_world(map.get(), true, 4);
  add(direct.get(), d);
  for (int n = 0; n < 150; ++n) {
    iws_world_set_motors(direct.get(), 1, 0.15, 0.075);
    iws_world_step(direct.get());
  }
  CHECK(iws_world_hash(iwh_sim_world(sim.get())) == iws_world_hash(direct.get()));
  float l, r;
  REQUIRE(iwh_sim_motors(sim.get(), 1, &l, &r) == IWS_OK);
  CHECK(l == 1.0f);
  CHECK(r == 0.5f);
  g_cmd[0] = 3.0f;  // clamped to 1
  iwh_sim_run(sim.get(), 1);
  iwh_sim_motors(sim.get(), 1, &l, &r);
  CHECK(l == 1.0f);
}

TEST_CASE("hal: sonars report millimetres or no echo, IRs raw ADC counts", "[hal]") {
  MapPtr map = empty_map(20, 20);
  iws_robot_def d = robot(20 - 2.346, 10, 0, 0.4, 0.4);
  d.sensor_count = 3;
  d.sensors[0] = iws_proximity_def_preset(0, 0, 0, 0, IWS_PRESET_SRF08);            // wall 2.346 m
  d.sensors[1] = iws_proximity_def_preset(1, 0, 0, deg(180), IWS_PRESET_SRF08);     // 17.65 m
  d.sensors[2] = iws_proximity_def_preset(2, 0, 0, deg(90), IWS_PRESET_GP2D12);     // 10 m
  iws_robot_def ir = robot(10, 20 - 0.3, deg(90), 0.4, 0.4);
  ir.sensors[0] = iws_proximity_def_preset(0, 0, 0, 0, IWS_PRESET_GP2D12);           // wall 0.3 m
  SimPtr sim = make_sim(map.get(), {d, ir});
  g_reads.clear();
  g_kinds.clear();
  attach(sim.get(), 1, sensing_fw, "drive=0");
  iwh_sim_run(sim.get(), 1);
  REQUIRE(g_reads.size() == 3);
  // Readings at cycle 0 come from the world's initial state: run a second cycle for real ones.
  g_reads.clear();
  g_kinds.clear();
  iwh_sim_run(sim.get(), 1);
  const iws_robot_state& s = state(iwh_sim_world(sim.get()), 1);
  CHECK(g_kinds[0] == IWH_PROX_SONAR_MM);
  CHECK(g_reads[0].status == IWH_PROX_OK);
  CHECK(g_reads[0].value == (int32_t)std::lround(s.proximity[0].value * 1000));
  CHECK(g_reads[0].value >= 2300);
  CHECK(g_reads[1].status == IWH_PROX_NO_ECHO);
  CHECK(g_reads[1].value == 0);
  CHECK(g_kinds[2] == IWH_PROX_IR_RAW);
  CHECK(g_reads[2].status == IWH_PROX_OK);
  CHECK(g_reads[2].value == 40);  // out of range: the GP2D12 preset's no-return counts
  // The IR chair: a wall at 0.3 m reads 52/0.3 + 12 = 185 counts (table interpolation).
  g_reads.clear();
  SimPtr sim2 = make_sim(map.get(), {ir});
  attach(sim2.get(), 1, sensing_fw, "drive=0");
  iwh_sim_run(sim2.get(), 2);
  iws_proximity_model gp = iws_proximity_model_preset(IWS_PRESET_GP2D12);
  CHECK(g_reads.back().value == (int32_t)std::lround(iws_proximity_model_output(&gp, 0.3)));
  CHECK(std::abs(g_reads.back().value - 185) <= 2);
}

TEST_CASE("hal: encoders and the bumper follow the world", "[hal]") {
  MapPtr map = empty_map(10, 10);
  SimPtr sim = make_sim(map.get(), {robot(5, 5, 0)});
  g_enc.clear();
  g_bump.clear();
  attach(sim.get(), 1, sensing_fw);
  iwh_sim_run(sim.get(), 150);  // drives into the lab's limit at x = 10
  const iws_robot_state& s = state(iwh_sim_world(sim.get()), 1);
  REQUIRE(s.collision == 1);
  CHECK(g_bump.back() == 1);
  CHECK(g_bump[10] == 0);
  // The firmware read at the start of the last cycle, before the last step.
  CHECK(g_enc.back() <= (int32_t)s.encoder_ticks[0]);
  CHECK(g_enc.back() > 0);
}

TEST_CASE("hal: injected faults: stuck, dropout, more noise, cleared", "[hal][fault]") {
  MapPtr map = empty_map(20, 20);
  iws_robot_def d = robot(20 - 2.0, 10, 0, 0.4, 0.4);
  d.sensors[0] = iws_proximity_def_preset(0, 0, 0, 0, IWS_PRESET_DISTANCE);
  SimPtr sim = make_sim(map.get(), {d});
  attach(sim.get(), 1, sensing_fw, "drive=0");
  g_reads.clear();
  REQUIRE(iwh_sim_fault(sim.get(), 1, 0, IWH_FAULT_STUCK, 123) == IWS_OK);
  iwh_sim_run(sim.get(), 3);
  for (const iwh_proximity& r : g_reads) CHECK((r.status == IWH_PROX_OK && r.value == 123));
  g_reads.clear();
  iwh_sim_fault(sim.get(), 1, 0, IWH_FAULT_DROPOUT, 0);
  iwh_sim_run(sim.get(), 3);
  for (const iwh_proximity& r : g_reads) CHECK(r.status == IWH_PROX_NO_ECHO);
  CHECK(iwh_sim_fault(sim.get(), 1, 40, IWH_FAULT_STUCK, 0) == IWS_ERR_ARGUMENT);
}

TEST_CASE("hal: wheel faults: an encoder slips its fraction, a weak motor delivers its fraction",
          "[hal][fault]") {
  MapPtr map = empty_map(40, 40);
  SimPtr plain = make_sim(map.get(), {robot(5, 20, 0)});
  SimPtr slip = make_sim(map.get(), {robot(5, 20, 0)});
  attach(plain.get(), 1, sensing_fw, "drive=0.5");
  attach(slip.get(), 1, sensing_fw, "drive=0.5");
  REQUIRE(iwh_sim_wheel_fault(slip.get(), 1, 0, IWH_FAULT_ENCODER_SLIP, 0.25) == IWS_OK);
  g_enc.clear();
  iwh_sim_run(plain.get(), 40);
  const int32_t plain_read = g_enc.back();
  g_enc.clear();
  iwh_sim_run(slip.get(), 40);
  const int32_t slip_read = g_enc.back();
  // The wheel turned as much (slip is the encoder's, not the wheel's); the firmware read 3/4.
  const iws_robot_state& a = state(iwh_sim_world(plain.get()), 1);
  const iws_robot_state& b = state(iwh_sim_world(slip.get()), 1);
  CHECK(a.encoder_ticks[0] == b.encoder_ticks[0]);
  CHECK(a.x == b.x);
  REQUIRE(plain_read > 500);
  CHECK(std::abs(slip_read - 0.75 * plain_read) <= 1.0);
  // Cleared: the ticks lost stay lost, new ones count in full (as many as the plain run's).
  iwh_sim_wheel_fault(slip.get(), 1, -1, IWH_FAULT_NONE, 0);
  g_enc.clear();
  iwh_sim_run(plain.get(), 10);
  const int32_t plain_gain = g_enc.back() - plain_read;
  g_enc.clear();
  iwh_sim_run(slip.get(), 10);
  CHECK(std::abs(g_enc.back() - slip_read - plain_gain) <= 1);

  SimPtr weak = make_sim(map.get(), {robot(5, 20, 0)});
  attach(weak.get(), 1, sensing_fw, "drive=0.8");
  REQUIRE(iwh_sim_wheel_fault(weak.get(), 1, 1, IWH_FAULT_WEAK_MOTOR, 0.5) == IWS_OK);
  iwh_sim_run(weak.get(), 60);
  const iws_robot_state& w = state(iwh_sim_world(weak.get()), 1);
  CHECK_THAT(w.motor_out[1], WithinRel(0.5 * w.motor_out[0], 1e-6));
  CHECK(w.dir < -0.1);  // the weak right wheel turns it to the right
  CHECK(iwh_sim_wheel_fault(weak.get(), 1, 2, IWH_FAULT_WEAK_MOTOR, 0.5) == IWS_ERR_ARGUMENT);
  CHECK(iwh_sim_wheel_fault(weak.get(), 1, 0, IWH_FAULT_WEAK_MOTOR, 1.5) == IWS_ERR_ARGUMENT);
  CHECK(iwh_sim_wheel_fault(weak.get(), 1, 0, IWH_FAULT_STUCK, 0.5) == IWS_ERR_ARGUMENT);
}

TEST_CASE("hal: injected noise has the stated deviation", "[hal][fault]") {
  MapPtr map = empty_map(20, 20);
  iws_robot_def parked = robot(20 - 2.0, 10, 0, 0.4, 0.4);  // faces the wall 2 m away
  parked.sensors[0] = iws_proximity_def_preset(0, 0, 0, 0, IWS_PRESET_DISTANCE);
  SimPtr sim = make_sim(map.get(), {parked});
  attach(sim.get(), 1, reading_fw);
  iwh_sim_fault(sim.get(), 1, 0, IWH_FAULT_NOISE, 50);  // sigma 50 mm
  g_reads.clear();
  iwh_sim_run(sim.get(), 4001);
  g_reads.erase(g_reads.begin());  // cycle 0 reads the initial state (no reading yet)
  double sum = 0, sum2 = 0;
  for (const iwh_proximity& r : g_reads) {
    const double e = r.value - 2000.0;
    sum += e;
    sum2 += e * e;
  }
  const double n = (double)g_reads.size();
  CHECK(n == 4000);
  // Sampling error of the deviation ~1.1%, of the mean 0.8 mm: bounds of about 5 sigma.
  CHECK_THAT(std::sqrt(sum2 / n - (sum / n) * (sum / n)), WithinRel(50.0, 0.06));
  CHECK_THAT(sum / n, WithinAbs(0.0, 5 * 50 / std::sqrt(n)));
  g_reads.clear();  // cleared: exact again
  iwh_sim_fault(sim.get(), 1, 0, IWH_FAULT_NONE, 0);
  iwh_sim_run(sim.get(), 3);
  for (const iwh_proximity& r : g_reads) CHECK(r.value == 2000);
}

namespace {
std::vector<std::string> g_lines;
void capture(void*, int robot_id, uint64_t t_us, const char* line) {
  g_lines.push_back(std::to_string(robot_id) + "@" + std::to_string(t_us) + ":" + line);
}
}  // namespace

TEST_CASE("hal: several instances keep their own state and parameters", "[hal]") {
  MapPtr map = empty_map(20, 20);
  SimPtr sim = make_sim(map.get(), {robot(5, 5, 0), robot(15, 15, 0)});
  iwh_sim_set_log(sim.get(), capture, nullptr);
  g_lines.clear();
  attach(sim.get(), 2, counting_fw, "every=2");
  attach(sim.get(), 1, counting_fw, "every=3");
  iws_error err;
  CHECK(iwh_sim_attach(sim.get(), 1, counting_fw, nullptr, &err) == IWS_ERR_VALUE);
  CHECK(iwh_sim_attach(sim.get(), 7, counting_fw, nullptr, &err) == IWS_ERR_ARGUMENT);
  CHECK(iwh_sim_attach(sim.get(), 2, counting_fw, "every", &err) != IWS_OK);
  iwh_sim_run(sim.get(), 6);
  // Robot 1 (every 3rd) runs before robot 2 (every 2nd) in each cycle.
  CHECK(g_lines == std::vector<std::string>{"2@100000:count 2", "1@200000:count 3",
                                            "2@300000:count 4", "1@500000:count 6",
                                            "2@500000:count 6"});
}

TEST_CASE("hal: a firmware that returns stops, and its motors are zeroed", "[hal]") {
  MapPtr map = empty_map(20, 20);
  SimPtr sim = make_sim(map.get(), {robot(5, 5, 0)});
  attach(sim.get(), 1, short_fw);
  // Three waits end three cycles; the fourth runs it to its return; then nothing is left to run.
  CHECK(iwh_sim_run(sim.get(), 10) == 4);
  CHECK(iwh_sim_running(sim.get(), 1) == 0);
  float l = -1, r = -1;
  iwh_sim_motors(sim.get(), 1, &l, &r);
  CHECK(l == 0.0f);
  CHECK(r == 0.0f);
}

TEST_CASE("joystick firmware: speed and acceleration limits", "[hal][joystick]") {
  MapPtr map = empty_map(100, 20);
  SimPtr sim = make_sim(map.get(), {robot(5, 10, 0)});
  attach(sim.get(), 1, iwfw_joystick_main, "max=0.8,accel=1.0");
  iwh_sim_set_joystick(sim.get(), 1, 0, 1);  // full forward
  std::vector<float> left;
  for (int n = 0; n < 12; ++n) {
    iwh_sim_run(sim.get(), 1);
    float l, r;
    iwh_sim_motors(sim.get(), 1, &l, &r);
    left.push_back(l);
    REQUIRE(l == r);
  }
  // 1.0 of full power per second at 100 ms cycles: +0.1 per cycle up to the 0.8 limit.
  for (int n = 0; n < 12; ++n) CHECK_THAT(left[(size_t)n], WithinAbs(std::fmin(0.1 * (n + 1), 0.8), 1e-6));
  iwh_sim_set_joystick(sim.get(), 1, 1, 1);  // forward and right: the left wheel leads
  iwh_sim_run(sim.get(), 20);
  float l, r;
  iwh_sim_motors(sim.get(), 1, &l, &r);
  CHECK_THAT(l, WithinAbs(0.8, 1e-6));
  CHECK_THAT(r, WithinAbs(0.2667, 1e-6));  // 0.8 * 0.5 / 1.5, in the HAL's steps of 1/10000
}

TEST_CASE("joystick firmware: a forward drive down the LIACC corridor, no collision",
          "[hal][joystick]") {
  MapPtr map = load_map(maps_dir() + "/IW_LIACC.xml");
  iws_robot_def chair = iws_robot_def_prototype(IWS_PRESET_SRF08);
  chair.x = 10.5, chair.y = 6.0;
  SimPtr sim = make_sim(map.get(), {chair}, true, 3);
  attach(sim.get(), 1, iwfw_joystick_main, "max=0.6");
  iwh_sim_set_joystick(sim.get(), 1, 0, 1);
  iwh_sim_run(sim.get(), 700);
  const iws_robot_state& s = state(iwh_sim_world(sim.get()), 1);
  CHECK(s.x > 30.0);
  CHECK(s.collisions == 0);
}

TEST_CASE("hal: a lockstep run is deterministic", "[hal][determinism]") {
  MapPtr map = load_map(maps_dir() + "/IW_LIACC.xml");
  auto run = [&](uint64_t seed) {
    iws_robot_def chair = iws_robot_def_prototype(IWS_PRESET_SRF08);
    chair.x = 10.5, chair.y = 6.0;
    SimPtr sim = make_sim(map.get(), {chair}, true, seed);
    attach(sim.get(), 1, iwfw_joystick_main);
    iwh_sim_fault(sim.get(), 1, 2, IWH_FAULT_NOISE, 30);
    for (int k = 0; k < 10; ++k) {
      iwh_sim_set_joystick(sim.get(), 1, 0.2f * (float)(k % 3 - 1), 0.7f);
      iwh_sim_run(sim.get(), 30);
    }
    return iws_world_hash(iwh_sim_world(sim.get()));
  };
  CHECK(run(8) == run(8));
  CHECK(run(8) != run(9));
}

namespace {

// A door of `kind` (1 sliding, 2 revolving) at (5, 5) with two side sensors, and a body that
// appears 0.8 m beside it and goes away again.
void door_kind_cycle(int kind, double com, bool sliding) {
  MapPtr map = empty_map(12, 10);
  iws_robot_def door = robot(5, 5, 0, 1.0, 0.1, com);
  door.type = IWS_ROBOT_DOOR;
  door.acceleration_curve = 0.2;
  door.encoder.wheel_radius = 0.05;
  door.sensor_count = 2;
  door.sensors[0] = iws_proximity_def_preset(0, 0, 0.05, deg(90), IWS_PRESET_SRF08);
  door.sensors[1] = iws_proximity_def_preset(1, 0, -0.05, deg(-90), IWS_PRESET_SRF08);
  for (int k = 0; k < 2; ++k) door.sensors[k].cone = deg(40), door.sensors[k].model.max_range = 2.5;
  SimPtr sim = make_sim(map.get(), {door});
  const std::string params = "kind=" + std::to_string(kind) +
                             ",hold=2,travel=1.0,wheel_radius=0.05,ticks_per_rev=1024,track=0.1";
  attach(sim.get(), 1, iwfw_door_main, params.c_str());
  iwh_sim_set_log(sim.get(), capture, nullptr);
  g_lines.clear();
  iwh_sim_run(sim.get(), 20);
  const iws_robot_state& d = state(iwh_sim_world(sim.get()), 1);
  CHECK(d.x == 5.0);  // nothing seen: closed
  CHECK(d.dir == 0.0);
  iws_world* w = iwh_sim_world_mutable(sim.get());
  iws_robot_def person = robot(sliding ? 4.6 : 5.0, 3.8, deg(90), 0.4, 0.4);
  person.type = IWS_ROBOT_REAL;
  person.id = 2;
  add(w, person);
  // Step until the door reports a state (it logs each change).
  auto until = [&](const char* what, int max_cycles) {
    for (int c = 0; c < max_cycles; ++c) {
      const std::string tail = std::string(":door: ") + what;  // the whole state name
      for (const std::string& l : g_lines)
        if (l.size() >= tail.size() && l.compare(l.size() - tail.size(), tail.size(), tail) == 0)
          return true;
      iwh_sim_run(sim.get(), 1);
    }
    return false;
  };
  REQUIRE(until("open", 400));
  iwh_sim_run(sim.get(), 5);  // the leaf settles (the motors' curve)
  if (sliding) CHECK(std::fabs(d.x - 6.0) < 0.05);  // slid its travel along itself
  else CHECK(std::fabs(d.dir - kPi / 2) < deg(3));  // turned a quarter about its middle
  CHECK(std::fabs(d.y - 5.0) < (sliding ? 1e-9 : 0.05));
  REQUIRE(iws_world_remove_robot(w, 2) == IWS_OK);
  g_lines.clear();
  REQUIRE(until("closed", 600));  // hold 2 s, then back
  iwh_sim_run(sim.get(), 5);
  CHECK(std::fabs(d.x - 5.0) < 0.05);
  CHECK(std::fabs(d.dir) < deg(3));
  CHECK(d.collisions == 0);
}

}  // namespace

TEST_CASE("door firmware: a sliding door slides open and back", "[hal][door]") {
  door_kind_cycle(1, 0.5, true);
}

TEST_CASE("door firmware: a revolving door turns a quarter and back", "[hal][door]") {
  door_kind_cycle(2, 0.5, false);
}
