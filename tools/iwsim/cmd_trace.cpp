// SPDX-License-Identifier: MIT
// iwsim trace: one robot in a map, driven by an actions file; one JSON object per step.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "commands.hpp"
#include "iwsim/iwsim.h"
#include "json.hpp"
#include "options.hpp"

namespace iwcli {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

const char* status_name(iws_proximity_status s) {
  switch (s) {
    case IWS_PROX_OK: return "ok";
    case IWS_PROX_NO_RETURN: return "no-return";
    case IWS_PROX_TOO_CLOSE: return "too-close";
    case IWS_PROX_DROPOUT: return "dropout";
  }
  return "?";
}

void step_json(Json& j, uint64_t step, double t, const iws_robot_state* s) {
  j.clear();
  j.begin_object().key("step").integer((long long)step).key("t").num(t);
  j.key("x").num(s->x).key("y").num(s->y).key("dir").num(s->dir * kDeg);
  j.key("motors").begin_array().num(s->motor_out[0]).num(s->motor_out[1]).end_array();
  j.key("collision").boolean(s->collision).key("collisions").integer(s->collisions);
  j.key("encoders").begin_array().integer(s->encoder_ticks[0]).integer(s->encoder_ticks[1]);
  j.end_array();
  j.key("sensors").begin_array();
  for (int k = 0; k < s->proximity_count; ++k) {
    const iws_proximity_reading& p = s->proximity[k];
    j.begin_object().key("id").integer(p.id).key("status").str(status_name(p.status));
    j.key("value").num(p.value).key("distance");
    if (p.distance < 0) j.null();
    else j.num(p.distance);
    j.end_object();
  }
  j.end_array();
  j.key("compass").num(s->compass * kDeg);
  j.key("gps").begin_array().num(s->gps_x).num(s->gps_y).num(s->gps_dir * kDeg).end_array();
  j.key("beacons").begin_array();
  for (int b = 0; b < s->beacon_count; ++b) {
    if (s->beacon_visible[b]) j.num(s->beacon_angle[b] * kDeg);
    else j.null();
  }
  j.end_array();
  j.key("ground").integer(s->ground);
  j.end_object();
}

bool parse_pose(const char* s, double* x, double* y, double* dir) {
  char* end = nullptr;
  *x = std::strtod(s, &end);
  if (*end != ',') return false;
  *y = std::strtod(end + 1, &end);
  if (*end != ',') return false;
  *dir = std::strtod(end + 1, &end);
  return *end == '\0' && std::isfinite(*x) && std::isfinite(*y) && std::isfinite(*dir);
}

const char kTraceUsage[] =
    "usage: iwsim trace --map MAP --robot ROBOT.xml [--pose X,Y,DIR] [--seed N] [--no-noise]\n"
    "       [--dt S] --actions FILE|-\n"
    "  actions: lines 'LEFT RIGHT [REPEAT]' (motor powers) or 'pose X Y DIR' (m, deg;\n"
    "  for a Real robot); '#' starts a comment\n";

}  // namespace

