// SPDX-License-Identifier: MIT
// Building large worlds: iws_world_pose_is_free's index against a brute-force check, through adds,
// steps, poses set and removals; iws_world_add_robots all or none; the robot limit.
#include <vector>

#include "iwsim/rng.h"
#include "support.hpp"

using namespace iwtest;

namespace {

// Free by brute force: the walls and limits (a world with no robot), then each robot alone.
int free_by_brute_force(const iws_map* map, const std::vector<iws_robot_def>& placed,
                        const iws_robot_def& probe, double x, double y, double dir) {
  WorldPtr empty = make_world(map);
  const int walls = iws_world_pose_is_free(empty.get(), &probe, x, y, dir);
  if (walls != 1) return walls;
  for (const iws_robot_def& d : placed) {
    WorldPtr one = make_world(map);
    add(one.get(), d);
    if (iws_world_pose_is_free(one.get(), &probe, x, y, dir) != 1) return 0;
  }
  return 1;
}

// The robots' definitions as they stand now (poses from the world).
std::vector<iws_robot_def> standing(const iws_world* w) {
  std::vector<iws_robot_def> out;
  int ids[256];
  const int n = iws_world_robot_ids(w, ids, 256);
  for (int i = 0; i < n; ++i) {
    iws_robot_def d = *iws_world_robot_def(w, ids[i]);
    const iws_robot_state& s = state(w, ids[i]);
    d.x = s.x, d.y = s.y, d.dir = s.dir;
    out.push_back(d);
  }
  return out;
}

}  // namespace

TEST_CASE("build: pose_is_free agrees with a brute-force check through adds, steps, poses and removals",
          "[build]") {
  MapPtr map = empty_map(30, 30);
  WorldPtr w = make_world(map.get(), false, 1, 200);
  iws_rng rng = iws_rng_seeded(7, 1);
  const iws_robot_def probe = robot(0, 0, 0, 1.2, 0.7, 0.8);
  auto check_many = [&](int queries) {
    const std::vector<iws_robot_def> placed = standing(w.get());
    int agree = 0, busy = 0;
    for (int q = 0; q < queries; ++q) {
      const double x = 1 + 28 * iws_rng_uniform(&rng), y = 1 + 28 * iws_rng_uniform(&rng);
      const double dir = 6.28 * iws_rng_uniform(&rng) - 3.14;
      const int fast = iws_world_pose_is_free(w.get(), &probe, x, y, dir);
      agree += fast == free_by_brute_force(map.get(), placed, probe, x, y, dir);
      busy += fast == 0;
    }
    CHECK(agree == queries);
    return busy;
  };
  // Placing with a check before each add: the index follows every add.
  int placed = 0;
  for (int k = 0; k < 400 && placed < 60; ++k) {
    iws_robot_def d = robot(1 + 28 * iws_rng_uniform(&rng), 1 + 28 * iws_rng_uniform(&rng),
                            6.28 * iws_rng_uniform(&rng), 1.0, 0.6, 0.8);
    if (iws_world_pose_is_free(w.get(), &d, d.x, d.y, d.dir) != 1) continue;
    add(w.get(), d);
    ++placed;
  }
  REQUIRE(placed == 60);
  CHECK(check_many(150) > 10);  // some queries do hit a robot
  // A step moves them: the index is rebuilt from where they stand.
  int ids[256];
  const int n = iws_world_robot_ids(w.get(), ids, 256);
  for (int i = 0; i < n; ++i) iws_world_set_motors(w.get(), ids[i], 0.15, 0.1);
  for (int s = 0; s < 15; ++s) iws_world_step(w.get());
  check_many(100);
  // A removal and a robot moved by hand (a Real robot's pose set).
  iws_world_remove_robot(w.get(), ids[3]);
  iws_robot_def real = robot(15, 15, 0, 1.0, 0.6, 0.8);
  real.type = IWS_ROBOT_REAL;
  const int rid = add(w.get(), real);
  iws_world_pose_is_free(w.get(), &probe, 15, 15, 0);  // the index is built with it at (15, 15)
  REQUIRE(iws_world_set_pose(w.get(), rid, 5, 25, 1.0) == IWS_OK);
  CHECK(iws_world_pose_is_free(w.get(), &probe, 5, 25, 1.0) == 0);
  check_many(100);
}

