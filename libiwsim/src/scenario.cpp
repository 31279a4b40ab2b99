// SPDX-License-Identifier: MIT
// Scenario files: parsing (with positions for every error), faults, and the world they describe.
#include "iwsim/scenario.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "error.hpp"
#include "robot_xml.hpp"
#include "iwxml/xml_doc.hpp"

namespace {

constexpr double kMaxTimeLimit = 1e6;  // s: eleven days
constexpr double kMaxCycles = 1e9;     // a run's cycles (TimeLimit / CycleTime)
constexpr size_t kMaxParamName = 64;   // characters
constexpr size_t kMaxParams = 256;     // <Param> and <Waypoint> values of one robot

// A <Pass> as written: each attribute may be absent (then the scenario's, then the default).
struct PassSpec {
  bool has_collisions = false, has_reach = false, has_within = false;
  iws_pass_rule rule{0, 1, 0};
};

struct Robot {
  iws_robot_def def;
  PassSpec pass;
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

struct iws_scenario {
  std::string name, path;
  std::string base_dir;  // where a relative Map is
  iws_map* map = nullptr;
  uint64_t seed = 1;
  int noise = 1;
  double noise_scale = 1;  // NoiseScale: every noise of every robot multiplied by it
  double time_limit = 60;  // s
  double dt = 0.1;         // s
  std::vector<iws_checkpoint> checkpoints;
  std::vector<Robot> robots;
  std::vector<JoystickEvent> joystick;  // in time order
  PassSpec pass;
  std::vector<iws_fault> faults;
  std::vector<std::string> fault_at;  // FILE:LINE:COL of each declared <Fault>
  ~iws_scenario() { iws_map_destroy(map); }
};

namespace {

using iws::XmlDoc;

// NoiseScale: every Gaussian deviation of the robot (sensors, encoders, navigation, motors).
void scale_noise(iws_robot_def* d, double k) {
  if (k == 1) return;
  if (d->sensor_count == 0) iws_robot_def_default_sensors(d);  // the defaults' noise scales too
  for (int i = 0; i < d->sensor_count; ++i) {
    d->sensors[i].model.noise_sd *= k;
    d->sensors[i].model.noise_rel *= k;
  }
  d->encoder.slip_sd *= k;
  d->nav.compass_noise *= k, d->nav.gps_noise *= k, d->nav.gps_dir_noise *= k;
  d->nav.beacon_noise *= k, d->nav.motor_noise *= k;
}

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

bool yes_no(const XmlDoc& doc, pugi::xml_node n, const char* attr, int* out, bool* given,
            iws_error* err) {
  pugi::xml_attribute a = n.attribute(attr);
  if (!a) return true;
  if (!std::strcmp(a.value(), "Yes")) *out = 1;
  else if (!std::strcmp(a.value(), "No")) *out = 0;
  else {
    doc.fail_at(err, IWS_ERR_VALUE, n, attr, "%s=\"%s\" is not Yes or No", attr, a.value());
    return false;
  }
  *given = true;
  return true;
}

bool parse_pass(const XmlDoc& doc, pugi::xml_node n, PassSpec* p, iws_error* err) {
  double within = 0;
  if (!doc.integer(n, "MaxCollisions", false, &p->rule.max_collisions, err) ||
      !yes_no(doc, n, "ReachAll", &p->rule.reach_all, &p->has_reach, err) ||
      !doc.number(n, "Within", false, &within, err))
    return false;
  p->has_collisions = p->has_collisions || (bool)n.attribute("MaxCollisions");
  if (n.attribute("MaxCollisions") && p->rule.max_collisions < 0) {
    doc.fail_at(err, IWS_ERR_VALUE, n, "MaxCollisions", "<Pass> MaxCollisions must be >= 0");
    return false;
  }
  if (n.attribute("Within")) {
    if (!(within > 0 && within <= kMaxTimeLimit)) {
      doc.fail_at(err, IWS_ERR_VALUE, n, "Within", "<Pass> Within=%g is outside ]0, %g] s", within,
                  kMaxTimeLimit);
      return false;
    }
    p->rule.within = within;
    p->has_within = true;
  }
  return true;
}

const char* const kFaultNames[] = {"", "stuck", "dropout", "noise", "encoder-slip", "weak-motor",
                                   "frame-loss", "frame-corrupt", "board-silent"};
constexpr int kFaultKinds = (int)(sizeof kFaultNames / sizeof kFaultNames[0]);

bool is_sensor_fault(iws_fault_kind k) {
  return k == IWS_FAULT_STUCK || k == IWS_FAULT_DROPOUT || k == IWS_FAULT_NOISE;
}
bool is_wheel_fault(iws_fault_kind k) {
  return k == IWS_FAULT_ENCODER_SLIP || k == IWS_FAULT_WEAK_MOTOR;
}

// A fault's fields as text, from a <Fault> element or a "key=value,..." string. `get` returns
// the value of a field by its lower-case name, or nullptr when absent.
template <class Get>
std::string read_fault(Get get, iws_fault* f) {
  *f = iws_fault{IWS_FAULT_STUCK, 0, -1, 0, 0, HUGE_VAL};
  const char* kind = get("kind");
  if (!kind) return "a fault needs a kind";
  int k = 1;
  while (k < kFaultKinds && std::strcmp(kind, kFaultNames[k])) ++k;
  if (k == kFaultKinds)
    return std::string("kind \"") + kind +
           "\" is not stuck, dropout, noise, encoder-slip, weak-motor, frame-loss, "
           "frame-corrupt or board-silent";
  f->kind = (iws_fault_kind)k;
  auto num = [&](const char* name, double lo, double hi, double* out) -> std::string {
    const char* v = get(name);
    if (!v) return "";
    if (!iws::parse_number(v, out) || !(*out >= lo && *out <= hi)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s=\"%s\" is not a number in [%g, %g]", name, v, lo, hi);
      return buf;
    }
    return "";
  };
  double robot = 0, channel = -1, value = 0;
  std::string why;
  if (!(why = num("robot", 1, 2147483647.0, &robot)).empty()) return why;
  if (!get("robot")) return "a fault needs a robot";
  if (!(why = num("from", 0, kMaxTimeLimit, &f->from)).empty()) return why;
  if (!(why = num("to", 0, kMaxTimeLimit, &f->to)).empty()) return why;
  if (!(f->to > f->from)) return "a fault's to must be after its from";
  const bool unit = is_wheel_fault(f->kind) || f->kind == IWS_FAULT_FRAME_LOSS ||
                    f->kind == IWS_FAULT_FRAME_CORRUPT;
  if (f->kind != IWS_FAULT_DROPOUT && f->kind != IWS_FAULT_BOARD_SILENT) {
    if (!get("value")) return std::string("a ") + kind + " fault needs a value";
    if (!(why = num("value", 0, unit ? 1 : 65535, &value)).empty()) return why;
  }
  if (is_sensor_fault(f->kind)) {
    if (!get("channel")) return std::string("a ") + kind + " fault needs a channel";
    if (!(why = num("channel", 0, IWS_MAX_SENSORS - 1, &channel)).empty()) return why;
    if (channel != std::floor(channel)) return "channel must be a whole number";
  } else if (is_wheel_fault(f->kind)) {
    const char* w = get("wheel");
    if (!w || !std::strcmp(w, "both")) channel = -1;
    else if (!std::strcmp(w, "left")) channel = 0;
    else if (!std::strcmp(w, "right")) channel = 1;
    else return std::string("wheel=\"") + w + "\" is not left, right or both";
  }
  if (robot != std::floor(robot)) return "robot must be a whole number";
  f->robot = (int)robot;
  f->channel = (int)channel;
  f->value = value;
  return "";
}

bool parse_fault_element(const XmlDoc& doc, pugi::xml_node n, iws_fault* f, iws_error* err) {
  static const char* const kAttrs[][2] = {{"kind", "Kind"},       {"robot", "Robot"},
                                          {"channel", "Channel"}, {"wheel", "Wheel"},
                                          {"value", "Value"},     {"from", "From"},
                                          {"to", "To"}};
  auto get = [&](const char* key) -> const char* {
    for (const auto& a : kAttrs)
      if (!std::strcmp(a[0], key)) {
        pugi::xml_attribute at = n.attribute(a[1]);
        return at ? at.value() : nullptr;
      }
    return nullptr;
  };
  const std::string why = read_fault(get, f);
  if (why.empty()) return true;
  doc.fail_at(err, IWS_ERR_VALUE, n, nullptr, "<Fault>: %s", why.c_str());
  return false;
}

// A fault's robot must exist and a sensor fault's channel must be one of its sensors.
std::string check_fault_target(const iws_scenario* sc, const iws_fault& f);

iws_status parse(const XmlDoc& doc, iws_scenario* sc, iws_error* err) {
  pugi::xml_node root = doc.root();
  if (!doc.expect(root, "Scenario", err)) return IWS_ERR_PARSE;
  sc->name = root.attribute("Name").value();
  pugi::xml_attribute map_attr = root.attribute("Map");
  if (!map_attr)
    return doc.fail_at(err, IWS_ERR_VALUE, root, nullptr, "<Scenario> is missing the attribute Map");
  double seed = 1;
  if (!doc.number(root, "Seed", false, &seed, err) ||
      !doc.number(root, "TimeLimit", false, &sc->time_limit, err) ||
      !doc.number(root, "CycleTime", false, &sc->dt, err) || !on_off(doc, root, "Noise", &sc->noise, err) ||
      !doc.number(root, "NoiseScale", false, &sc->noise_scale, err))
    return IWS_ERR_VALUE;
  if (!(sc->noise_scale >= 0 && sc->noise_scale <= 1000))
    return doc.fail_at(err, IWS_ERR_VALUE, root, "NoiseScale", "NoiseScale=%g is outside [0, 1000]",
                       sc->noise_scale);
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
  if (map_path.empty() || map_path[0] != '/') map_path = sc->base_dir + "/" + map_path;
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
      iws_checkpoint c{0, 0, 0.5};
      if (!doc.number(n, "X", true, &c.x, err) || !doc.number(n, "Y", true, &c.y, err) ||
          !doc.number(n, "Radius", false, &c.radius, err))
        return IWS_ERR_VALUE;
      if (!(c.radius > 0 && c.radius <= IWS_MAX_LAB_SIZE))
        return doc.fail_at(err, IWS_ERR_VALUE, n, "Radius", "<Checkpoint> Radius must be in ]0, 1e6] m");
      if (!(std::fabs(c.x) <= IWS_MAX_COORD && std::fabs(c.y) <= IWS_MAX_COORD))
        return doc.fail_at(err, IWS_ERR_VALUE, n, nullptr, "<Checkpoint> is beyond 1e7 m");
      if (sc->checkpoints.size() >= IWS_MAX_CHECKPOINTS)
        return doc.fail_at(err, IWS_ERR_LIMIT, n, nullptr, "more than %d <Checkpoint>s",
                           IWS_MAX_CHECKPOINTS);
      sc->checkpoints.push_back(c);
    } else if (!std::strcmp(tag, "Robot")) {
      Robot r;
      int has_pose = 0;
      iws_status st = iws::parse_robot_element(doc, n, &r.def, &has_pose, err);
      if (st != IWS_OK) return st;
      if (!has_pose)
        return doc.fail_at(err, IWS_ERR_VALUE, n, nullptr, "<Robot> needs a start pose (X, Y)");
      if (r.def.id == 0) r.def.id = (int)sc->robots.size() + 1;
      scale_noise(&r.def, sc->noise_scale);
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
        } else if (!std::strcmp(c.name(), "Pass")) {
          if (!parse_pass(doc, c, &r.pass, err)) return IWS_ERR_VALUE;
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
    } else if (!std::strcmp(tag, "Pass")) {
      if (!parse_pass(doc, n, &sc->pass, err)) return IWS_ERR_VALUE;
    } else if (!std::strcmp(tag, "Fault")) {
      if (sc->faults.size() >= IWS_MAX_FAULTS)
        return doc.fail_at(err, IWS_ERR_LIMIT, n, nullptr, "more than %d <Fault>s", IWS_MAX_FAULTS);
      iws_fault f;
      if (!parse_fault_element(doc, n, &f, err)) return IWS_ERR_VALUE;
      sc->faults.push_back(f);
      sc->fault_at.push_back(doc.where(n));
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
  for (size_t i = 0; i < sc->faults.size(); ++i) {
    const std::string why = check_fault_target(sc, sc->faults[i]);
    if (!why.empty())
      return iws::fail(err, IWS_ERR_VALUE, "%s: <Fault>: %s", sc->fault_at[i].c_str(), why.c_str());
  }
  return IWS_OK;
}

std::string check_fault_target(const iws_scenario* sc, const iws_fault& f) {
  for (const Robot& r : sc->robots)
    if (r.def.id == f.robot) {
      if (is_sensor_fault(f.kind) && f.channel >= r.def.sensor_count)
        return "robot " + std::to_string(f.robot) + " has no sensor channel " +
               std::to_string(f.channel) + " (it has " + std::to_string(r.def.sensor_count) + ")";
      return "";
    }
  return "the scenario has no robot " + std::to_string(f.robot);
}

// The configuration a chair's firmware would be built with: its start pose, odometry geometry,
// body and proximity sensor layout, so firmware needs no ground truth (then the run's time
// limit, which a mission planner would give it).
void add_body_params(const iws_robot_def& d, std::string* out) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "x0=%.17g,y0=%.17g,dir0=%.17g,wheel_radius=%.17g,ticks_per_rev=%d,track=%.17g,"
                "max_speed=%.17g,length=%.17g,com=%.17g,sensors=%d",
                d.x, d.y, d.dir, d.encoder.wheel_radius, d.encoder.ticks_per_rev, d.height,
                d.max_speed, d.width, d.com, d.sensor_count);
  *out = buf;
  for (int i = 0; i < d.sensor_count; ++i) {
    const iws_proximity_def& p = d.sensors[i];
    std::snprintf(buf, sizeof buf, ",s%d_x=%.17g,s%d_y=%.17g,s%d_dir=%.17g,s%d_cone=%.17g", i, p.x,
                  i, p.y, i, p.angle, i, p.cone);
    *out += buf;
  }
}

