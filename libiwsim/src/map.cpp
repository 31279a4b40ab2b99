// SPDX-License-Identifier: MIT
// Lab, Grid and Parameters files (Ciber-Rato / Intellwheels formats), and programmatic maps.
#include <cmath>
#include <cstring>
#include <new>

#include "error.hpp"
#include "map_impl.hpp"
#include "iwxml/xml_doc.hpp"

using iws::fail;
using iws::XmlDoc;

namespace {

// Row-format walls (the 2021 cell format): cells are 2 x 2, walls 0.2 thick and 4.0 high.
constexpr double kRowWallHalf = 0.1;
constexpr double kRowWallHeight = 4.0;
constexpr double kDefaultWallHeight = 4.0;    // Ciber-Rato's default for <Wall>
constexpr double kDefaultTargetRadius = 2.0;  // Ciber-Rato's default for <Target>

// Every corner lies within the lab grown by its own size on each side (a wall far outside a lab
// is a typo or an attack: it would stretch the indexes over empty space), and the map's corners
// together stay within IWS_MAX_MAP_CORNERS. Returns a reason, or nullptr.
const char* corner_problem(const iws_map* m, double x, double y) {
  const double margin = std::fmax(m->width, m->height);
  if (!(x >= -margin && x <= m->width + margin && y >= -margin && y <= m->height + margin))
    return "lies farther from the lab than the lab's size";
  return nullptr;
}

// Adds a wall unless the map's corners would exceed IWS_MAX_MAP_CORNERS.
bool push_wall(iws_map* m, iws_map::Wall&& w) {
  if (m->corners + w.corners.size() > IWS_MAX_MAP_CORNERS) return false;
  m->corners += w.corners.size();
  m->walls.push_back(std::move(w));
  return true;
}

bool add_rect(iws_map* m, double x0, double y0, double x1, double y1, double h) {
  iws_map::Wall w;
  w.height = h;
  w.corners = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  return push_wall(m, std::move(w));
}

// Decodes UTF-8 into code points, so Pattern columns count characters (PathFinder labs use '·').
std::vector<unsigned> code_points(const char* s) {
  std::vector<unsigned> out;
  const unsigned char* p = (const unsigned char*)s;
  while (*p) {
    unsigned c = *p++;
    int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
    for (int i = 0; i < extra && (*p & 0xC0) == 0x80; ++i) c = (c << 6) | (*p++ & 0x3F);
    out.push_back(c);
  }
  return out;
}

iws_status too_many_corners(const XmlDoc& doc, pugi::xml_node n, iws_error* err) {
  return doc.fail_at(err, IWS_ERR_LIMIT, n, nullptr, "the lab's walls have more than %d corners",
                     IWS_MAX_MAP_CORNERS);
}

iws_status parse_row(const XmlDoc& doc, pugi::xml_node row, iws_map* m, iws_error* err) {
  int pos = 0;
  if (!doc.integer(row, "Pos", true, &pos, err)) return IWS_ERR_VALUE;
  if (pos < 0 || pos > m->height + 2)
    return doc.fail_at(err, IWS_ERR_VALUE, row, "Pos", "<Row> Pos=%d is outside [0, the lab's Height + 2]",
                       pos);
  pugi::xml_attribute pat = row.attribute("Pattern");
  if (!pat)
    return doc.fail_at(err, IWS_ERR_VALUE, row, nullptr, "<Row> is missing the attribute Pattern");
  std::vector<unsigned> cols = code_points(pat.value());
  // A pattern's columns are a third of a 2 m cell each: no more than the lab is wide.
  if ((double)cols.size() > 1.5 * m->width + 3)
    return doc.fail_at(err, IWS_ERR_LIMIT, row, "Pattern",
                       "<Row> Pattern has %zu columns; a lab %g m wide has at most %.0f", cols.size(),
                       m->width, std::floor(1.5 * m->width + 3));
  const double r = pos;
  if (pos % 2 == 0) {  // vertical walls between cells, spanning y in [r, r+2]
    for (size_t c = 0; c < cols.size(); ++c)
      if (cols[c] == '|') {
        double x = 2.0 * (double)(c + 1) / 3.0;
        if (!add_rect(m, x - kRowWallHalf, r, x + kRowWallHalf, r + 2.0, kRowWallHeight))
          return too_many_corners(doc, row, err);
      }
  } else {  // horizontal runs of '-' at cell starts (col % 3 == 0), centred at y = r + 1
    // A run that reaches the end of the pattern ends there (Ciber-Rato: at column 39).
    const size_t cells = (cols.size() + 2) / 3;
    long start = -1;
    for (size_t cell = 0; cell <= cells; ++cell) {
      bool wall = cell < cells && cols[cell * 3] == '-';
      if (wall && start < 0) start = (long)cell;
      if (!wall && start >= 0) {
        if (!add_rect(m, 2.0 * (double)start, r + 1.0 - kRowWallHalf, 2.0 * (double)cell,
                      r + 1.0 + kRowWallHalf, kRowWallHeight))
          return too_many_corners(doc, row, err);
        start = -1;
      }
    }
  }
  return IWS_OK;
}

iws_status parse_lab(const XmlDoc& doc, iws_map* m, iws_error* err) {
  pugi::xml_node lab = doc.root();
  if (!doc.expect(lab, "Lab", err)) return IWS_ERR_PARSE;
  m->name = lab.attribute("Name").value();
  if (!doc.number(lab, "Width", true, &m->width, err)) return IWS_ERR_VALUE;
  if (!doc.number(lab, "Height", true, &m->height, err)) return IWS_ERR_VALUE;
  if (!(m->width > 0 && m->width <= IWS_MAX_LAB_SIZE))
    return doc.fail_at(err, IWS_ERR_VALUE, lab, "Width", "<Lab> Width=%g must be > 0 and <= %g",
                       m->width, IWS_MAX_LAB_SIZE);
  if (!(m->height > 0 && m->height <= IWS_MAX_LAB_SIZE))
    return doc.fail_at(err, IWS_ERR_VALUE, lab, "Height", "<Lab> Height=%g must be > 0 and <= %g",
                       m->height, IWS_MAX_LAB_SIZE);
  for (pugi::xml_node n = lab.first_child(); n; n = n.next_sibling()) {
    if (n.type() != pugi::node_element) continue;
    const char* tag = n.name();
    if (!std::strcmp(tag, "Beacon")) {
      iws_beacon b{0, 0, 0};
      if (!doc.number(n, "X", true, &b.x, err) || !doc.number(n, "Y", true, &b.y, err) ||
          !doc.number(n, "Height", false, &b.height, err))
        return IWS_ERR_VALUE;
      if (b.height < 0)
        return doc.fail_at(err, IWS_ERR_VALUE, n, "Height", "<Beacon> Height=%g is negative",
                           b.height);
      m->beacons.push_back(b);
    } else if (!std::strcmp(tag, "Target")) {
      iws_target t{0, 0, kDefaultTargetRadius};
      if (!doc.number(n, "X", true, &t.x, err) || !doc.number(n, "Y", true, &t.y, err) ||
          !doc.number(n, "Radius", false, &t.radius, err))
        return IWS_ERR_VALUE;
      if (!(t.radius > 0))
        return doc.fail_at(err, IWS_ERR_VALUE, n, "Radius", "<Target> Radius=%g must be > 0",
                           t.radius);
      m->targets.push_back(t);
    } else if (!std::strcmp(tag, "Wall")) {
      iws_map::Wall w;
      w.height = kDefaultWallHeight;
      if (!doc.number(n, "Height", false, &w.height, err)) return IWS_ERR_VALUE;
      if (w.height < 0)
        return doc.fail_at(err, IWS_ERR_VALUE, n, "Height", "<Wall> Height=%g is negative",
                           w.height);
      for (pugi::xml_node c = n.child("Corner"); c; c = c.next_sibling("Corner")) {
        iws_vec2 p{0, 0};
        if (!doc.number(c, "X", true, &p.x, err) || !doc.number(c, "Y", true, &p.y, err))
          return IWS_ERR_VALUE;
        if (w.corners.size() >= IWS_MAX_CORNERS)
          return doc.fail_at(err, IWS_ERR_LIMIT, c, nullptr, "<Wall> has more than %d corners",
                             IWS_MAX_CORNERS);
        if (const char* why = corner_problem(m, p.x, p.y))
          return doc.fail_at(err, IWS_ERR_VALUE, c, nullptr, "<Corner X=\"%g\" Y=\"%g\"> %s", p.x, p.y, why);
        w.corners.push_back(p);
      }
      if (w.corners.size() < 3)
        return doc.fail_at(err, IWS_ERR_VALUE, n, nullptr,
                           "<Wall> has %zu corner(s); a wall needs at least 3", w.corners.size());
      if (!push_wall(m, std::move(w))) return too_many_corners(doc, n, err);
    } else if (!std::strcmp(tag, "Row")) {
      iws_status st = parse_row(doc, n, m, err);
      if (st != IWS_OK) return st;
    }
    // Other tags are ignored, as Ciber-Rato does.
  }
  return IWS_OK;
}

template <class Fn>
iws_status load_with(const char* path, const char* data, size_t len, const char* source,
                     iws_error* err, Fn&& fn) {
  XmlDoc doc;
  bool ok = data ? doc.load_buffer(data, len, source, err) : doc.load_file(path, err);
  if (!ok) return err ? err->status : IWS_ERR_PARSE;
  return fn(doc);
}

iws_status lab_entry(const char* path, const char* data, size_t len, const char* source,
                     iws_map** out, iws_error* err) {
  if (!out) return fail(err, IWS_ERR_ARGUMENT, "iws_map_load_lab: out is NULL");
  return load_with(path, data, len, source, err, [&](const XmlDoc& doc) {
    iws_map* m = new (std::nothrow) iws_map();
    if (!m) return fail(err, IWS_ERR_MEMORY, "%s: out of memory", doc.source().c_str());
    iws_status st = parse_lab(doc, m, err);
    if (st != IWS_OK) {
      delete m;
      return st;
    }
    *out = m;
    return IWS_OK;
  });
}

iws_status parse_grid(const XmlDoc& doc, iws_grid* g, iws_error* err) {
  pugi::xml_node root = doc.root();
  if (!doc.expect(root, "Grid", err)) return IWS_ERR_PARSE;
  iws_grid tmp;
  tmp.count = 0;
  for (pugi::xml_node p = root.child("Position"); p; p = p.next_sibling("Position")) {
    if (tmp.count >= IWS_MAX_GRID_POSITIONS)
      return doc.fail_at(err, IWS_ERR_LIMIT, p, nullptr, "more than %d <Position> elements",
                         IWS_MAX_GRID_POSITIONS);
    iws_grid_position pos{0, 0, 0};
    double dir_deg = 0;
    if (!doc.number(p, "X", true, &pos.x, err) || !doc.number(p, "Y", true, &pos.y, err) ||
        !doc.number(p, "Dir", false, &dir_deg, err))
      return IWS_ERR_VALUE;
    pos.dir = iws::deg2rad(dir_deg);
    tmp.positions[tmp.count++] = pos;
  }
  *g = tmp;
  return IWS_OK;
}

// On/Off (also true/false, yes/no, 1/0), as Parameters files write booleans.
bool parse_switch(const char* v, int* out) {
  static const char* on[] = {"On", "on", "ON", "true", "True", "Yes", "yes", "1"};
  static const char* off[] = {"Off", "off", "OFF", "false", "False", "No", "no", "0"};
  for (const char* s : on)
    if (!std::strcmp(v, s)) return *out = 1, true;
  for (const char* s : off)
    if (!std::strcmp(v, s)) return *out = 0, true;
  return false;
}

iws_status parse_params(const XmlDoc& doc, iws_params* out, iws_error* err) {
  pugi::xml_node root = doc.root();
  if (!doc.expect(root, "Parameters", err)) return IWS_ERR_PARSE;
  iws_params p = *out;
  // Every number is bounded: a latency is a ring of that many states per robot, a cycle time is
  // multiplied into microseconds. Penalties and rewards may be negative.
  constexpr int kMaxCycles = 100000000;  // SimTime, KeyTime: about 58 days of 50 ms cycles
  constexpr int kMaxLatency = 1000;      // cycles
  constexpr int kMaxScore = 1000000;
  struct IntField { const char* name; int* field; int lo, hi; };
  struct RealField { const char* name; double* field; double hi; };
  struct SwitchField { const char* name; int* field; };
  const IntField ints[] = {
      {"SimTime", &p.sim_time, 0, kMaxCycles}, {"CycleTime", &p.cycle_time_ms, 1, 60000},
      {"KeyTime", &p.key_time, 0, kMaxCycles},
      {"NRequestsPerCycle", &p.n_requests_per_cycle, 0, 64},
      {"ObstacleLatency", &p.obstacle_latency, 0, kMaxLatency},
      {"BeaconLatency", &p.beacon_latency, 0, kMaxLatency},
      {"GroundLatency", &p.ground_latency, 0, kMaxLatency},
      {"CompassLatency", &p.compass_latency, 0, kMaxLatency},
      // Ciber-Rato reads the lower-case spelling; accept both.
      {"collisionLatency", &p.collision_latency, 0, kMaxLatency},
      {"CollisionLatency", &p.collision_latency, 0, kMaxLatency},
      {"ReturnTimePenalty", &p.return_time_penalty, -kMaxScore, kMaxScore},
      {"ArrivalTimePenalty", &p.arrival_time_penalty, -kMaxScore, kMaxScore},
      {"CollisionWallPenalty", &p.collision_wall_penalty, -kMaxScore, kMaxScore},
      {"CollisionRobotPenalty", &p.collision_robot_penalty, -kMaxScore, kMaxScore},
      {"TargetReward", &p.target_reward, -kMaxScore, kMaxScore},
      {"HomeReward", &p.home_reward, -kMaxScore, kMaxScore}};
  const RealField reals[] = {{"CompassNoise", &p.compass_noise, 360},
                             {"BeaconNoise", &p.beacon_noise, 360},
                             {"ObstacleNoise", &p.obstacle_noise, 100},
                             {"MotorsNoise", &p.motors_noise, 100},
                             {"GPSLinNoise", &p.gps_lin_noise, 1000},
                             {"GPSDirNoise", &p.gps_dir_noise, 360},
                             {"BeaconAperture", &p.beacon_aperture, 3.1416}};  // rad
  const SwitchField switches[] = {
      {"GPS", &p.gps}, {"BeaconSensor", &p.beacon_sensor}, {"CompassSensor", &p.compass_sensor},
      {"ScoreSensor", &p.score_sensor}, {"ObstacleRequestable", &p.obstacle_requestable},
      {"BeaconRequestable", &p.beacon_requestable}, {"GroundRequestable", &p.ground_requestable},
      {"CompassRequestable", &p.compass_requestable},
      {"CollisionRequestable", &p.collision_requestable}};
  for (const IntField& f : ints) {
    if (!doc.integer(root, f.name, false, f.field, err)) return IWS_ERR_VALUE;
    if (root.attribute(f.name) && (*f.field < f.lo || *f.field > f.hi))
      return doc.fail_at(err, IWS_ERR_VALUE, root, f.name, "%s=%d is outside [%d, %d]", f.name,
                         *f.field, f.lo, f.hi);
  }
  for (const RealField& f : reals) {
    if (!doc.number(root, f.name, false, f.field, err)) return IWS_ERR_VALUE;
    if (root.attribute(f.name) && !(*f.field >= 0 && *f.field <= f.hi))
      return doc.fail_at(err, IWS_ERR_VALUE, root, f.name, "%s=%g is outside [0, %g]", f.name,
                         *f.field, f.hi);
  }
  for (const SwitchField& f : switches) {
    pugi::xml_attribute a = root.attribute(f.name);
    if (a && !parse_switch(a.value(), f.field))
      return doc.fail_at(err, IWS_ERR_VALUE, root, f.name, "%s=\"%s\" is not On or Off", f.name,
                         a.value());
  }
  for (auto [name, dst] : {std::pair<const char*, char*>{"Lab", p.lab}, {"Grid", p.grid}}) {
    pugi::xml_attribute a = root.attribute(name);
    if (!a) continue;
    if (std::strlen(a.value()) >= sizeof p.lab)
      return doc.fail_at(err, IWS_ERR_LIMIT, root, name, "%s path is longer than %zu bytes", name,
                         sizeof p.lab - 1);
    std::strcpy(dst, a.value());
  }
  *out = p;
  return IWS_OK;
}

}  // namespace

