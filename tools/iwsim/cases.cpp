// SPDX-License-Identifier: MIT
#include "cases.hpp"

#include "iwsim/rng.h"

#include <algorithm>
#include <cmath>

namespace iwcli {
namespace {

uint64_t mix(uint64_t x) { return iws_splitmix64(&x); }  // a deterministic shuffle key

bool make_world(const std::string& path, uint64_t seed, int max_robots, int threads, Case* out,
                std::string* err) {
  iws_error e;
  iws_map* map = nullptr;
  if (iws_map_load_lab(path.c_str(), &map, &e) != IWS_OK) {
    *err = e.message;
    return false;
  }
  iws_world_def def = iws_world_def_default();
  def.seed = seed;
  def.max_robots = max_robots;
  def.threads = threads;
  iws_status st = iws_world_create(&def, map, &out->world, &e);
  iws_map_destroy(map);
  if (st != IWS_OK) *err = e.message;
  return st == IWS_OK;
}

bool add(Case* c, iws_robot_def def, std::string* err) {
  iws_error e;
  int id = 0;
  if (iws_world_add_robot(c->world, &def, &id, &e) != IWS_OK) {
    *err = e.message;
    return false;
  }
  c->ids.push_back(id);
  return true;
}

// Chairs placed on a lattice of spots `spacing` m apart from (4.5, 4.5) m, `side` by `side`,
// visited in a fixed shuffled order so they spread out; a spot whose chair would touch something
// is passed over (iws_world_pose_is_free, against the chairs placed so far).
bool crowd(const std::string& lab, uint64_t seed, int n, double spacing, int side, int threads,
           Case* out, std::string* err) {
  if (!make_world(lab, seed, n, threads, out, err)) return false;
  iws_robot_def chair = iws_robot_def_prototype(IWS_PRESET_SRF08);
  // Crowd chairs carry what a real chair has: sonars and encoders, no compass or GPS. Their
  // SRF08s are set to 3 m with the part's range register (the default is 6 m).
  chair.nav.sensors = 0;
  for (int k = 0; k < chair.sensor_count; ++k) chair.sensors[k].model.max_range = 3.0;
  std::vector<std::pair<uint64_t, int>> spots;
  for (int k = 0; k < side * side; ++k) spots.push_back({mix((uint64_t)k), k});
  std::sort(spots.begin(), spots.end());
  for (const auto& s : spots) {
    if ((int)out->ids.size() == n) break;
    double x = 4.0 + spacing * (s.second % side) + 0.5, y = 4.0 + spacing * (s.second / side) + 0.5;
    double dir = (double)(s.first % 360) * (3.14159265358979323846 / 180.0) - 3.14159265358979;
    if (iws_world_pose_is_free(out->world, &chair, x, y, dir) != 1) continue;
    chair.x = x;
    chair.y = y;
    chair.dir = dir;
    chair.id = 0;
    if (!add(out, chair, err)) return false;
  }
  if ((int)out->ids.size() != n) {
    *err = "crowd world has room for only " + std::to_string(out->ids.size()) + " chairs";
    return false;
  }
  return true;
}

}  // namespace

const std::vector<std::string>& case_names() {
  static const std::vector<std::string> names = {"liacc-1", "crowd-100", "crowd-1000"};
  return names;
}



bool build_case(const std::string& name, const std::string& maps, uint64_t seed, Case* out,
                std::string* err, int threads) {
  if (name == "liacc-1") {
    if (!make_world(maps + "/IW_LIACC.xml", seed, 1, threads, out, err)) return false;
    iws_robot_def chair = iws_robot_def_prototype(IWS_PRESET_SRF08);
    chair.x = 10.0;  // checkpoint 1 of the seed's slalom (section 7.3)
    chair.y = 6.1;
    return add(out, chair, err);
  }
  // crowd-100 and -1000: spots 4 m apart in the 200 m hall. crowd-10k: 1.7 m apart in the same
  // hall (10,000 chairs, 4 m^2 each); crowd-100k: the same in the 640 m hall, which has as many
  // walls per area (tools/gen_world.py --size 640).
  const std::string hall = maps + "/generated/crowd_world.xml";
  if (name == "crowd-100") return crowd(hall, seed, 100, 4.0, 49, threads, out, err);
  if (name == "crowd-1000") return crowd(hall, seed, 1000, 4.0, 49, threads, out, err);
  if (name == "crowd-10k") return crowd(hall, seed, 10000, 1.7, 113, threads, out, err);
  if (name == "crowd-100k")
    return crowd(maps + "/generated/crowd_world_640.xml", seed, 100000, 1.7, 371, threads, out, err);
  *err = "unknown case '" + name + "'";
  return false;
}

void wander(iws_world* world, const std::vector<int>& ids) {
  for (int id : ids) {
    const iws_robot_state* s = iws_world_robot_state(world, id);
    // The prototype's layout: 0,1 ahead; 2,4 left; 3,5 right; 6,7 behind. No echo reads as far.
    double r[8];
    for (int k = 0; k < 8; ++k) {
      const iws_proximity_reading& p = s->proximity[k];
      r[k] = p.status == IWS_PROX_OK || p.status == IWS_PROX_TOO_CLOSE ? p.value : 10.0;
    }
    const double front = std::fmin(r[0], r[1]);
    const double left = std::fmin(r[2], r[4]), right = std::fmin(r[3], r[5]);
    double l = 0.12, rr = 0.12;
    if (front < 1.2) {
      l = left > right ? -0.08 : 0.08;
      rr = -l;
    } else if (left < 0.6) {
      rr = 0.07;
    } else if (right < 0.6) {
      l = 0.07;
    }
    iws_world_set_motors(world, id, l, rr);
  }
}

}  // namespace iwcli