std::string firmware_params(const Robot& r, double time_limit) {
  std::string params;
  add_body_params(r.def, &params);
  char limit[64];
  std::snprintf(limit, sizeof limit, ",time_limit=%.17g", time_limit);
  params += limit;
  for (const auto& p : r.params) {
    char buf[128];
    std::snprintf(buf, sizeof buf, ",%s=%.17g", p.first.c_str(), p.second);
    params += buf;
  }
  return params;
}

const Robot* find_robot(const iws_scenario* sc, int robot_id) {
  if (sc)
    for (const Robot& r : sc->robots)
      if (r.def.id == robot_id) return &r;
  return nullptr;
}

}  // namespace

extern "C" {

int iws_scenario_firmware_params(const iws_scenario* sc, int robot_id, char* out, size_t cap) {
  if (!sc) return -1;
  for (const Robot& r : sc->robots)
    if (r.def.id == robot_id) {
      const std::string p = firmware_params(r, sc->time_limit);
      if (p.size() + 1 > cap) return -1;
      std::memcpy(out, p.c_str(), p.size() + 1);
      return (int)p.size();
    }
  return -1;
}

int iws_scenario_joystick(const iws_scenario* sc, int robot_id, uint64_t t_us, float* x, float* y) {
  float jx = 0, jy = 0;
  int set = 0;
  if (sc)
    for (const JoystickEvent& e : sc->joystick) {
      if (e.t_us > t_us) break;  // in time order
      if (e.robot == robot_id) jx = e.x, jy = e.y, set = 1;
    }
  if (x) *x = jx;
  if (y) *y = jy;
  return set;
}

namespace {
iws_scenario* parse_new(const XmlDoc& doc, const std::string& path, const std::string& base_dir,
                        iws_error* err) {
  iws_scenario* sc = new iws_scenario();
  sc->path = path;
  sc->base_dir = base_dir;
  if (parse(doc, sc, err) != IWS_OK) {
    delete sc;
    return nullptr;
  }
  return sc;
}
}  // namespace

iws_scenario* iws_scenario_load(const char* path, iws_error* err) {
  XmlDoc doc;
  if (!path || !doc.load_file(path, err)) return nullptr;
  return parse_new(doc, path, dir_of(path), err);
}

iws_scenario* iws_scenario_load_buffer(const char* data, size_t len, const char* source,
                                       const char* base_dir, iws_error* err) {
  XmlDoc doc;
  if (!doc.load_buffer(data, len, source, err)) return nullptr;
  return parse_new(doc, source ? source : "<buffer>", base_dir ? base_dir : ".", err);
}

void iws_scenario_destroy(iws_scenario* sc) { delete sc; }
const char* iws_scenario_name(const iws_scenario* sc) { return sc ? sc->name.c_str() : ""; }
double iws_scenario_time_limit(const iws_scenario* sc) { return sc ? sc->time_limit : 0; }
uint64_t iws_scenario_seed(const iws_scenario* sc) { return sc ? sc->seed : 0; }
int iws_scenario_checkpoint_count(const iws_scenario* sc) {
  return sc ? (int)sc->checkpoints.size() : 0;
}
iws_checkpoint iws_scenario_checkpoint(const iws_scenario* sc, int i) {
  if (!sc || i < 0 || i >= (int)sc->checkpoints.size()) return iws_checkpoint{0, 0, 0};
  return sc->checkpoints[(size_t)i];
}


const iws_map* iws_scenario_map(const iws_scenario* sc) { return sc ? sc->map : nullptr; }
double iws_scenario_cycle_time(const iws_scenario* sc) { return sc ? sc->dt : 0; }

const char* iws_scenario_robot_firmware(const iws_scenario* sc, int robot_id) {
  const Robot* r = find_robot(sc, robot_id);
  return r ? r->firmware.c_str() : "";
}

const char* iws_scenario_robot_firmware_at(const iws_scenario* sc, int robot_id) {
  const Robot* r = find_robot(sc, robot_id);
  return r ? r->firmware_at.c_str() : "";
}

int iws_scenario_robot_count(const iws_scenario* sc) { return sc ? (int)sc->robots.size() : 0; }
int iws_scenario_robot_id(const iws_scenario* sc, int i) {
  if (!sc || i < 0 || i >= (int)sc->robots.size()) return 0;
  return sc->robots[(size_t)i].def.id;
}

iws_pass_rule iws_scenario_pass_rule(const iws_scenario* sc, int robot_id) {
  iws_pass_rule rule{0, 1, sc ? sc->time_limit : 0};
  const Robot* r = find_robot(sc, robot_id);
  for (const PassSpec* p : {sc ? &sc->pass : nullptr, r ? &r->pass : nullptr}) {
    if (!p) continue;
    if (p->has_collisions) rule.max_collisions = p->rule.max_collisions;
    if (p->has_reach) rule.reach_all = p->rule.reach_all;
    if (p->has_within) rule.within = p->rule.within;
  }
  return rule;
}

int iws_scenario_fault_count(const iws_scenario* sc) { return sc ? (int)sc->faults.size() : 0; }
iws_fault iws_scenario_fault(const iws_scenario* sc, int i) {
  if (!sc || i < 0 || i >= (int)sc->faults.size()) return iws_fault{IWS_FAULT_STUCK, 0, -1, 0, 0, 0};
  return sc->faults[(size_t)i];
}

const char* iws_fault_kind_name(iws_fault_kind kind) {
  return (int)kind > 0 && (int)kind < kFaultKinds ? kFaultNames[kind] : "unknown";
}

iws_status iws_scenario_add_fault(iws_scenario* sc, const char* text, const char* source,
                                  iws_error* err) {
  if (!sc || !text) return iws::fail(err, IWS_ERR_ARGUMENT, "no scenario or no fault text");
  if (!source) source = "fault";
  if (sc->faults.size() >= IWS_MAX_FAULTS)
    return iws::fail(err, IWS_ERR_LIMIT, "%s: more than %d faults", source, IWS_MAX_FAULTS);
  if (std::strlen(text) > 512) return iws::fail(err, IWS_ERR_LIMIT, "%s: longer than 512 characters", source);
  // "key=value,key=value": split into pairs, each key once.
  std::vector<std::pair<std::string, std::string>> kv;
  std::string t = text;
  size_t start = 0;
  while (start <= t.size()) {
    size_t comma = t.find(',', start);
    if (comma == std::string::npos) comma = t.size();
    const std::string item = t.substr(start, comma - start);
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      return iws::fail(err, IWS_ERR_VALUE, "%s %s: \"%s\" is not key=value", source, text, item.c_str());
    const std::string key = item.substr(0, eq);
    static const char* const kKeys[] = {"kind", "robot", "channel", "wheel", "value", "from", "to"};
    bool known = false;
    for (const char* k : kKeys) known = known || key == k;
    if (!known)
      return iws::fail(err, IWS_ERR_VALUE,
                       "%s %s: unknown key \"%s\" (kind, robot, channel, wheel, value, from, to)",
                       source, text, key.c_str());
    for (const auto& p : kv)
      if (p.first == key)
        return iws::fail(err, IWS_ERR_VALUE, "%s %s: \"%s\" given twice", source, text, key.c_str());
    kv.push_back({key, item.substr(eq + 1)});
    start = comma + 1;
  }
  auto get = [&](const char* key) -> const char* {
    for (const auto& p : kv)
      if (p.first == key) return p.second.c_str();
    return nullptr;
  };
  iws_fault f;
  std::string why = read_fault(get, &f);
  if (why.empty()) why = check_fault_target(sc, f);
  if (!why.empty()) return iws::fail(err, IWS_ERR_VALUE, "%s %s: %s", source, text, why.c_str());
  sc->faults.push_back(f);
  return IWS_OK;
}

iws_status iws_scenario_create_world(const iws_scenario* sc, const iws_scenario_world_options* opts,
                                     iws_world** out, iws_error* err) {
  if (!sc || !out) return iws::fail(err, IWS_ERR_ARGUMENT, "no scenario or no output");
  *out = nullptr;
  iws_world_def def = iws_world_def_default();
  def.dt = sc->dt;
  def.seed = opts && opts->override_seed ? opts->seed : sc->seed;
  def.noise = opts && opts->noise >= 0 ? opts->noise : sc->noise;
  def.max_robots = (int)sc->robots.size() + 1;
  if (opts && opts->max_robots > def.max_robots) def.max_robots = opts->max_robots;
  iws_world* world = nullptr;
  iws_status st = iws_world_create(&def, sc->map, &world, err);
  if (st != IWS_OK) return st;
  for (const Robot& r : sc->robots)
    if ((st = iws_world_add_robot(world, &r.def, nullptr, err)) != IWS_OK) {
      iws_world_destroy(world);
      return st;
    }
  *out = world;
  return IWS_OK;
}

}  // extern "C"