extern "C" {

iws_map* iws_map_create(const char* name, double width, double height, iws_error* err) {
  if (!(width > 0 && width <= IWS_MAX_LAB_SIZE) || !(height > 0 && height <= IWS_MAX_LAB_SIZE)) {
    fail(err, IWS_ERR_VALUE, "map size %g x %g: both must be > 0 and <= %g", width, height,
         IWS_MAX_LAB_SIZE);
    return nullptr;
  }
  iws_map* m = new (std::nothrow) iws_map();
  if (!m) {
    fail(err, IWS_ERR_MEMORY, "out of memory");
    return nullptr;
  }
  m->name = name ? name : "";
  m->width = width;
  m->height = height;
  return m;
}

void iws_map_destroy(iws_map* map) { delete map; }

iws_status iws_map_add_wall(iws_map* map, double height, const iws_vec2* corners, int n,
                            iws_error* err) {
  if (!map || (!corners && n > 0)) return fail(err, IWS_ERR_ARGUMENT, "iws_map_add_wall: NULL");
  if (n < 3) return fail(err, IWS_ERR_VALUE, "a wall needs at least 3 corners, got %d", n);
  if (n > IWS_MAX_CORNERS)
    return fail(err, IWS_ERR_LIMIT, "a wall has at most %d corners, got %d", IWS_MAX_CORNERS, n);
  if (!(height >= 0) || !std::isfinite(height))
    return fail(err, IWS_ERR_VALUE, "wall height %g must be finite and >= 0", height);
  for (int i = 0; i < n; ++i)
    if (const char* why = corner_problem(map, corners[i].x, corners[i].y))
      return fail(err, IWS_ERR_VALUE, "wall corner %d (%g, %g) %s", i, corners[i].x, corners[i].y, why);
  iws_map::Wall w;
  w.height = height;
  w.corners.assign(corners, corners + n);
  if (!push_wall(map, std::move(w)))
    return fail(err, IWS_ERR_LIMIT, "the map's walls would have more than %d corners",
                IWS_MAX_MAP_CORNERS);
  return IWS_OK;
}

iws_status iws_map_add_box(iws_map* map, double height, double x0, double y0, double x1, double y1,
                           iws_error* err) {
  if (!(x1 > x0) || !(y1 > y0))
    return fail(err, IWS_ERR_VALUE, "box [%g,%g] x [%g,%g] is empty", x0, x1, y0, y1);
  iws_vec2 c[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  return iws_map_add_wall(map, height, c, 4, err);
}

iws_status iws_map_add_beacon(iws_map* map, iws_beacon b, iws_error* err) {
  if (!map) return fail(err, IWS_ERR_ARGUMENT, "iws_map_add_beacon: NULL map");
  if (!std::isfinite(b.x) || !std::isfinite(b.y) || !(b.height >= 0) || !std::isfinite(b.height))
    return fail(err, IWS_ERR_VALUE, "beacon (%g, %g) height %g: bad value", b.x, b.y, b.height);
  map->beacons.push_back(b);
  return IWS_OK;
}

iws_status iws_map_add_target(iws_map* map, iws_target t, iws_error* err) {
  if (!map) return fail(err, IWS_ERR_ARGUMENT, "iws_map_add_target: NULL map");
  if (!std::isfinite(t.x) || !std::isfinite(t.y) || !(t.radius > 0) || !std::isfinite(t.radius))
    return fail(err, IWS_ERR_VALUE, "target (%g, %g) radius %g: bad value", t.x, t.y, t.radius);
  map->targets.push_back(t);
  return IWS_OK;
}

iws_status iws_map_load_lab(const char* path, iws_map** out, iws_error* err) {
  return lab_entry(path, nullptr, 0, nullptr, out, err);
}

iws_status iws_map_load_lab_buffer(const char* data, size_t len, const char* source, iws_map** out,
                                   iws_error* err) {
  return lab_entry(nullptr, data ? data : "", data ? len : 0, source, out, err);
}

const char* iws_map_name(const iws_map* m) { return m ? m->name.c_str() : ""; }
double iws_map_width(const iws_map* m) { return m ? m->width : 0; }
double iws_map_height(const iws_map* m) { return m ? m->height : 0; }
int iws_map_wall_count(const iws_map* m) { return m ? (int)m->walls.size() : 0; }

int iws_map_wall(const iws_map* m, int i, double* height, iws_vec2* out, int cap) {
  if (!m || i < 0 || i >= (int)m->walls.size()) return -1;
  const iws_map::Wall& w = m->walls[(size_t)i];
  if (height) *height = w.height;
  int n = (int)w.corners.size();
  for (int k = 0; out && k < n && k < cap; ++k) out[k] = w.corners[(size_t)k];
  return n;
}

int iws_map_beacon_count(const iws_map* m) { return m ? (int)m->beacons.size() : 0; }
iws_beacon iws_map_beacon(const iws_map* m, int i) {
  if (!m || i < 0 || i >= (int)m->beacons.size()) return iws_beacon{0, 0, 0};
  return m->beacons[(size_t)i];
}
int iws_map_target_count(const iws_map* m) { return m ? (int)m->targets.size() : 0; }
iws_target iws_map_target(const iws_map* m, int i) {
  if (!m || i < 0 || i >= (int)m->targets.size()) return iws_target{0, 0, 0};
  return m->targets[(size_t)i];
}

iws_status iws_grid_load(const char* path, iws_grid* out, iws_error* err) {
  if (!out) return fail(err, IWS_ERR_ARGUMENT, "iws_grid_load: out is NULL");
  return load_with(path, nullptr, 0, nullptr, err,
                   [&](const XmlDoc& doc) { return parse_grid(doc, out, err); });
}

iws_status iws_grid_load_buffer(const char* data, size_t len, const char* source, iws_grid* out,
                                iws_error* err) {
  if (!out) return fail(err, IWS_ERR_ARGUMENT, "iws_grid_load_buffer: out is NULL");
  return load_with(nullptr, data ? data : "", data ? len : 0, source, err,
                   [&](const XmlDoc& doc) { return parse_grid(doc, out, err); });
}

iws_params iws_params_default(void) {
  iws_params p;
  std::memset(&p, 0, sizeof p);
  p.sim_time = 1800;
  p.cycle_time_ms = 50;
  p.key_time = 1350;
  p.compass_noise = 2.0;
  p.beacon_noise = 2.0;
  p.obstacle_noise = 0.1;
  p.motors_noise = 1.5;
  p.gps = 0;
  p.gps_lin_noise = 0.5;
  p.gps_dir_noise = 5.0;
  p.compass_sensor = 1;
  p.beacon_aperture = iws::kPi;
  p.return_time_penalty = 25;
  p.arrival_time_penalty = 100;
  p.collision_wall_penalty = 2;
  p.collision_robot_penalty = 2;
  p.target_reward = 100;
  p.home_reward = 100;
  return p;
}

iws_status iws_params_load(const char* path, iws_params* out, iws_error* err) {
  if (!out) return fail(err, IWS_ERR_ARGUMENT, "iws_params_load: out is NULL");
  return load_with(path, nullptr, 0, nullptr, err,
                   [&](const XmlDoc& doc) { return parse_params(doc, out, err); });
}

iws_status iws_params_load_buffer(const char* data, size_t len, const char* source,
                                  iws_params* out, iws_error* err) {
  if (!out) return fail(err, IWS_ERR_ARGUMENT, "iws_params_load_buffer: out is NULL");
  return load_with(nullptr, data ? data : "", data ? len : 0, source, err,
                   [&](const XmlDoc& doc) { return parse_params(doc, out, err); });
}

iws_file_kind iws_file_detect(const char* path, iws_error* err) {
  XmlDoc doc;
  if (!doc.load_file(path, err)) return IWS_FILE_UNKNOWN;
  const char* r = doc.root().name();
  if (!std::strcmp(r, "Lab")) return IWS_FILE_LAB;
  if (!std::strcmp(r, "Grid")) return IWS_FILE_GRID;
  if (!std::strcmp(r, "Parameters")) return IWS_FILE_PARAMS;
  doc.fail_at(err, IWS_ERR_PARSE, doc.root(), nullptr,
              "root element <%s> is none of <Lab>, <Grid>, <Parameters>", r);
  return IWS_FILE_UNKNOWN;
}

const char* iws_file_kind_name(iws_file_kind k) {
  switch (k) {
    case IWS_FILE_LAB: return "lab";
    case IWS_FILE_GRID: return "grid";
    case IWS_FILE_PARAMS: return "parameters";
    default: return "unknown";
  }
}

}  // extern "C"
