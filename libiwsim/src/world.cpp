// SPDX-License-Identifier: MIT
// The world's API outside the step: creation, robots, inputs and queries.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <system_error>
#include <new>

#include "error.hpp"
#include "collide.hpp"
#include "map_impl.hpp"
#include "world_impl.hpp"

using iws::fail;
using iws::Vec;

int iws_world::index_of(int id) const {
  // Ids are usually 1..n in order (they are given out that way): then robot id sits at id - 1.
  if (id >= 1 && (size_t)id <= ids.size() && ids[(size_t)id - 1] == id) return id - 1;
  auto it = std::lower_bound(ids.begin(), ids.end(), id);
  if (it == ids.end() || *it != id) return -1;
  return (int)(it - ids.begin());
}

namespace {

void add_polygon(iws_world* w, const iws_map::Wall& wall, int32_t index) {
  iws::Polygon p;
  p.first = (int32_t)w->statics.points.size();
  p.count = (int32_t)wall.corners.size();
  p.height = wall.height;
  p.box = iws::Aabb{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const iws_vec2& c : wall.corners) {
    w->statics.points.emplace_back(c.x, c.y);
    p.box.x0 = std::fmin(p.box.x0, c.x);
    p.box.y0 = std::fmin(p.box.y0, c.y);
    p.box.x1 = std::fmax(p.box.x1, c.x);
    p.box.y1 = std::fmax(p.box.y1, c.y);
  }
  for (int k = 0; k < p.count; ++k) {
    const iws_vec2& a = wall.corners[(size_t)k];
    const iws_vec2& b = wall.corners[(size_t)((k + 1) % p.count)];
    w->statics.edges.push_back(iws::Edge{Vec(a.x, a.y), Vec(b.x, b.y), index, wall.height});
  }
  w->statics.polygons.push_back(p);
}

void build_statics(iws_world* w, const iws_map* map) {
  for (size_t i = 0; i < map->walls.size(); ++i) add_polygon(w, map->walls[i], (int32_t)i);
  const double W = map->width, H = map->height;
  const Vec c[4] = {Vec(0, 0), Vec(W, 0), Vec(W, H), Vec(0, H)};
  for (int k = 0; k < 4; ++k)
    w->statics.edges.push_back(iws::Edge{c[k], c[(k + 1) & 3], -1, INFINITY});
  w->statics.build(W, H, w->def.cell_size);
  for (iws::ThreadScratch& t : w->per_thread) {
    t.edge_seen.resize(w->statics.edges.size());
    t.polygon_seen.resize(w->statics.polygons.size());
  }
  w->beacon_occluders.resize(w->beacons.size());
  for (size_t b = 0; b < w->beacons.size(); ++b)
    for (size_t e = 0; e < w->statics.edges.size(); ++e) {
      const iws::Edge& edge = w->statics.edges[e];
      // Ciber-Rato hides a beacon behind walls at least as tall as it.
      if (edge.wall >= 0 && edge.height >= w->beacons[b].height)
        w->beacon_occluders[b].push_back((int32_t)e);
    }
}

// A pose the API takes: finite, and within IWS_MAX_COORD (a pose at 1e308 would overflow the
// encoders and the indexes).
bool pose_in_bounds(double x, double y, double dir) {
  return std::fabs(x) <= IWS_MAX_COORD && std::fabs(y) <= IWS_MAX_COORD && std::isfinite(dir);
}

double sense_radius(const iws_robot_def& d) {
  double r = 0;
  for (int i = 0; i < d.sensor_count; ++i) {
    const iws_proximity_def& s = d.sensors[i];
    r = std::fmax(r, std::hypot(s.x, s.y) + s.model.max_range);
  }
  return r;
}

// A box of side `extent` overlaps at most floor(extent / cell) + 2 cells per axis, and never more
// cells than the grid has.
size_t cells_bound(double extent, double cell, const iws::GridShape& grid) {
  const double per_axis = std::floor(extent / cell) + 2;
  const double n = per_axis * per_axis;
  return n < (double)grid.ncells() ? (size_t)n : (size_t)grid.ncells();
}

// ids follows models, from index `from` on.
void relink_models(iws_world* w, size_t from = 0) {
  w->ids.resize(w->models.size());
  for (size_t i = from; i < w->models.size(); ++i) w->ids[i] = w->models[i].id;
}

// One robot's share of the dynamic index: its indexed box and the list entries it may need.
void fit_robot(iws_world* w, iws::RobotModel& m) {
  const double cell = w->bodies.shape().cell;
  // One step moves a body by at most MaxSpeed * dt; half a cell more is ample for the box
  // around both bodies. A Real robot that jumps farther is indexed by its two bodies.
  m.union_extent = std::hypot(m.width, m.height) + 0.5 * cell;
  m.cells_bound = cells_bound(m.union_extent, cell, w->bodies.shape());
  w->body_items += 2 * (size_t)m.cells_bound;
}

// The storage the step fills, reserved outside it: grown geometrically, so adding n robots one
// by one costs O(n) in all.
void reserve_body_items(iws_world* w) {
  if (w->body_items > w->body_items_reserved) {
    w->body_items_reserved = std::max(w->body_items, 2 * w->body_items_reserved);
    w->bodies.reserve_items(w->body_items_reserved);
  }
}

// Sizes the indexes that depend on the robots. The sensing index covers the farthest sensor's
// reach. The dynamic index's cells are twice the largest first gathering radius (near_radius), so
// the first pass of a sensor scan, the one that settles most sensors, visits at most 2 x 2 cells
// (and never fewer than the static index's cells); the rarer second pass over a long reach visits
// more. Sized by the whole reach instead, a lab seen by Ciber-Rato's 20 m IRs was one cell: every
// scan and every body test looked at every robot. Cells as large as the radius were measured
// slower: the query's 3 x 3 cells cost more than the fewer bodies in them save. Each robot's
// indexed box and the storage the step fills are sized here, never inside a step. Rebuilding only
// when a robot sees or gathers farther than any before keeps adding robots cheap.
void refit_indexes(iws_world* w, bool rebuild) {
  const iws::StaticIndex& st = w->statics;
  if (rebuild || w->sensing.reach < 0) {
    double reach = 0, near = 0;
    for (const iws::RobotModel& m : w->models) {
      reach = std::fmax(reach, m.sense_radius);
      near = std::fmax(near, m.near_radius);
    }
    w->sensing.build(st, w->width, w->height, reach);
    // The first pass of a scan gathers walls from lists of its own reach: in a lab that 20 m IRs
    // see whole, the far reach's lists hold every wall.
    w->near_sensing.build(st, w->width, w->height, near);
    w->near_reach = near;
    double cell = std::fmax(st.shape.cell, 2 * near);
    iws::GridShape dyn = iws::GridShape::over(w->width, w->height, cell);
    while ((double)dyn.nx * dyn.ny > iws::StaticIndex::kMaxCells)
      dyn = iws::GridShape::over(w->width, w->height, cell *= 2);
    w->bodies.reset(dyn);
    w->visit_cells.assign((size_t)dyn.ncells() + 1, 0);
    w->placement.valid = false;
  }
  w->body_items = 0;
  for (iws::RobotModel& m : w->models) fit_robot(w, m);
  reserve_body_items(w);
}

// Robot i's body where it stands.
iws::Obb standing_body(const iws_world* w, size_t i) {
  const iws_robot_def& d = w->defs[i];
  const iws_robot_state& s = w->state.robots[i].pub;
  return iws::body_at(s.x, s.y, s.dir, d.width, d.height, d.com, d.shape);
}

void place(const iws_world* w, int32_t id, const iws::Aabb& box) {
  int ix0, iy0, ix1, iy1;
  w->placement.shape.range(box, &ix0, &iy0, &ix1, &iy1);
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix)
      w->placement.cells[(size_t)(iy * w->placement.shape.nx + ix)].push_back({id, box});
}

