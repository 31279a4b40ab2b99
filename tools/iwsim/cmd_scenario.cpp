// SPDX-License-Identifier: MIT
// iwsim scenario info: what a scenario holds, read with the library's own parser (its map with
// the obstacles, checkpoints, robots with their bodies and sensors), for tools that draw it
// (tools/viewer's replay) without parsing the XML a second time.
#include <cstdio>

#include "commands.hpp"
#include "iwsim/iwsim.h"
#include "json.hpp"
#include "map_json.hpp"
#include "options.hpp"

namespace iwcli {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

const char* type_name(iws_robot_type t) {
  return t == IWS_ROBOT_REAL ? "Real" : (t == IWS_ROBOT_DOOR ? "Door" : "Simulated");
}

void robot_json(Json& j, const iws_scenario* sc, const iws_robot_def& d) {
  j.begin_object().key("id").integer(d.id).key("name").str(d.name).key("type").str(type_name(d.type));
  j.key("shape").str(d.shape == IWS_BODY_DISC ? "Disc" : "Rectangle");
  j.key("width").num(d.width).key("height").num(d.height).key("com").num(d.com);
  j.key("x").num(d.x).key("y").num(d.y).key("dir").num(d.dir * kDeg);
  j.key("max_speed").num(d.max_speed).key("acceleration_curve").num(d.acceleration_curve);
  j.key("firmware").str(iws_scenario_robot_firmware(sc, d.id));
  j.key("sensors").begin_array();
  for (int k = 0; k < d.sensor_count; ++k) {
    const iws_proximity_def& p = d.sensors[k];
    j.begin_object().key("id").integer(p.id).key("x").num(p.x).key("y").num(p.y);
    j.key("angle").num(p.angle * kDeg).key("cone").num(p.cone * kDeg);
    j.key("max_range").num(p.model.max_range).end_object();
  }
  j.end_array().end_object();
}

}  // namespace

int cmd_scenario_info(int argc, char** argv) {
  Args args("iwsim scenario info",
            "usage: iwsim scenario info SCENARIO [--json]\n"
            "  the scenario's map (obstacles included), checkpoints and robots; metres, degrees\n",
            {{"json", false}});
  if (!args.parse(argc, argv)) return args.exit_code();
  if (args.positional().size() != 1) return args.fail("needs one SCENARIO");
  const char* path = args.positional()[0];
  iws_error err;
  iws_scenario* sc = iws_scenario_load(path, &err);
  if (!sc) {
    std::fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  iws_world* world = nullptr;
  if (iws_scenario_create_world(sc, nullptr, &world, &err) != IWS_OK) {
    std::fprintf(stderr, "%s\n", err.message);
    iws_scenario_destroy(sc);
    return 2;
  }
  Json j;
  j.begin_object().key("file").str(path).key("kind").str("scenario");
  j.key("scenario").str(iws_scenario_name(sc));
  j.key("time_limit").num(iws_scenario_time_limit(sc)).key("dt").num(iws_scenario_cycle_time(sc));
  j.key("map").begin_object();
  lab_json(j, iws_scenario_map(sc));
  j.end_object();
  j.key("checkpoints").begin_array();
  for (int i = 0; i < iws_scenario_checkpoint_count(sc); ++i) {
    const iws_checkpoint c = iws_scenario_checkpoint(sc, i);
    j.begin_object().key("x").num(c.x).key("y").num(c.y).key("radius").num(c.radius).end_object();
  }
  j.end_array();
  j.key("robots").begin_array();
  for (int i = 0; i < iws_scenario_robot_count(sc); ++i)
    robot_json(j, sc, *iws_world_robot_def(world, iws_scenario_robot_id(sc, i)));
  j.end_array().end_object();
  if (args.has("json")) {
    std::printf("%s\n", j.text().c_str());
  } else {
    std::printf("%s: scenario \"%s\", %d checkpoints, %d robots, time limit %g s, dt %g s\n", path,
                iws_scenario_name(sc), iws_scenario_checkpoint_count(sc),
                iws_scenario_robot_count(sc), iws_scenario_time_limit(sc),
                iws_scenario_cycle_time(sc));
  }
  iws_world_destroy(world);
  iws_scenario_destroy(sc);
  return 0;
}

}  // namespace iwcli
