// SPDX-License-Identifier: MIT
// Scenario files: parsing (with positions for every error) and starting a simulation.
#include "iwhal/scenario.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "robot_xml.hpp"
#include "xml_doc.hpp"

namespace {

constexpr double kMaxTimeLimit = 1e6;  // s: eleven days
constexpr double kMaxCycles = 1e9;     // a run's cycles (TimeLimit / CycleTime)
constexpr size_t kMaxParamName = 64;   // characters
constexpr size_t kMaxParams = 256;     // <Param> and <Waypoint> values of one robot

struct Robot {
  iws_robot_def def;
  std::string firmware;                              // "" = none
  std::string firmware_at;                           // FILE:LINE:COL of its Firmware attribute
  std::vector<std::pair<std::string, double>> params;  // in order; later ones win
};

struct JoystickEvent {
  int robot;
  uint64_t t_us;
  float x, y;
};

}  // namespace

struct iwh_scenario {
  std::string name, path;
  iws_map* map = nullptr;
  uint64_t seed = 1;
  int noise = 1;
  double time_limit = 60;  // s
  double dt = 0.1;         // s
  std::vector<iwh_checkpoint> checkpoints;
  std::vector<Robot> robots;
  std::vector<JoystickEvent> joystick;  // in time order
  ~iwh_scenario() { iws_map_destroy(map); }
};

