// SPDX-License-Identifier: MIT
// Motors (seed eq 4.4, Fig 4.8), kinematics and the Euler pose update against closed forms.
#include "support.hpp"

using namespace iwtest;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// Steps until the motor output first reaches 99% of a full-power step input.
int steps_to_99(double curve) {
  MapPtr map = empty_map(1000, 1000);
  WorldPtr w = make_world(map.get());
  iws_robot_def d = robot(10, 500, 0);
  d.acceleration_curve = curve;
  int id = add(w.get(), d);
  iws_world_set_motors(w.get(), id, 0.15, 0.15);
  for (int n = 1; n <= 1000; ++n) {
    iws_world_step(w.get());
    if (state(w.get(), id).motor_out[0] >= 0.99 * 0.15) return n;
  }
  return -1;
}

}  // namespace

TEST_CASE("motor: curve 0.2 reaches 99% of a full input after 3 steps (Fig 4.8)", "[motor]") {
  CHECK(steps_to_99(0.2) == 3);
}

TEST_CASE("motor: curve 0.8 reaches 99% of a full input after 21 steps (Fig 4.8)", "[motor]") {
  CHECK(steps_to_99(0.8) == 21);
}

TEST_CASE("motor: output follows out = (1-c) in + c out_prev exactly", "[motor]") {
  MapPtr map = empty_map(1000, 1000);
  WorldPtr w = make_world(map.get());
  iws_robot_def d = robot(10, 500, 0);
  d.acceleration_curve = 0.5;
  int id = add(w.get(), d);
  const double inputs[] = {0.1, 0.1, -0.05, 0.3 /* clamped to 0.15 */, 0.0};
  double expect = 0;
  for (double in : inputs) {
    iws_world_set_motors(w.get(), id, in, -in);
    iws_world_step(w.get());
    double clamped = in > 0.15 ? 0.15 : in;
    expect = 0.5 * clamped + 0.5 * expect;
    CHECK(state(w.get(), id).motor_out[0] == expect);
    CHECK(state(w.get(), id).motor_out[1] == -expect);
    CHECK(state(w.get(), id).motor_in[0] == clamped);
  }
}

TEST_CASE("motor: the 10-90% rise time with curve 0.83 matches the analytic value", "[motor][7.2]") {
  // Speed fraction after n steps is 1 - c^n; the crossings of 10% and 90% are at
  // n = ln(0.9)/ln(c) and ln(0.1)/ln(c), so the rise time is dt * ln(1/9)/ln(c) = 1.179 s.
  const double c = 0.83, dt = 0.1;
  const double analytic = dt * std::log(0.1 / 0.9) / std::log(c);
  MapPtr map = empty_map(1000, 1000);
  WorldPtr w = make_world(map.get());
  iws_robot_def d = robot(10, 500, 0);
  d.acceleration_curve = c;
  d.max_speed = 0.49;
  int id = add(w.get(), d);
  iws_world_set_motors(w.get(), id, 0.15, 0.15);
  double prev_v = 0, t10 = -1, t90 = -1;
  for (int n = 1; n <= 100; ++n) {
    iws_world_step(w.get());
    double v = state(w.get(), id).v / 0.49;
    // Linear interpolation between samples, as one reads a 100 ms odometry log.
    auto cross = [&](double level) { return dt * (n - 1 + (level - prev_v) / (v - prev_v)); };
    if (t10 < 0 && v >= 0.1) t10 = cross(0.1);
    if (t90 < 0 && v >= 0.9) t90 = cross(0.9);
    prev_v = v;
  }
  REQUIRE(t10 > 0);
  REQUIRE(t90 > 0);
  CHECK_THAT(t90 - t10, WithinAbs(analytic, 0.01));
  CHECK_THAT(analytic, WithinAbs(1.1792, 0.0005));
}