int cmd_trace(int argc, char** argv) {
  Args args("iwsim trace", kTraceUsage,
            {{"map", true}, {"robot", true}, {"actions", true}, {"pose", true}, {"no-noise", false},
             {"seed", true}, {"dt", true}});
  if (!args.parse(argc, argv)) return args.exit_code();
  if (!args.positional().empty()) return args.fail("unexpected argument '%s'", args.positional()[0]);
  const char* map_path = args.value("map");
  const char* robot_path = args.value("robot");
  const char* actions_path = args.value("actions");
  const char* pose = args.value("pose");
  iws_world_def wdef = iws_world_def_default();
  if (args.has("no-noise")) wdef.noise = 0;
  unsigned long long seed = wdef.seed;
  if (!args.unsigned64("seed", &seed) || !args.real("dt", 1e-4, 60, &wdef.dt)) return 2;
  wdef.seed = seed;
  if (!map_path || !robot_path || !actions_path) return args.fail("needs --map, --robot and --actions");

  iws_error err;
  iws_map* map = nullptr;
  if (iws_map_load_lab(map_path, &map, &err) != IWS_OK) {
    std::fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  iws_robot_def rdef;
  int has_pose = 0;
  if (iws_robot_def_load(robot_path, &rdef, &has_pose, &err) != IWS_OK) {
    std::fprintf(stderr, "%s\n", err.message);
    iws_map_destroy(map);
    return 2;
  }
  if (pose) {
    double dir_deg;
    if (!parse_pose(pose, &rdef.x, &rdef.y, &dir_deg)) {
      std::fprintf(stderr, "iwsim trace: --pose '%s' is not X,Y,DIR\n", pose);
      iws_map_destroy(map);
      return 2;
    }
    rdef.dir = dir_deg / kDeg;
  } else if (!has_pose) {
    std::fprintf(stderr, "iwsim trace: %s gives no X and Y; pass --pose X,Y,DIR\n", robot_path);
    iws_map_destroy(map);
    return 2;
  }
  iws_world* world = nullptr;
  int id = 0;
  if (iws_world_create(&wdef, map, &world, &err) != IWS_OK ||
      iws_world_add_robot(world, &rdef, &id, &err) != IWS_OK) {
    std::fprintf(stderr, "%s\n", err.message);
    iws_world_destroy(world);
    iws_map_destroy(map);
    return 2;
  }
  iws_map_destroy(map);

  std::FILE* in = std::strcmp(actions_path, "-") ? std::fopen(actions_path, "r") : stdin;
  if (!in) {
    std::fprintf(stderr, "%s: cannot open: %s\n", actions_path, std::strerror(errno));
    iws_world_destroy(world);
    return 2;
  }
  const char* in_name = std::strcmp(actions_path, "-") ? actions_path : "<stdin>";
  Json j;
  char line[512];
  int lineno = 0, rc = 0;
  uint64_t step = 0;
  while (std::fgets(line, sizeof line, in)) {
    ++lineno;
    if (char* hash = std::strchr(line, '#')) *hash = '\0';
    char word[16];
    double a = 0, b = 0, c = 0;
    long repeat = 1;
    int n;
    if (std::sscanf(line, " %15s", word) != 1) continue;  // blank
    if (!std::strcmp(word, "pose")) {
      char tail[2];
      if (std::sscanf(line, " pose %lf %lf %lf %1s", &a, &b, &c, tail) != 3) {
        std::fprintf(stderr, "%s:%d: expected 'pose X Y DIR'\n", in_name, lineno);
        rc = 2;
        break;
      }
      iws_world_set_pose(world, id, a, b, c / kDeg);
    } else {
      char tail[2];
      n = std::sscanf(line, " %lf %lf %ld %1s", &a, &b, &repeat, tail);
      if (n < 2 || n > 3 || repeat < 1 || !std::isfinite(a) || !std::isfinite(b)) {
        std::fprintf(stderr, "%s:%d: expected 'LEFT RIGHT [REPEAT]' or 'pose X Y DIR'\n", in_name,
                     lineno);
        rc = 2;
        break;
      }
      iws_world_set_motors(world, id, a, b);
    }
    for (long r = 0; r < repeat; ++r) {
      iws_world_step(world);
      ++step;
      step_json(j, step, iws_world_time(world), iws_world_robot_state(world, id));
      std::fwrite(j.text().data(), 1, j.text().size(), stdout);
      std::fputc('\n', stdout);
    }
  }
  if (in != stdin) std::fclose(in);
  if (rc == 0) {
    j.clear();
    j.begin_object().key("final").boolean(true).key("steps").integer((long long)step);
    j.key("hash").hex64(iws_world_hash(world)).end_object();
    std::printf("%s\n", j.text().c_str());
  }
  iws_world_destroy(world);
  return rc;
}

}  // namespace iwcli
