// SPDX-License-Identifier: MIT
// iwsim map check / map info.
#include <cstdio>
#include <cstring>
#include <vector>

#include "commands.hpp"
#include "iwsim/iwsim.h"
#include "json.hpp"
#include "map_json.hpp"
#include "options.hpp"

namespace iwcli {
namespace {

// Loads a file as what its root says it is; prints the error and returns false otherwise.
struct Loaded {
  iws_file_kind kind = IWS_FILE_UNKNOWN;
  iws_map* map = nullptr;
  iws_grid grid{};
  iws_params params{};
  ~Loaded() { iws_map_destroy(map); }
};

bool load_any(const char* path, Loaded* out, iws_error* err) {
  out->kind = iws_file_detect(path, err);
  switch (out->kind) {
    case IWS_FILE_LAB: return iws_map_load_lab(path, &out->map, err) == IWS_OK;
    case IWS_FILE_GRID: return iws_grid_load(path, &out->grid, err) == IWS_OK;
    case IWS_FILE_PARAMS:
      out->params = iws_params_default();
      return iws_params_load(path, &out->params, err) == IWS_OK;
    default: return false;
  }
}

}  // namespace

void lab_json(Json& j, const iws_map* m) {
  j.key("name").str(iws_map_name(m));
  j.key("width").num(iws_map_width(m)).key("height").num(iws_map_height(m));
  j.key("walls").begin_array();
  std::vector<iws_vec2> pts;
  for (int i = 0; i < iws_map_wall_count(m); ++i) {
    double h = 0;
    int n = iws_map_wall(m, i, &h, nullptr, 0);
    pts.resize((size_t)n);
    iws_map_wall(m, i, &h, pts.data(), n);
    j.begin_object().key("height").num(h).key("corners").begin_array();
    for (const iws_vec2& p : pts) j.begin_array().num(p.x).num(p.y).end_array();
    j.end_array().end_object();
  }
  j.end_array();
  j.key("beacons").begin_array();
  for (int i = 0; i < iws_map_beacon_count(m); ++i) {
    iws_beacon b = iws_map_beacon(m, i);
    j.begin_object().key("x").num(b.x).key("y").num(b.y).key("height").num(b.height).end_object();
  }
  j.end_array();
  j.key("targets").begin_array();
  for (int i = 0; i < iws_map_target_count(m); ++i) {
    iws_target t = iws_map_target(m, i);
    j.begin_object().key("x").num(t.x).key("y").num(t.y).key("radius").num(t.radius).end_object();
  }
  j.end_array();
}

namespace {

void params_json(Json& j, const iws_params& p) {
  j.key("sim_time").integer(p.sim_time).key("cycle_time_ms").integer(p.cycle_time_ms);
  j.key("compass_noise").num(p.compass_noise).key("beacon_noise").num(p.beacon_noise);
  j.key("obstacle_noise").num(p.obstacle_noise).key("motors_noise").num(p.motors_noise);
  j.key("gps").boolean(p.gps).key("gps_lin_noise").num(p.gps_lin_noise);
  j.key("gps_dir_noise").num(p.gps_dir_noise).key("beacon_sensor").boolean(p.beacon_sensor);
  j.key("compass_sensor").boolean(p.compass_sensor).key("score_sensor").boolean(p.score_sensor);
  j.key("n_requests_per_cycle").integer(p.n_requests_per_cycle);
  j.key("beacon_aperture").num(p.beacon_aperture);
  j.key("lab").str(p.lab).key("grid").str(p.grid);
}

}  // namespace

int cmd_map_check(int argc, char** argv) {
  Args args("iwsim map check", "usage: iwsim map check FILE...\n"
            "  loads each file as what it is (lab, grid, parameters); exit 1 on any error\n", {});
  if (!args.parse(argc, argv)) return args.exit_code();
  if (args.positional().empty()) return args.fail("needs a FILE");
  int bad = 0;
  for (const char* f : args.positional()) {
    Loaded l;
    iws_error err;
    if (load_any(f, &l, &err)) {
      std::printf("%s: ok (%s)\n", f, iws_file_kind_name(l.kind));
    } else {
      std::fprintf(stderr, "%s\n", err.message);
      ++bad;
    }
  }
  return bad ? 1 : 0;
}

int cmd_map_info(int argc, char** argv) {
  Args args("iwsim map info", "usage: iwsim map info FILE [--json]\n  what a file holds\n",
            {{"json", false}});
  if (!args.parse(argc, argv)) return args.exit_code();
  if (args.positional().size() != 1) return args.fail("needs one FILE");
  const char* path = args.positional()[0];
  const bool json = args.has("json");
  Loaded l;
  iws_error err;
  if (!load_any(path, &l, &err)) {
    std::fprintf(stderr, "%s\n", err.message);
    return 1;
  }
  Json j;
  j.begin_object().key("file").str(path).key("kind").str(iws_file_kind_name(l.kind));
  if (l.kind == IWS_FILE_LAB) lab_json(j, l.map);
  if (l.kind == IWS_FILE_GRID) {
    j.key("positions").begin_array();
    for (int i = 0; i < l.grid.count; ++i) {
      const iws_grid_position& p = l.grid.positions[i];
      j.begin_object().key("x").num(p.x).key("y").num(p.y);
      j.key("dir").num(p.dir * (180.0 / 3.14159265358979323846)).end_object();
    }
    j.end_array();
  }
  if (l.kind == IWS_FILE_PARAMS) params_json(j, l.params);
  j.end_object();
  if (json) {
    std::printf("%s\n", j.text().c_str());
    return 0;
  }
  std::printf("%s: %s\n", path, iws_file_kind_name(l.kind));
  if (l.kind == IWS_FILE_LAB)
    std::printf("  name \"%s\", %g x %g m, %d walls, %d beacons, %d targets\n", iws_map_name(l.map),
                iws_map_width(l.map), iws_map_height(l.map), iws_map_wall_count(l.map),
                iws_map_beacon_count(l.map), iws_map_target_count(l.map));
  if (l.kind == IWS_FILE_GRID) std::printf("  %d start positions\n", l.grid.count);
  if (l.kind == IWS_FILE_PARAMS)
    std::printf("  SimTime %d cycles, CycleTime %d ms\n", l.params.sim_time,
                l.params.cycle_time_ms);
  return 0;
}

}  // namespace iwcli