TEST_CASE("motion: a straight run at full power covers MaxSpeed * t", "[motion]") {
  MapPtr map = empty_map(1000, 1000);
  WorldPtr w = make_world(map.get());
  iws_robot_def d = robot(10, 500, deg(30));
  d.max_speed = 0.8;
  int id = add(w.get(), d);
  iws_world_set_motors(w.get(), id, 0.15, 0.15);
  for (int n = 0; n < 500; ++n) iws_world_step(w.get());
  const iws_robot_state& s = state(w.get(), id);
  CHECK_THAT(s.v, WithinAbs(0.8, 1e-15));
  CHECK(s.omega == 0.0);
  CHECK_THAT(s.x, WithinAbs(10 + 0.8 * 50 * std::cos(deg(30)), 1e-9));
  CHECK_THAT(s.y, WithinAbs(500 + 0.8 * 50 * std::sin(deg(30)), 1e-9));
  CHECK_THAT(s.dir, WithinAbs(deg(30), 1e-15));
  CHECK_THAT(s.path_length, WithinAbs(40.0, 1e-9));
}

TEST_CASE("motion: a spin in place turns at 2 MaxSpeed / Height and stays put", "[motion]") {
  MapPtr map = empty_map(100, 100);
  WorldPtr w = make_world(map.get());
  iws_robot_def d = robot(50, 50, 0, 1.04, 0.66, 0.81);
  int id = add(w.get(), d);
  iws_world_set_motors(w.get(), id, -0.15, 0.15);
  const double omega = 2 * 0.5 / 0.66;
  double expect = 0;
  for (int n = 0; n < 100; ++n) {
    iws_world_step(w.get());
    expect += omega * 0.1;
    if (expect > kPi) expect -= 2 * kPi;
    const iws_robot_state& s = state(w.get(), id);
    REQUIRE(s.x == 50.0);
    REQUIRE(s.y == 50.0);
    REQUIRE_THAT(s.dir, WithinAbs(expect, 1e-12));
    REQUIRE(s.dir > -kPi);
    REQUIRE(s.dir <= kPi);
  }
  CHECK_THAT(state(w.get(), id).omega, WithinAbs(omega, 1e-15));
}

TEST_CASE("motion: an arc matches the closed form of the Euler update", "[motion]") {
  // With constant v and omega, x_n = x0 + v dt sum_k cos(th0 + k phi), phi = omega dt, and the
  // sum is sin(n phi / 2) / sin(phi / 2) * cos(th0 + (n - 1) phi / 2).
  MapPtr map = empty_map(100, 100);
  WorldPtr w = make_world(map.get());
  const double th0 = deg(-20);
  iws_robot_def d = robot(50, 50, th0, 1.0, 0.6);
  int id = add(w.get(), d);
  iws_world_set_motors(w.get(), id, 0.05, 0.1);
  const double vl = 0.5 * 0.05 / 0.15, vr = 0.5 * 0.1 / 0.15;
  const double v = (vl + vr) / 2, omega = (vr - vl) / 0.6, phi = omega * 0.1;
  const int n = 37;
  for (int k = 0; k < n; ++k) iws_world_step(w.get());
  const double ratio = std::sin(n * phi / 2) / std::sin(phi / 2);
  const double xs = 50 + v * 0.1 * ratio * std::cos(th0 + (n - 1) * phi / 2);
  const double ys = 50 + v * 0.1 * ratio * std::sin(th0 + (n - 1) * phi / 2);
  const iws_robot_state& s = state(w.get(), id);
  CHECK_THAT(s.x, WithinAbs(xs, 1e-10));
  CHECK_THAT(s.y, WithinAbs(ys, 1e-10));
  CHECK_THAT(s.dir, WithinAbs(th0 + n * phi, 1e-12));
  // And the discrete path stays within v dt of the continuous circle of radius v / omega.
  const double r = v / omega;
  const double cx = 50 - r * std::sin(th0), cy = 50 + r * std::cos(th0);
  CHECK_THAT(std::hypot(s.x - cx, s.y - cy), WithinAbs(r, v * 0.1));
}