namespace {

using iws::XmlDoc;

std::string dir_of(const std::string& path) {
  size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

bool on_off(const XmlDoc& doc, pugi::xml_node n, const char* attr, int* out, iws_error* err) {
  pugi::xml_attribute a = n.attribute(attr);
  if (!a) return true;
  if (!std::strcmp(a.value(), "On")) *out = 1;
  else if (!std::strcmp(a.value(), "Off")) *out = 0;
  else {
    doc.fail_at(err, IWS_ERR_VALUE, n, attr, "%s=\"%s\" is not On or Off", attr, a.value());
    return false;
  }
  return true;
}

iws_status parse(const XmlDoc& doc, iwh_scenario* sc, iws_error* err) {
  pugi::xml_node root = doc.root();
  if (!doc.expect(root, "Scenario", err)) return IWS_ERR_PARSE;
  sc->name = root.attribute("Name").value();
  pugi::xml_attribute map_attr = root.attribute("Map");
  if (!map_attr)
    return doc.fail_at(err, IWS_ERR_VALUE, root, nullptr, "<Scenario> is missing the attribute Map");
  double seed = 1;
  if (!doc.number(root, "Seed", false, &seed, err) ||
      !doc.number(root, "TimeLimit", false, &sc->time_limit, err) ||
      !doc.number(root, "CycleTime", false, &sc->dt, err) || !on_off(doc, root, "Noise", &sc->noise, err))
    return IWS_ERR_VALUE;
  if (!(seed >= 0 && seed <= 9007199254740992.0) || seed != std::floor(seed))
    return doc.fail_at(err, IWS_ERR_VALUE, root, "Seed", "Seed must be a whole number >= 0");
  sc->seed = (uint64_t)seed;
  if (!(sc->time_limit > 0 && sc->time_limit <= kMaxTimeLimit))
    return doc.fail_at(err, IWS_ERR_VALUE, root, "TimeLimit", "TimeLimit=%g is outside ]0, %g] s",
                       sc->time_limit, kMaxTimeLimit);
  if (root.attribute("CycleTime")) sc->dt /= 1000.0;  // the file gives ms, as Ciber-Rato does
  if (!(sc->dt >= 1e-4 && sc->dt <= 60))
    return doc.fail_at(err, IWS_ERR_VALUE, root, "CycleTime",
                       "CycleTime=%g ms is outside [0.1, 60000] ms", sc->dt * 1000);
  if (sc->time_limit / sc->dt > kMaxCycles)
    return doc.fail_at(err, IWS_ERR_VALUE, root, "TimeLimit",
                       "TimeLimit / CycleTime is %.3g cycles, over %.0g", sc->time_limit / sc->dt,
                       kMaxCycles);
  // The map, relative to the scenario's folder.
  std::string map_path = map_attr.value();
  if (map_path.empty() || map_path[0] != '/') map_path = dir_of(sc->path) + "/" + map_path;
  iws_error merr;
  if (iws_map_load_lab(map_path.c_str(), &sc->map, &merr) != IWS_OK)
    return doc.fail_at(err, merr.status, root, "Map", "Map: %s", merr.message);
  for (pugi::xml_node n = root.first_child(); n; n = n.next_sibling()) {
    if (n.type() != pugi::node_element) continue;
    const char* tag = n.name();
    if (!std::strcmp(tag, "Obstacle")) {
      double x0, y0, x1, y1, h = 1.0;
      if (!doc.number(n, "X0", true, &x0, err) || !doc.number(n, "Y0", true, &y0, err) ||
          !doc.number(n, "X1", true, &x1, err) || !doc.number(n, "Y1", true, &y1, err) ||
          !doc.number(n, "Height", false, &h, err))
        return IWS_ERR_VALUE;
      iws_error e;
      if (iws_map_add_box(sc->map, h, x0, y0, x1, y1, &e) != IWS_OK)
        return doc.fail_at(err, IWS_ERR_VALUE, n, nullptr, "<Obstacle>: %s", e.message);
    } else if (!std::strcmp(tag, "Checkpoint")) {
      iwh_checkpoint c{0, 0, 0.5};
      if (!doc.number(n, "X", true, &c.x, err) || !doc.number(n, "Y", true, &c.y, err) ||
          !doc.number(n, "Radius", false, &c.radius, err))
        return IWS_ERR_VALUE;
      if (!(c.radius > 0 && c.radius <= IWS_MAX_LAB_SIZE))
        return doc.fail_at(err, IWS_ERR_VALUE, n, "Radius", "<Checkpoint> Radius must be in ]0, 1e6] m");
      if (!(std::fabs(c.x) <= IWS_MAX_COORD && std::fabs(c.y) <= IWS_MAX_COORD))
        return doc.fail_at(err, IWS_ERR_VALUE, n, nullptr, "<Checkpoint> is beyond 1e7 m");
      sc->checkpoints.push_back(c);
    } else if (!std::strcmp(tag, "Robot")) {
      Robot r;
      int has_pose = 0;
      iws_status st = iws::parse_robot_element(doc, n, &r.def, &has_pose, err);
      if (st != IWS_OK) return st;
      if (!has_pose)
        return doc.fail_at(err, IWS_ERR_VALUE, n, nullptr, "<Robot> needs a start pose (X, Y)");
      if (r.def.id == 0) r.def.id = (int)sc->robots.size() + 1;
      for (const Robot& o : sc->robots)
        if (o.def.id == r.def.id)
          return doc.fail_at(err, IWS_ERR_VALUE, n, "Id", "<Robot> Id=%d is used twice", r.def.id);
      r.firmware = n.attribute("Firmware").value();
      if (!r.firmware.empty()) r.firmware_at = doc.where(n, "Firmware");
      int wp = 0;
      for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
        if (!std::strcmp(c.name(), "Waypoint")) {
          double x, y;
          if (!doc.number(c, "X", true, &x, err) || !doc.number(c, "Y", true, &y, err))
            return IWS_ERR_VALUE;
          r.params.push_back({"wp" + std::to_string(wp) + "_x", x});
          r.params.push_back({"wp" + std::to_string(wp) + "_y", y});
          ++wp;
        } else if (!std::strcmp(c.name(), "Param")) {
          const char* pname = c.attribute("Name").value();
          double v;
          if (!*pname || std::strpbrk(pname, ",= "))
            return doc.fail_at(err, IWS_ERR_VALUE, c, "Name", "<Param> needs a Name without , = or spaces");
          if (std::strlen(pname) > kMaxParamName)
            return doc.fail_at(err, IWS_ERR_LIMIT, c, "Name", "<Param> Name is longer than %d characters",
                               (int)kMaxParamName);
          if (!doc.number(c, "Value", true, &v, err)) return IWS_ERR_VALUE;
          r.params.push_back({pname, v});
        }
      }
      if (r.params.size() > kMaxParams)
        return doc.fail_at(err, IWS_ERR_LIMIT, n, nullptr,
                           "<Robot> has more than %d <Param> and <Waypoint> values", (int)kMaxParams);
      if (wp) r.params.insert(r.params.begin(), {"waypoints", (double)wp});
      sc->robots.push_back(r);
    } else if (!std::strcmp(tag, "Joystick")) {
      int robot = 0;
      double t = 0, x = 0, y = 0;
      if (!doc.integer(n, "Robot", true, &robot, err) || !doc.number(n, "Time", true, &t, err) ||
          !doc.number(n, "X", false, &x, err) || !doc.number(n, "Y", false, &y, err))
        return IWS_ERR_VALUE;
      if (!(t >= 0 && t <= kMaxTimeLimit))
        return doc.fail_at(err, IWS_ERR_VALUE, n, "Time", "<Joystick> Time=%g is outside [0, %g] s", t,
                           kMaxTimeLimit);
      for (const char* axis : {"X", "Y"}) {
        const double v = axis[0] == 'X' ? x : y;
        if (!(v >= -1 && v <= 1))
          return doc.fail_at(err, IWS_ERR_VALUE, n, axis, "<Joystick> %s=%g is outside [-1, 1]", axis, v);
      }
      if (!sc->joystick.empty() && t * 1e6 < (double)sc->joystick.back().t_us)
        return doc.fail_at(err, IWS_ERR_VALUE, n, "Time", "<Joystick> events must be in time order");
      sc->joystick.push_back({robot, (uint64_t)std::llround(t * 1e6), (float)x, (float)y});
    }
  }
  return IWS_OK;
}

// The configuration a chair's firmware would be built with: its start pose and odometry
// geometry, so firmware needs no ground truth.
void add_body_params(const iws_robot_def& d, std::string* out) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "x0=%.17g,y0=%.17g,dir0=%.17g,wheel_radius=%.17g,ticks_per_rev=%d,track=%.17g,"
                "max_speed=%.17g",
                d.x, d.y, d.dir, d.encoder.wheel_radius, d.encoder.ticks_per_rev, d.height,
                d.max_speed);
  *out = buf;
}