void build_placement(const iws_world* w) {
  iws_world::Placement& p = w->placement;
  p.shape = w->bodies.shape();
  p.cells.assign((size_t)p.shape.ncells(), {});
  p.seen.resize(w->ids.empty() ? 1 : (size_t)w->def.max_robots);
  for (size_t i = 0; i < w->models.size(); ++i) place(w, w->ids[i], standing_body(w, i).box);
  p.valid = true;
}

iws_robot_state initial_state(const iws_robot_def& d) {
  iws_robot_state s;
  std::memset(&s, 0, sizeof s);
  s.id = d.id;
  s.type = d.type;
  s.x = d.x;
  s.y = d.y;
  s.dir = iws::normalize_angle(d.dir);
  s.ground = -1;
  s.proximity_count = d.sensor_count;
  for (int i = 0; i < d.sensor_count; ++i) {
    s.proximity[i].id = d.sensors[i].id;
    s.proximity[i].status = IWS_PROX_NO_RETURN;
    s.proximity[i].value = d.sensors[i].model.no_return;
    s.proximity[i].distance = -1;
  }
  s.compass = s.dir;
  s.gps_x = s.x;
  s.gps_y = s.y;
  s.gps_dir = s.dir;
  return s;
}

}  // namespace

extern "C" {

const char* iws_version(void) { return "0.1.0"; }

iws_status iws_error_vset(iws_error* err, iws_status status, const char* fmt, va_list ap) {
  if (err) {
    err->status = status;
    std::vsnprintf(err->message, sizeof err->message, fmt, ap);
  }
  return status;
}

iws_status iws_error_set(iws_error* err, iws_status status, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  iws_error_vset(err, status, fmt, ap);
  va_end(ap);
  return status;
}

const char* iws_status_name(iws_status s) {
  switch (s) {
    case IWS_OK: return "ok";
    case IWS_ERR_ARGUMENT: return "bad argument";
    case IWS_ERR_IO: return "i/o error";
    case IWS_ERR_PARSE: return "parse error";
    case IWS_ERR_VALUE: return "bad value";
    case IWS_ERR_LIMIT: return "limit exceeded";
    case IWS_ERR_STATE: return "state mismatch";
    case IWS_ERR_MEMORY: return "out of memory";
  }
  return "unknown status";
}

iws_world_def iws_world_def_default(void) {
  iws_world_def d;
  std::memset(&d, 0, sizeof d);
  d.dt = 0.1;
  d.seed = 1;
  d.noise = 1;
  d.message_range = 8.0;
  d.max_robots = 64;
  d.cell_size = 2.0;
  d.threads = 1;
  return d;
}

iws_status iws_world_create(const iws_world_def* def, const iws_map* map, iws_world** out,
                            iws_error* err) {
  if (!def || !map || !out) return fail(err, IWS_ERR_ARGUMENT, "iws_world_create: NULL argument");
  if (!(def->dt > 0) || !std::isfinite(def->dt))
    return fail(err, IWS_ERR_VALUE, "dt %g must be > 0 s", def->dt);
  if (!(def->message_range >= 0) || !std::isfinite(def->message_range))
    return fail(err, IWS_ERR_VALUE, "message_range %g must be >= 0 m", def->message_range);
  if (def->max_robots < 1 || def->max_robots > IWS_MAX_ROBOTS)
    return fail(err, IWS_ERR_VALUE, "max_robots %d is outside [1, %d]", def->max_robots, IWS_MAX_ROBOTS);
  if (!(def->cell_size > 0) || !std::isfinite(def->cell_size))
    return fail(err, IWS_ERR_VALUE, "cell_size %g must be > 0 m", def->cell_size);
  if (def->threads < 1 || def->threads > IWS_MAX_THREADS)
    return fail(err, IWS_ERR_VALUE, "threads %d is outside [1, %d]", def->threads, IWS_MAX_THREADS);
  std::unique_ptr<iws_world> owner;
  try {
    owner.reset(new iws_world());
    iws_world* w = owner.get();
    w->def = *def;
    w->width = map->width;
    w->height = map->height;
    w->beacons = map->beacons;
    w->targets = map->targets;
    w->per_thread.resize((size_t)def->threads);
    build_statics(w, map);
    refit_indexes(w, true);
    w->models.reserve((size_t)def->max_robots);
    w->defs.reserve((size_t)def->max_robots);
    w->state.robots.reserve((size_t)def->max_robots);
    w->state.inboxes.reserve((size_t)def->max_robots);
    w->scratch.reserve((size_t)def->max_robots);
    w->views.reserve((size_t)def->max_robots);
    // Near segments: every static edge plus four per robot, the most one robot can gather.
    for (iws::ThreadScratch& t : w->per_thread) {
      t.near.reserve(w->statics.edges.size() + 4 * (size_t)def->max_robots, (size_t)def->max_robots);
      t.near.width = iws::NearSet::widest();
      t.robot_seen.resize((size_t)def->max_robots);
    }
    w->speakers.reserve((size_t)def->max_robots);
    w->visits.reserve((size_t)def->max_robots);
    if (def->threads > 1) w->pool.reset(new iws::StepPool(def->threads));
    *out = owner.release();
    return IWS_OK;
  } catch (const std::bad_alloc&) {
    return fail(err, IWS_ERR_MEMORY, "out of memory building the world");
  } catch (const std::system_error& e) {  // the threads could not be started
    return fail(err, IWS_ERR_MEMORY, "cannot start %d step threads: %s", def->threads, e.what());
  }
}

void iws_world_destroy(iws_world* w) { delete w; }

iws_status iws_world_add_robot(iws_world* w, const iws_robot_def* def, int* out_id,
                               iws_error* err) {
  if (!w || !def) return fail(err, IWS_ERR_ARGUMENT, "iws_world_add_robot: NULL argument");
  iws_robot_def d = *def;
  if (d.sensor_count == 0) iws_robot_def_default_sensors(&d);
  iws_status st = iws_robot_def_check(&d, err);
  if (st != IWS_OK) return st;
  if ((int)w->models.size() >= w->def.max_robots)
    return fail(err, IWS_ERR_LIMIT, "the world is full (%d robots)", w->def.max_robots);
  if (d.id == 0) {
    // The lowest free id: ids are ascending and distinct, so ids[i] == i + 1 holds for a prefix
    // and the first gap is where it stops holding (n + 1 when there is none).
    const std::vector<int32_t>& ids = w->ids;
    size_t lo = 0, hi = ids.size();
    while (lo < hi) {
      const size_t mid = lo + (hi - lo) / 2;
      if (ids[mid] == (int32_t)mid + 1) lo = mid + 1;
      else hi = mid;
    }
    d.id = (int)lo + 1;
  } else if (w->index_of(d.id) >= 0) {
    return fail(err, IWS_ERR_VALUE, "robot Id %d is taken", d.id);
  }
  try {
    iws::RobotModel m{};
    m.id = d.id;
    m.type = d.type;
    m.sensor_count = d.sensor_count;
    m.width = d.width;
    m.height = d.height;
    m.com = d.com;
    m.shape = d.shape;
    m.max_speed = d.max_speed;
    m.curve = d.acceleration_curve;
    m.encoder = d.encoder;
    m.nav = d.nav;
    m.sense_radius = sense_radius(d);
    m.lane_slot = w->lane_pool.acquire(d);
    m.lanes = w->lane_pool.lanes(m.lane_slot);
    // Long-range sensors (Ciber-Rato's IR sees 20 m) mostly find something near: a first scan
    // gathers only what lies within 2 m beyond the farthest mount (see RobotModel::near_radius).
    double mount = 0;
    for (int k = 0; k < d.sensor_count; ++k)
      mount = std::fmax(mount, m.lanes->at(iws::SensorLanes::kMountDistance, k));
    m.near_radius = mount + 2.0 < 0.5 * m.sense_radius ? mount + 2.0 : m.sense_radius;

    iws::RobotState s;
    std::memset(&s, 0, sizeof s);
    s.pub = initial_state(d);
    s.rng = iws::Rng::seeded(w->def.seed, (uint64_t)d.id);
    const size_t at = (size_t)(std::lower_bound(w->ids.begin(), w->ids.end(), d.id) - w->ids.begin());
    const bool rebuild = m.sense_radius > w->sensing.reach || m.near_radius > w->near_reach;
    w->models.insert(w->models.begin() + (long)at, m);
    w->defs.insert(w->defs.begin() + (long)at, d);
    w->ids.insert(w->ids.begin() + (long)at, d.id);
    relink_models(w, at);
    if (rebuild) {
      refit_indexes(w, true);
    } else {
      fit_robot(w, w->models[at]);
      reserve_body_items(w);
    }
    w->state.robots.insert(w->state.robots.begin() + (long)at, s);
    iws::Inbox empty;
    empty.count = empty.bytes = 0;
    w->state.inboxes.insert(w->state.inboxes.begin() + (long)at, empty);
    w->scratch.resize(w->models.size());
    w->views.resize(w->models.size());
    w->visits.resize(w->models.size());
    w->bodies_valid = false;
    if (w->placement.valid) place(w, d.id, standing_body(w, at).box);
  } catch (const std::bad_alloc&) {
    w->placement.valid = false;
    return fail(err, IWS_ERR_MEMORY, "out of memory adding a robot");
  }
  if (out_id) *out_id = d.id;
  return IWS_OK;
}

iws_status iws_world_add_robots(iws_world* w, const iws_robot_def* defs, int n, int* out_ids,
                                iws_error* err) {
  if (!w || (!defs && n > 0) || n < 0) return fail(err, IWS_ERR_ARGUMENT, "iws_world_add_robots: bad arguments");
  if ((size_t)n > (size_t)w->def.max_robots - w->models.size())
    return fail(err, IWS_ERR_LIMIT, "%d robots do not fit: the world holds %zu of %d", n,
                w->models.size(), w->def.max_robots);
  try {
    // All or none: every definition and the explicit ids are checked before anything is added.
    std::vector<int32_t> given;
    for (int k = 0; k < n; ++k) {
      iws_robot_def d = defs[k];
      if (d.sensor_count == 0) iws_robot_def_default_sensors(&d);
      const iws_status st = iws_robot_def_check(&d, err);
      if (st != IWS_OK) {
        if (err) {
          char msg[sizeof err->message];
          std::snprintf(msg, sizeof msg, "%s", err->message);
          fail(err, st, "robot %d of %d: %s", k, n, msg);
        }
        return st;
      }
      if (d.id != 0) {
        if (w->index_of(d.id) >= 0) return fail(err, IWS_ERR_VALUE, "robot %d of %d: Id %d is taken", k, n, d.id);
        given.push_back(d.id);
      }
    }
    std::sort(given.begin(), given.end());
    for (size_t k = 1; k < given.size(); ++k)
      if (given[k] == given[k - 1]) return fail(err, IWS_ERR_VALUE, "Id %d is given twice", given[k]);
    // Explicit ids first, so a robot with id 0 never takes an id the batch names.
    std::vector<int> ids((size_t)n, 0);
    std::vector<int> added;
    added.reserve((size_t)n);
    for (int pass = 0; pass < 2; ++pass)
      for (int k = 0; k < n; ++k) {
        if ((defs[k].id != 0) != (pass == 0)) continue;
        const iws_status st = iws_world_add_robot(w, &defs[k], &ids[(size_t)k], err);
        if (st != IWS_OK) {  // only out of memory gets here: take back what was added
          for (int id : added) iws_world_remove_robot(w, id);
          return st;
        }
        added.push_back(ids[(size_t)k]);
      }
    if (out_ids) std::copy(ids.begin(), ids.end(), out_ids);
  } catch (const std::bad_alloc&) {
    return fail(err, IWS_ERR_MEMORY, "out of memory adding robots");
  }
  return IWS_OK;
}

iws_status iws_world_remove_robot(iws_world* w, int id) {
  int i = w ? w->index_of(id) : -1;
  if (i < 0) return IWS_ERR_ARGUMENT;
  w->lane_pool.release(w->models[i].lane_slot);
  w->models.erase(w->models.begin() + i);
  w->defs.erase(w->defs.begin() + i);
  relink_models(w, (size_t)i);  // the ids before i did not move
  refit_indexes(w, false);
  w->state.robots.erase(w->state.robots.begin() + i);
  w->state.inboxes.erase(w->state.inboxes.begin() + i);
  w->scratch.resize(w->models.size());
  w->views.resize(w->models.size());
  w->visits.resize(w->models.size());
  w->bodies_valid = false;
  w->placement.valid = false;
  return IWS_OK;
}

int iws_world_robot_count(const iws_world* w) { return w ? (int)w->models.size() : 0; }

int iws_world_robot_ids(const iws_world* w, int* ids, int cap) {
  if (!w) return 0;
  const int n = (int)w->ids.size();
  if (ids && cap > 0) std::copy(w->ids.begin(), w->ids.begin() + std::min(n, cap), ids);
  return n;
}

const iws_robot_def* iws_world_robot_def(const iws_world* w, int id) {
  int i = w ? w->index_of(id) : -1;
  return i < 0 ? nullptr : &w->defs[(size_t)i];
}

static double clamp_power(double p) {
  if (!(p == p)) return 0.0;  // NaN commands stop the wheel
  return p > IWS_MOTOR_MAX_POWER ? IWS_MOTOR_MAX_POWER
                                 : (p < -IWS_MOTOR_MAX_POWER ? -IWS_MOTOR_MAX_POWER : p);
}

iws_status iws_world_set_motors(iws_world* w, int id, double left, double right) {
  int i = w ? w->index_of(id) : -1;
  if (i < 0) return IWS_ERR_ARGUMENT;
  iws_robot_state& s = w->state.robots[(size_t)i].pub;
  s.motor_in[0] = clamp_power(left);
  s.motor_in[1] = clamp_power(right);
  return IWS_OK;
}

iws_status iws_world_set_pose(iws_world* w, int id, double x, double y, double dir) {
  int i = w ? w->index_of(id) : -1;
  if (i < 0 || !pose_in_bounds(x, y, dir)) return IWS_ERR_ARGUMENT;
  iws::RobotState& s = w->state.robots[(size_t)i];
  s.cmd_x = x;
  s.cmd_y = y;
  s.cmd_dir = iws::normalize_angle(dir);
  s.has_cmd = 1;
  return IWS_OK;
}

iws_status iws_world_hold(iws_world* w, int id, int hold) {
  int i = w ? w->index_of(id) : -1;
  if (i < 0) return IWS_ERR_ARGUMENT;
  w->state.robots[(size_t)i].held = hold != 0;
  return IWS_OK;
}

iws_status iws_world_place(iws_world* w, int id, double x, double y, double dir) {
  int i = w ? w->index_of(id) : -1;
  if (i < 0 || !pose_in_bounds(x, y, dir)) return IWS_ERR_ARGUMENT;
  iws::RobotState& s = w->state.robots[(size_t)i];
  s.pub.x = x;
  s.pub.y = y;
  s.pub.dir = iws::normalize_angle(dir);
  s.pub.motor_out[0] = s.pub.motor_out[1] = 0;
  s.has_cmd = 0;
  w->bodies_valid = false;
  w->placement.valid = false;
  return IWS_OK;
}

iws_status iws_world_say(iws_world* w, int id, const void* text, size_t len) {
  int i = w ? w->index_of(id) : -1;
  if (i < 0 || !text || len == 0 || len > IWS_MESSAGE_MAX_SEND) return IWS_ERR_ARGUMENT;
  iws::RobotState& s = w->state.robots[(size_t)i];
  std::memcpy(s.say, text, len);
  s.say_length = (uint32_t)len;
  return IWS_OK;
}

const iws_robot_state* iws_world_robot_state(const iws_world* w, int id) {
  int i = w ? w->index_of(id) : -1;
  return i < 0 ? nullptr : &w->state.robots[(size_t)i].pub;
}

int iws_world_messages(const iws_world* w, int id, iws_message* out, int cap) {
  if (!w || !w->state.any_inbox) return 0;  // the usual step: nobody spoke
  int i = w->index_of(id);
  if (i < 0) return 0;
  const iws::Inbox& in = w->state.inboxes[(size_t)i];
  for (uint32_t k = 0; out && k < in.count && (int)k < cap; ++k) {
    out[k].from = in.entries[k].from;
    out[k].length = in.entries[k].length;
    out[k].text = in.text + in.entries[k].offset;
  }
  return (int)in.count;
}

iws_status iws_world_robot_corners(const iws_world* w, int id, iws_vec2 out[4]) {
  int i = w ? w->index_of(id) : -1;
  if (i < 0 || !out) return IWS_ERR_ARGUMENT;
  const iws_robot_def& d = w->defs[(size_t)i];
  const iws_robot_state& s = w->state.robots[(size_t)i].pub;
  iws::Obb o = iws::body_at(s.x, s.y, s.dir, d.width, d.height, d.com, d.shape);
  for (int k = 0; k < 4; ++k) out[k] = iws_vec2{o.corner[k].x(), o.corner[k].y()};
  return IWS_OK;
}

iws_world_counters iws_world_get_counters(const iws_world* w) {
  return w ? w->state.counters : iws_world_counters{};
}

double iws_world_time(const iws_world* w) { return w ? (double)w->state.steps * w->def.dt : 0; }

const iws_world_def* iws_world_get_def(const iws_world* w) { return w ? &w->def : nullptr; }

}  // extern "C"