TEST_CASE("motion: encoders count the wheel travel in ticks", "[motion][encoder]") {
  MapPtr map = empty_map(1000, 1000);
  WorldPtr w = make_world(map.get());
  iws_robot_def d = robot(10, 500, 0);
  d.encoder.wheel_radius = 0.2;
  d.encoder.ticks_per_rev = 500;
  int id = add(w.get(), d);
  iws_world_set_motors(w.get(), id, 0.15, 0.075);
  for (int n = 0; n < 100; ++n) iws_world_step(w.get());
  const double per_tick = 2 * kPi * 0.2 / 500;
  const iws_robot_state& s = state(w.get(), id);
  CHECK(s.encoder_ticks[0] == (int64_t)std::floor(0.5 * 10 / per_tick));
  CHECK(s.encoder_ticks[1] == (int64_t)std::floor(0.25 * 10 / per_tick));
}

TEST_CASE("motion: encoder slip noise has the stated spread and is off with noise off",
          "[encoder][noise]") {
  MapPtr map = empty_map(100, 100);
  const double per_tick = 2 * kPi * 0.17 / 1024;
  auto ticks = [&](bool noisy, uint64_t seed) {
    WorldPtr w = make_world(map.get(), noisy, seed);
    iws_robot_def d = robot(10, 50, 0);
    d.encoder.slip_sd = 0.05;
    int id = add(w.get(), d);
    iws_world_set_motors(w.get(), id, 0.15, 0.15);
    for (int n = 0; n < 100; ++n) iws_world_step(w.get());
    return (double)state(w.get(), id).encoder_ticks[0];
  };
  const double exact = std::floor(5.0 / per_tick);
  CHECK(ticks(false, 1) == exact);
  CHECK(ticks(false, 2) == exact);
  // 100 steps of 0.05 m, each scaled by 1 + N(0, 0.05): sigma = 0.05 * 0.05 * 10 m = 24 ticks.
  const int runs = 200;
  double sum = 0, sum2 = 0;
  for (int seed = 1; seed <= runs; ++seed) {
    const double dev = ticks(true, (uint64_t)seed) - exact;
    sum += dev;
    sum2 += dev * dev;
  }
  const double sigma = 0.05 * 0.05 * 10 / per_tick;
  CHECK_THAT(std::sqrt(sum2 / runs - (sum / runs) * (sum / runs)), WithinRel(sigma, 0.2));
  CHECK(std::fabs(sum / runs) < 4 * sigma / std::sqrt(runs) + 1);
}

TEST_CASE("motion: a held robot keeps its pose while its motors filter on", "[motion][hold]") {
  MapPtr map = empty_map(28, 14);
  WorldPtr w = make_world(map.get());
  iws_robot_def d = robot(5, 7, 0);
  d.acceleration_curve = 0.5;
  const int id = add(w.get(), d);
  iws_robot_def r = robot(10, 7, 0);
  r.type = IWS_ROBOT_REAL;
  const int real = add(w.get(), r);
  iws_world_set_motors(w.get(), id, 0.15, 0.1);
  for (int n = 0; n < 5; ++n) iws_world_step(w.get());
  const iws_robot_state before = state(w.get(), id);
  REQUIRE(before.x > 5.0);
  REQUIRE(iws_world_hold(w.get(), id, 1) == IWS_OK);
  REQUIRE(iws_world_hold(w.get(), real, 1) == IWS_OK);
  iws_world_set_pose(w.get(), real, 12, 8, 1);
  for (int n = 0; n < 5; ++n) iws_world_step(w.get());
  const iws_robot_state& held = state(w.get(), id);
  CHECK(held.x == before.x);
  CHECK(held.y == before.y);
  CHECK(held.dir == before.dir);
  CHECK(held.v == 0);
  CHECK(held.encoder_ticks[0] == before.encoder_ticks[0]);
  CHECK(held.motor_out[0] > before.motor_out[0]);  // still filtering towards 0.15
  CHECK(state(w.get(), real).x == 10.0);
  const uint64_t h_held = iws_world_hash(w.get());
  REQUIRE(iws_world_hold(w.get(), id, 0) == IWS_OK);
  CHECK(iws_world_hash(w.get()) != h_held);  // the hold is part of the state
  iws_world_step(w.get());
  CHECK(state(w.get(), id).x > before.x);
  CHECK(iws_world_hold(w.get(), 99, 1) == IWS_ERR_ARGUMENT);
}
