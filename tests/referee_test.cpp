// SPDX-License-Identifier: MIT
// iwsimd's Ciber-Rato referee: the way back (PathGraph) against hand-computed lengths, and the
// competitive score, times, visited targets and states, cycle by cycle.
#include <cmath>
#include <limits>

#include "path_graph.hpp"
#include "referee.hpp"
#include "support.hpp"

using namespace iwtest;
using Catch::Matchers::WithinAbs;
using iwsd::Phase;

namespace {

// 20 x 10 m with a block from the floor, x in [9, 11], up to y = 6; a target right of it.
MapPtr block_lab(bool with_target = true) {
  MapPtr m = empty_map(20, 10);
  iws_error err;
  REQUIRE(iws_map_add_box(m.get(), 1.0, 9, 0, 11, 6, &err) == IWS_OK);
  if (with_target) REQUIRE(iws_map_add_target(m.get(), iws_target{15, 3, 1.5}, &err) == IWS_OK);
  return m;
}

// Around the block's top: the path turns at both top corners' nodes, each pushed out
// diagonally to the offset square's corner (a = clearance on each axis, plus 0.1%).
double around_block(double r) {
  const double a = r * 1.001;
  return 2 * std::hypot(4 - a, 3 + a) + 2 + 2 * a;
}

// Ciber-Rato's parameters with a wall and a robot charged differently, so a test tells them apart.
iws_params distinct_penalties() {
  iws_params p = iws_params_default();
  p.collision_wall_penalty = 5;
  p.collision_robot_penalty = 7;
  return p;
}

// A Real disc of diameter 0.6 (its agent gives its pose).
iws_robot_def real_disc(double x, double y) {
  iws_robot_def d = disc(x, y, 0, 0.6);
  d.type = IWS_ROBOT_REAL;
  return d;
}

}  // namespace

TEST_CASE("path graph: straight where the way is open, round the corners where it is not", "[referee][path]") {
  MapPtr map = block_lab();
  const iwsd::PathGraph g(map.get(), 0.3);
  CHECK(g.nodes() == 2);  // the block's top corners; its foot is at the lab's limit
  const auto f = g.field_to({5, 3});
  CHECK_THAT(g.distance(f, {5, 8}), WithinAbs(5.0, 1e-12));
  CHECK_THAT(g.distance(f, {15, 3}), WithinAbs(around_block(0.3), 1e-9));
  CHECK(around_block(0.3) > 10.0 + 2 * 0.3);
  // A wider robot needs more room round the corners: a longer way.
  const iwsd::PathGraph wide(map.get(), 0.6);
  CHECK_THAT(wide.distance(wide.field_to({5, 3}), {15, 3}), WithinAbs(around_block(0.6), 1e-9));
  // From a point nearer the face than the clearance (a robot pressed against it): still a way.
  CHECK(std::isfinite(g.distance(f, {11.1, 3})));
  CHECK(g.distance(f, {10, 3}) == std::numeric_limits<double>::infinity());  // inside the block
}

TEST_CASE("path graph: a lab cut in two has no way across", "[referee][path]") {
  MapPtr map = empty_map(20, 10);
  iws_error err;
  REQUIRE(iws_map_add_box(map.get(), 1.0, 9, 0, 11, 10, &err) == IWS_OK);
  const iwsd::PathGraph g(map.get(), 0.3);
  const auto f = g.field_to({5, 3});
  CHECK(g.distance(f, {15, 3}) == std::numeric_limits<double>::infinity());
  CHECK_THAT(g.distance(f, {5, 7}), WithinAbs(4.0, 1e-12));
}