std::string firmware_params(const Robot& r) {
  std::string params;
  add_body_params(r.def, &params);
  for (const auto& p : r.params) {
    char buf[128];
    std::snprintf(buf, sizeof buf, ",%s=%.17g", p.first.c_str(), p.second);
    params += buf;
  }
  return params;
}

}  // namespace

extern "C" {

int iwh_scenario_firmware_params(const iwh_scenario* sc, int robot_id, char* out, size_t cap) {
  if (!sc) return -1;
  for (const Robot& r : sc->robots)
    if (r.def.id == robot_id) {
      const std::string p = firmware_params(r);
      if (p.size() + 1 > cap) return -1;
      std::memcpy(out, p.c_str(), p.size() + 1);
      return (int)p.size();
    }
  return -1;
}

void iwh_scenario_joystick(const iwh_scenario* sc, int robot_id, uint64_t t_us, float* x,
                           float* y) {
  float jx = 0, jy = 0;
  if (sc)
    for (const JoystickEvent& e : sc->joystick)
      if (e.robot == robot_id && e.t_us <= t_us) jx = e.x, jy = e.y;
  if (x) *x = jx;
  if (y) *y = jy;
}

iwh_scenario* iwh_scenario_load(const char* path, iws_error* err) {
  XmlDoc doc;
  if (!doc.load_file(path, err)) return nullptr;
  iwh_scenario* sc = new iwh_scenario();
  sc->path = path;
  if (parse(doc, sc, err) != IWS_OK) {
    delete sc;
    return nullptr;
  }
  return sc;
}

void iwh_scenario_destroy(iwh_scenario* sc) { delete sc; }
const char* iwh_scenario_name(const iwh_scenario* sc) { return sc ? sc->name.c_str() : ""; }
double iwh_scenario_time_limit(const iwh_scenario* sc) { return sc ? sc->time_limit : 0; }
uint64_t iwh_scenario_seed(const iwh_scenario* sc) { return sc ? sc->seed : 0; }
int iwh_scenario_checkpoint_count(const iwh_scenario* sc) {
  return sc ? (int)sc->checkpoints.size() : 0;
}
iwh_checkpoint iwh_scenario_checkpoint(const iwh_scenario* sc, int i) {
  if (!sc || i < 0 || i >= (int)sc->checkpoints.size()) return iwh_checkpoint{0, 0, 0};
  return sc->checkpoints[(size_t)i];
}

const iws_map* iwh_scenario_map(const iwh_scenario* sc) { return sc ? sc->map : nullptr; }

const char* iwh_scenario_robot_firmware(const iwh_scenario* sc, int robot_id) {
  if (!sc) return "";
  for (const Robot& r : sc->robots)
    if (r.def.id == robot_id) return r.firmware.c_str();
  return "";
}

iwh_sim* iwh_scenario_start(const iwh_scenario* sc, const iwh_firmware_entry* table, int n,
                            const iwh_run_options* opts, iws_error* err) {
  if (!sc) return nullptr;
  iws_world_def def = iws_world_def_default();
  def.dt = sc->dt;
  def.seed = opts && opts->override_seed ? opts->seed : sc->seed;
  def.noise = opts && opts->noise >= 0 ? opts->noise : sc->noise;
  def.max_robots = (int)sc->robots.size() + 1;
  if (opts && opts->max_robots > def.max_robots) def.max_robots = opts->max_robots;
  iws_world* world = nullptr;
  if (iws_world_create(&def, sc->map, &world, err) != IWS_OK) return nullptr;
  for (const Robot& r : sc->robots)
    if (iws_world_add_robot(world, &r.def, nullptr, err) != IWS_OK) {
      iws_world_destroy(world);
      return nullptr;
    }
  iwh_sim* sim = iwh_sim_create(world, err);
  if (!sim) return nullptr;
  for (const Robot& r : sc->robots) {
    if (r.firmware.empty() || (opts && opts->external_robot == r.def.id)) continue;
    iwh_firmware_main fw = nullptr;
    for (int k = 0; k < n; ++k)
      if (r.firmware == table[k].name) fw = table[k].main;
    if (!fw) {
      if (err) {
        err->status = IWS_ERR_VALUE;
        std::snprintf(err->message, sizeof err->message, "%s: robot %d: no firmware named \"%s\"",
                      r.firmware_at.c_str(), r.def.id, r.firmware.c_str());
      }
      iwh_sim_destroy(sim);
      return nullptr;
    }
    const std::string params = firmware_params(r);
    if (iwh_sim_attach(sim, r.def.id, fw, params.c_str(), err) != IWS_OK) {
      iwh_sim_destroy(sim);
      return nullptr;
    }
  }
  return sim;
}

void iwh_scenario_script(const iwh_scenario* sc, iwh_sim* sim, uint64_t t_us) {
  if (!sc || !sim) return;
  for (const JoystickEvent& e : sc->joystick)  // the latest event at or before t wins
    if (e.t_us <= t_us) iwh_sim_set_joystick(sim, e.robot, e.x, e.y);
}

}  // extern "C"