TEST_CASE("build: add_robots adds all or none, explicit ids first", "[build]") {
  MapPtr map = empty_map(50, 50);
  WorldPtr w = make_world(map.get(), false, 1, 10);
  std::vector<iws_robot_def> defs;
  for (int k = 0; k < 4; ++k) defs.push_back(robot(5 + 5 * k, 10, 0));
  defs[1].id = 1;  // the batch names 1: the id-0 robots take 2, 3, 4
  int ids[4] = {0, 0, 0, 0};
  iws_error err;
  REQUIRE(iws_world_add_robots(w.get(), defs.data(), 4, ids, &err) == IWS_OK);
  CHECK(ids[0] == 2);
  CHECK(ids[1] == 1);
  CHECK(ids[2] == 3);
  CHECK(ids[3] == 4);
  // A bad definition in the middle: nothing is added, the message names it.
  std::vector<iws_robot_def> bad = {robot(5, 30, 0), robot(10, 30, 0), robot(15, 30, 0)};
  bad[1].width = -1;
  CHECK(iws_world_add_robots(w.get(), bad.data(), 3, nullptr, &err) == IWS_ERR_VALUE);
  CHECK(std::string(err.message).rfind("robot 1 of 3: ", 0) == 0);
  CHECK(iws_world_robot_count(w.get()) == 4);
  // An id taken, an id twice, more than fit: refused, nothing added.
  bad[1] = robot(10, 30, 0);
  bad[1].id = 3;
  CHECK(iws_world_add_robots(w.get(), bad.data(), 3, nullptr, &err) == IWS_ERR_VALUE);
  bad[1].id = 9;
  bad[2].id = 9;
  CHECK(iws_world_add_robots(w.get(), bad.data(), 3, nullptr, &err) == IWS_ERR_VALUE);
  std::vector<iws_robot_def> many(7, robot(40, 40, 0));
  CHECK(iws_world_add_robots(w.get(), many.data(), 7, nullptr, &err) == IWS_ERR_LIMIT);
  CHECK(iws_world_robot_count(w.get()) == 4);
}

TEST_CASE("build: more than 65,535 robots and ids past 65,535 are allowed, up to IWS_MAX_ROBOTS",
          "[build][limits]") {
  MapPtr map = empty_map(50, 50);
  iws_world_def def = iws_world_def_default();
  iws_world* raw = nullptr;
  iws_error err;
  def.max_robots = IWS_MAX_ROBOTS + 1;
  CHECK(iws_world_create(&def, map.get(), &raw, &err) == IWS_ERR_VALUE);
  def.max_robots = 70000;  // capacity is reserved, not touched: a few robots cost what they use
  REQUIRE(iws_world_create(&def, map.get(), &raw, &err) == IWS_OK);
  WorldPtr w(raw);
  iws_robot_def d = robot(10, 10, 0);
  d.id = 100000;
  CHECK(add(w.get(), d) == 100000);
  d = robot(20, 20, 0);
  d.id = IWS_MAX_ROBOTS;
  CHECK(add(w.get(), d) == IWS_MAX_ROBOTS);
  d = robot(30, 30, 0);
  d.id = IWS_MAX_ROBOTS + 1;
  CHECK(iws_world_add_robot(w.get(), &d, nullptr, &err) == IWS_ERR_VALUE);
  d.id = 0;
  CHECK(add(w.get(), d) == 1);
  iws_world_step(w.get());
  CHECK(state(w.get(), 100000).x == 10);
}