TEST_CASE("path graph: the 2008 lab's ways are symmetric and obey the triangle inequality", "[referee][path]") {
  MapPtr map = load_map(data_dir() + "/ciberrato-labs/CiberRato2008/Ciber2008_FinalLab.xml");
  const iwsd::PathGraph g(map.get(), 0.5);
  REQUIRE(g.nodes() > 10);
  const auto f = g.field_to({2.4, 12.8});
  const double d = g.distance(f, {7.5, 12});
  CHECK(d >= std::hypot(7.5 - 2.4, 12 - 12.8));  // never shorter than the straight line
  CHECK(std::isfinite(d));
  // A shortest way is the same both ways, and no way through a third point is shorter.
  const auto from_target = g.field_to({7.5, 12});
  CHECK_THAT(g.distance(from_target, {2.4, 12.8}), WithinAbs(d, 1e-9));
  const auto from_second = g.field_to({18.1, 5.9});
  CHECK(d <= g.distance(from_second, {2.4, 12.8}) + g.distance(from_second, {7.5, 12}) + 1e-9);
  CHECK(d > 1.5 * std::hypot(7.5 - 2.4, 12 - 12.8));  // the maze's walls lie between them
}

TEST_CASE("referee: Ciber-Rato's competitive score, times, visits and states", "[referee]") {
  MapPtr map = block_lab();
  WorldPtr w = make_world(map.get());
  const int real = add(w.get(), real_disc(5, 3));
  iwsd::Referee ref(map.get(), distinct_penalties());
  ref.sync(w.get());
  const iwsd::Standing& s = *ref.standing(real);
  CHECK(s.phase == Phase::Stopped);
  CHECK(s.score == 0);  // Ciber-Rato's before the first step (then 100 a target and 100 home)
  CHECK(s.visited == "0");
  int time = 0;
  // One cycle: the agent's pose and LEDs, the step, the score, then the state.
  auto cycle = [&](double x, double y, int leds, bool returning_heard = false, int sim_time = 0) {
    ref.sync(w.get());
    iws_world_set_pose(w.get(), real, x, y, 0);
    iws_world_step(w.get());
    ++time;
    ref.score(w.get(), real, leds, returning_heard, time, sim_time);
    ref.update_phase(w.get(), real, leds, true);
  };
  cycle(6, 3, 0);
  CHECK(s.phase == Phase::Running);
  CHECK(s.score == 200);
  CHECK(s.arrival_time == 1);  // counts up until a target is visited
  cycle(6, 3, iwsd::kVisitingLed);  // visiting away from the target: 5 more
  CHECK(s.score == 100 + 205);
  cycle(15, 3, 0);
  CHECK(s.score == 205);
  CHECK(s.visited == "0");  // being there is not visiting: the LED says so
  cycle(15, 3, iwsd::kVisitingLed);
  CHECK(s.visited == "1");
  CHECK(s.score == 100 + 105);
  CHECK(s.arrival_time == 3);  // the last cycle with nothing visited
  cycle(15, 3, iwsd::kReturningLed, true);  // the return begins: 100 off, the way back is whole
  CHECK(s.phase == Phase::Returning);
  CHECK(s.score == 5 + 100);
  CHECK_THAT(s.way_back_at_start, WithinAbs(around_block(0.3), 1e-9));
  cycle(10, 8, iwsd::kReturningLed);  // from here the start is in sight
  const int term = (int)(100 * std::hypot(5, 5) / around_block(0.3));
  CHECK(s.score == 5 + term);
  CHECK(s.returning_time == 1);
  cycle(5, 3, iwsd::kReturningLed);
  CHECK(s.score == 5);
  CHECK(s.returning_time == 2);
  cycle(5, 3, iwsd::kReturningLed | iwsd::kEndLed);
  CHECK(s.phase == Phase::Finished);
  // Finished: held where it is, nothing scored any more.
  cycle(8, 8, iwsd::kVisitingLed);
  CHECK(state(w.get(), real).x == 5.0);
  CHECK(s.score == 5);
  CHECK(s.returning_time == 3);
}