namespace {

// iws_world_pose_is_free's test, the robot at index `skip` (if any) not counted.
int pose_is_free(const iws_world* w, const iws_robot_def* d, double x, double y, double dir, int skip) {
  if (!w || !d || !pose_in_bounds(x, y, dir)) return -1;
  const iws::Obb b = iws::body_at(x, y, dir, d->width, d->height, d->com, d->shape);
  if (iws::touches_limits(w->width, w->height, b) ||
      iws::touches_walls(w->statics, b, nullptr, nullptr))
    return 0;
  try {
    if (!w->placement.valid) build_placement(w);
  } catch (const std::bad_alloc&) {
    w->placement.valid = false;
    return -1;
  }
  iws_world::Placement& p = w->placement;
  p.seen.next();
  int ix0, iy0, ix1, iy1;
  p.shape.range(b.box, &ix0, &iy0, &ix1, &iy1);
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix)
      for (const iws_world::Placement::Entry& e : p.cells[(size_t)(iy * p.shape.nx + ix)]) {
        if (!e.box.overlaps(b.box)) continue;
        const int i = w->index_of(e.id);
        if (i < 0 || i == skip || !p.seen.first_visit(i)) continue;
        if (iws::obb_overlap(b, standing_body(w, (size_t)i))) return 0;
      }
  return 1;
}

}  // namespace

extern "C" int iws_world_pose_is_free(const iws_world* w, const iws_robot_def* d, double x,
                                      double y, double dir) {
  return pose_is_free(w, d, x, y, dir, -1);
}

extern "C" int iws_world_pose_is_free_for(const iws_world* w, int id, double x, double y, double dir) {
  if (!w) return -1;
  const int i = w->index_of(id);
  if (i < 0) return -1;
  return pose_is_free(w, &w->defs[(size_t)i], x, y, dir, i);
}
