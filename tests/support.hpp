// SPDX-License-Identifier: MIT
// Helpers shared by the Catch2 tests: owned worlds and maps, quick robot definitions.
#pragma once
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "iwsim/iwsim.h"

namespace iwtest {

constexpr double kPi = 3.14159265358979323846;
inline double deg(double d) { return d * kPi / 180.0; }

struct MapDeleter { void operator()(iws_map* m) const { iws_map_destroy(m); } };
struct WorldDeleter { void operator()(iws_world* w) const { iws_world_destroy(w); } };
using MapPtr = std::unique_ptr<iws_map, MapDeleter>;
using WorldPtr = std::unique_ptr<iws_world, WorldDeleter>;

inline std::string data_dir() { return IWSIM_TEST_DATA; }
inline std::string maps_dir() { return IWSIM_MAPS; }

inline MapPtr load_map(const std::string& path) {
  iws_map* m = nullptr;
  iws_error err;
  INFO(path);
  REQUIRE(iws_map_load_lab(path.c_str(), &m, &err) == IWS_OK);
  return MapPtr(m);
}

inline MapPtr empty_map(double w = 100, double h = 100) {
  iws_error err;
  MapPtr m(iws_map_create("empty", w, h, &err));
  REQUIRE(m);
  return m;
}

inline WorldPtr make_world(const iws_map* map, bool noise = false, uint64_t seed = 1,
                           int max_robots = 64) {
  iws_world_def def = iws_world_def_default();
  def.noise = noise ? 1 : 0;
  def.seed = seed;
  def.max_robots = max_robots;
  iws_world* w = nullptr;
  iws_error err{};
  const iws_status st = iws_world_create(&def, map, &w, &err);
  INFO(err.message);  // INFO reads its message here: after the call, not before
  REQUIRE(st == IWS_OK);
  return WorldPtr(w);
}

// A robot with an ideal distance sensor set (so tests read metres), at a pose (m, m, rad).
inline iws_robot_def robot(double x, double y, double dir, double width = 1.0,
                           double height = 1.0, double com = 0.5) {
  iws_robot_def d = iws_robot_def_default();
  d.x = x;
  d.y = y;
  d.dir = dir;
  d.width = width;
  d.height = height;
  d.com = com;
  d.acceleration_curve = 0.0;
  d.sensor_count = 1;
  d.sensors[0] = iws_proximity_def_preset(0, 0, 0, 0, IWS_PRESET_DISTANCE);
  return d;
}

// A disc body of `diameter` (m) with robot()'s one distance sensor.
inline iws_robot_def disc(double x, double y, double dir, double diameter = 1.0) {
  iws_robot_def d = robot(x, y, dir, diameter, diameter, 0.5);
  d.shape = IWS_BODY_DISC;
  return d;
}

// Ciber-Rato's robot: a disc of diameter 1 with its four IR sensors on the rim (0, 60, -60, 180
// degrees), cone 60, 1/d output, its geometry.
inline iws_robot_def ciber_robot(double x, double y, double dir) {
  iws_robot_def d = disc(x, y, dir);
  d.sensor_count = 4;
  const double angles[4] = {0, 60, -60, 180};
  for (int k = 0; k < 4; ++k) {
    const double a = deg(angles[k]);
    d.sensors[k] = iws_proximity_def_preset(k, 0.5 * std::cos(a), 0.5 * std::sin(a), a,
                                            IWS_PRESET_CIBERRATO_IR);
    d.sensors[k].geometry = IWS_GEOMETRY_CIBERRATO;
  }
  return d;
}

inline int add(iws_world* w, const iws_robot_def& d) {
  int id = 0;
  iws_error err{};
  const iws_status st = iws_world_add_robot(w, &d, &id, &err);
  INFO(err.message);
  REQUIRE(st == IWS_OK);
  return id;
}

inline const iws_robot_state& state(const iws_world* w, int id) {
  const iws_robot_state* s = iws_world_robot_state(w, id);
  REQUIRE(s != nullptr);
  return *s;
}

}  // namespace iwtest