TEST_CASE("referee: collisions cost the wall's or the robot's penalty once per contact", "[referee]") {
  MapPtr map = block_lab();
  WorldPtr w = make_world(map.get());
  const int chair = add(w.get(), disc(7.9, 3, 0, 1.0));  // 0.6 m from the block's face
  const int other = add(w.get(), disc(5.0, 8.0, 0, 1.0));
  iwsd::Referee ref(map.get(), distinct_penalties());
  int time = 0;
  auto run = [&](int cycles) {
    for (int n = 0; n < cycles; ++n) {
      ref.sync(w.get());
      iws_world_step(w.get());
      ++time;
      ref.score(w.get(), chair, 0, false, time, 0);
      ref.score(w.get(), other, 0, false, time, 0);
      ref.update_phase(w.get(), chair, 0, true);
      ref.update_phase(w.get(), other, 0, true);
    }
  };
  iws_world_set_motors(w.get(), chair, 0.15, 0.15);
  run(80);  // pushes against the block for many cycles: one contact
  REQUIRE(state(w.get(), chair).collision == 1);
  CHECK(ref.standing(chair)->collisions == 1);
  CHECK(ref.standing(chair)->score == 200 + 5);
  // Back off, then drive into the other robot.
  iws_world_set_motors(w.get(), chair, -0.15, -0.15);
  run(10);
  iws_world_place(w.get(), chair, 3.0, 8.0, 0);
  iws_world_set_motors(w.get(), chair, 0.15, 0.15);
  run(80);
  REQUIRE(state(w.get(), chair).contact == IWS_CONTACT_BODY);
  CHECK(ref.standing(chair)->collisions == 2);
  CHECK(ref.standing(chair)->score == 200 + 5 + 7);
  CHECK(ref.standing(other)->score == 200);  // touched, but it never moved: no fault
  CHECK(ref.standing(other)->collisions == 0);
  // Stopped: the score stays, the state comes back.
  ref.update_phase(w.get(), chair, 0, false);
  CHECK(ref.standing(chair)->phase == Phase::Stopped);
  ref.update_phase(w.get(), chair, 0, true);
  CHECK(ref.standing(chair)->phase == Phase::Running);
  // A robot that leaves the world is forgotten.
  iws_world_remove_robot(w.get(), other);
  ref.sync(w.get());
  CHECK(ref.standing(other) == nullptr);
}

TEST_CASE("referee: Ciber-Rato flags a robot contact on the robot moving towards the other",
          "[referee][collision]") {
  MapPtr map = empty_map(20, 10);
  WorldPtr w = make_world(map.get());
  // Robots a hair apart in a row, all heading +x: `rammer` drives into `parked`; `chaser` runs
  // into `leader`, which drives on slowly; `backer` backs into `post`.
  const int rammer = add(w.get(), disc(2.0, 2, 0)), parked = add(w.get(), disc(3.01, 2, 0));
  const int chaser = add(w.get(), disc(2.0, 5, 0)), leader = add(w.get(), disc(3.01, 5, 0));
  const int post = add(w.get(), disc(2.0, 8, 0)), backer = add(w.get(), disc(3.01, 8, 0));
  iws_world_set_motors(w.get(), rammer, 1, 1);
  iws_world_set_motors(w.get(), chaser, 1, 1);
  iws_world_set_motors(w.get(), leader, 0.1, 0.1);
  iws_world_set_motors(w.get(), backer, -1, -1);
  iws_world_step(w.get());
  // The world flags both bodies of each contact.
  for (int id : {rammer, parked, chaser, leader, post, backer})
    REQUIRE(state(w.get(), id).contact == IWS_CONTACT_BODY);
  iwsd::CiberViews views;  // the cycle's cache must answer as ciber_view does
  auto flagged = [&](int id) {
    iws_robot_state scratch, scratch2;
    const iws_robot_state& v = *iwsd::ciber_view(w.get(), id, &scratch);
    CHECK(v.collision == (v.contact != 0));
    CHECK(v.x == state(w.get(), id).x);  // a copy: nothing else changes
    const iws_robot_state& kept = *views.view(w.get(), id, &scratch2);
    CHECK(kept.collision == v.collision);
    CHECK(kept.contact == v.contact);
    CHECK(views.view(w.get(), id, &scratch2)->collision == v.collision);  // asked again
    return v.collision != 0;
  };
  CHECK(flagged(rammer));
  CHECK_FALSE(flagged(parked));  // it stood still
  CHECK(flagged(chaser));
  CHECK_FALSE(flagged(leader));  // it moved away from the robot behind it
  CHECK(flagged(backer));        // backing: the robot behind it is the way it moves
  CHECK_FALSE(flagged(post));
  // A wall contact counts whatever the robot does.
  const int stuck = add(w.get(), disc(19.49, 2, 0));
  iws_world_set_motors(w.get(), stuck, 1, 1);
  iws_world_step(w.get());
  REQUIRE(state(w.get(), stuck).contact & IWS_CONTACT_WALL);
  CHECK(flagged(stuck));
}

TEST_CASE("referee: the returning LED away from a target finishes; returning at SimTime costs 15",
          "[referee]") {
  MapPtr map = block_lab();
  WorldPtr w = make_world(map.get());
  const int a = add(w.get(), real_disc(5, 3));
  const int b = add(w.get(), real_disc(5, 8));
  iwsd::Referee ref(map.get(), iws_params_default());
  int time = 0;
  auto cycle = [&](int id, double x, double y, int leds, int sim_time = 0) {
    ref.sync(w.get());
    iws_world_set_pose(w.get(), id, x, y, 0);
    iws_world_step(w.get());
    ++time;
    ref.score(w.get(), id, leds, (leds & iwsd::kReturningLed) != 0, time, sim_time);
    ref.update_phase(w.get(), id, leds, true);
  };
  cycle(a, 6, 3, iwsd::kReturningLed);  // not at a target, nothing visited
  CHECK(ref.standing(a)->phase == Phase::Finished);
  CHECK(ref.standing(a)->score == 200);
  cycle(b, 15, 3, iwsd::kVisitingLed);
  cycle(b, 15, 3, iwsd::kReturningLed);
  REQUIRE(ref.standing(b)->phase == Phase::Returning);
  const int before = ref.standing(b)->score;
  cycle(b, 15, 3, 0, /*sim_time=*/time + 1);  // the last cycle, still returning
  CHECK(ref.standing(b)->score == before + 15);
}

TEST_CASE("referee: ways back are bounded: a huge lab has none, a flood of sizes keeps few graphs",
          "[referee][limits]") {
  iws_error err;
  MapPtr huge = empty_map(1000, 1000);
  for (int k = 0; k < 1100; ++k) {  // 4400 corners
    const double x = 1 + (k % 30) * 30, y = 1 + (k / 30) * 20;
    REQUIRE(iws_map_add_box(huge.get(), 1, x, y, x + 1, y + 1, &err) == IWS_OK);
  }
  iwsd::WayBacks none(huge.get());
  CHECK_FALSE(none.enabled());
  none.enter(1, 0.5, {500, 500});
  CHECK(std::isinf(none.distance(1, {501, 500})));

  MapPtr lab = block_lab();
  iwsd::WayBacks ways(lab.get());
  REQUIRE(ways.enabled());
  for (int id = 1; id <= 60; ++id) {  // sixty robots of sixty sizes come and go
    ways.enter(id, 0.2 + 0.001 * id, {5, 3});
    CHECK(ways.cached() <= (size_t)iwsd::WayBacks::kMaxCached);
    CHECK(ways.builders() <= (size_t)iwsd::WayBacks::kMaxCached);
    if (id % 2) CHECK(ways.distance(id, {5, 3}) == 0);  // its own start: no way to go
    ways.forget(id);
  }
  ways.enter(99, 0.3, {5, 3});  // the same answer as a graph built on the spot
  const iwsd::PathGraph direct(lab.get(), 0.3);
  CHECK(ways.distance(99, {15, 3}) == direct.distance(direct.field_to({5, 3}), {15, 3}));
}

TEST_CASE("referee: a way back being built survives its map going (the builders read a copy)",
          "[referee][limits]") {
  MapPtr lab = block_lab();
  const iwsd::PathGraph direct(lab.get(), 0.4);
  const double want = direct.distance(direct.field_to({5, 3}), {15, 3});
  auto ways = std::make_unique<iwsd::WayBacks>(lab.get());
  ways->enter(1, 0.4, {5, 3});
  lab.reset();  // iwsimd's exit destroyed its map while a builder ran (a hang at SIGTERM)
  CHECK(ways->distance(1, {15, 3}) == want);
  ways.reset();
}
