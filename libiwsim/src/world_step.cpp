// SPDX-License-Identifier: MIT
// One step of the world: motors, next poses, simultaneous collision decisions, commit, sensors,
// messages. Nothing here allocates: every buffer was sized when robots were added.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "collide.hpp"
#include "sensor_scan.hpp"
#include "world_impl.hpp"

namespace iws {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

// --- motion --------------------------------------------------------------------------------

// Seed eq 4.4 and SEED-NOTES section 3: the motor filter, then explicit Euler on the unicycle.
void next_pose(const iws_world& w, const RobotModel& m, RobotState& rs, RobotScratch& sc) {
  iws_robot_state& s = rs.pub;
  const double dt = w.def.dt;
  if (m.type == IWS_ROBOT_REAL) {
    const bool moved = rs.has_cmd && !rs.held;
    sc.nx = moved ? rs.cmd_x : s.x;
    sc.ny = moved ? rs.cmd_y : s.y;
    sc.ndir = moved ? rs.cmd_dir : s.dir;
    s.v = std::hypot(sc.nx - s.x, sc.ny - s.y) / dt;
    s.omega = normalize_angle(sc.ndir - s.dir) / dt;
    return;
  }
  const double c = m.curve;
  const bool motor_noise = w.def.noise && m.nav.motor_noise > 0;
  for (int k = 0; k < 2; ++k) {
    double out = (1.0 - c) * s.motor_in[k] + c * s.motor_out[k];
    if (motor_noise) out *= 1.0 + m.nav.motor_noise * rs.rng.gaussian();
    s.motor_out[k] = out;
  }
  const double ms = m.max_speed;
  sc.wheel_v[0] = ms * s.motor_out[0] / IWS_MOTOR_MAX_POWER;
  sc.wheel_v[1] = ms * s.motor_out[1] / IWS_MOTOR_MAX_POWER;
  s.v = ms * (s.motor_out[0] + s.motor_out[1]) / (2.0 * IWS_MOTOR_MAX_POWER);
  s.omega = (sc.wheel_v[1] - sc.wheel_v[0]) / m.height;
  // sc.cur.u is exactly (cos dir, sin dir): the body already paid for the trigonometry.
  if (rs.held) {  // the motors follow their commands; the body stays (iws_world_hold)
    sc.wheel_v[0] = sc.wheel_v[1] = 0;
    s.v = s.omega = 0;
    sc.nx = s.x, sc.ny = s.y, sc.ndir = s.dir;
    return;
  }
  sc.nx = s.x + s.v * sc.cur.u.x() * dt;
  sc.ny = s.y + s.v * sc.cur.u.y() * dt;
  sc.ndir = normalize_angle(s.dir + s.omega * dt);
}

// --- collisions ----------------------------------------------------------------------------

bool touches_bodies(const iws_world& w, ThreadScratch& ts, int i, const Obb& b) {
  const DynamicIndex& dyn = w.bodies;
  int ix0, iy0, ix1, iy1;
  dyn.shape().range(b.box, &ix0, &iy0, &ix1, &iy1);
  ts.robot_seen.next();
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      const int c = iy * dyn.shape().nx + ix;
      const Aabb* eb = dyn.boxes(c);  // holds the entry's bodies: one that misses b's box misses b
      for (const int32_t* r = dyn.begin(c); r != dyn.end(c); ++r, ++eb) {
        if (!eb->overlaps(b.box)) continue;
        if (*r == i || !ts.robot_seen.first_visit(*r)) continue;
        const RobotScratch& o = w.scratch[(size_t)*r];
        if (obb_overlap(b, o.cur) || obb_overlap(b, o.next)) return true;
      }
    }
  return false;
}

// A driven robot's current and next bodies nearly coincide: index the box around both once. A
// Real robot that jumped far is indexed by its two boxes, so no entry spans more cells than the
// bound reserved for it (RobotModel::cells_bound). Either way the index only finds candidates;
// the exact tests use the bodies, so which boxes are indexed never changes a result.
int body_boxes(const iws_world& w, size_t i, Aabb out[2]) {
  const RobotScratch& sc = w.scratch[i];
  const Aabb u{std::fmin(sc.cur.box.x0, sc.next.box.x0), std::fmin(sc.cur.box.y0, sc.next.box.y0),
               std::fmax(sc.cur.box.x1, sc.next.box.x1), std::fmax(sc.cur.box.y1, sc.next.box.y1)};
  const double limit = w.models[i].union_extent;
  if (u.x1 - u.x0 <= limit && u.y1 - u.y0 <= limit) {
    out[0] = u;
    return 1;
  }
  out[0] = sc.cur.box;
  out[1] = sc.next.box;
  return 2;
}

void index_bodies(iws_world& w, size_t n) {
  DynamicIndex& dyn = w.bodies;
  dyn.begin();
  Aabb boxes[2];
  for (size_t i = 0; i < n; ++i)
    for (int k = 0, nb = body_boxes(w, i, boxes); k < nb; ++k) dyn.count(boxes[k]);
  dyn.commit_counts();
  for (size_t i = 0; i < n; ++i)
    for (int k = 0, nb = body_boxes(w, i, boxes); k < nb; ++k) dyn.add(boxes[k], (int32_t)i);
}

// --- commit --------------------------------------------------------------------------------

void commit(const iws_world& w, ThreadScratch& ts, const RobotModel& m, RobotState& rs,
            RobotScratch& sc) {
  iws_robot_state& s = rs.pub;
  const bool real = m.type == IWS_ROBOT_REAL;
  // A blocked disc still turns: turning in place leaves its outline where it was, so the turn
  // touches nothing new (Ciber-Rato's rule: the translation is cancelled, the rotation kept).
  const bool turns_only = sc.touch && !real && m.shape == IWS_BODY_DISC;
  const bool moves = real || !sc.touch || turns_only;
  const int was = s.collision;
  s.collision = sc.touch != 0;
  s.contact = sc.touch;
  if (s.collision && !was) ++s.collisions;
  if (sc.touch) {
    if (real) ++ts.real_contacts;
    else ++ts.blocked_moves;
  }
  if (!moves) {
    sc.next = sc.cur;  // the body stays where it was
    rs.has_cmd = 0;
    return;
  }
  if (turns_only) {
    sc.nx = s.x, sc.ny = s.y;
    sc.next = Obb::disc(s.x, s.y, sc.ndir, m.width);
  }
  // Wheel travel (m): from the wheel speeds for a driven robot, from the pose change for a Real
  // one (its own odometry is outside the world; this gives its encoders a consistent reading) or
  // a blocked disc that only turned.
  double dl, dr;
  if (real || turns_only) {
    const double ds = (sc.nx - s.x) * sc.cur.u.x() + (sc.ny - s.y) * sc.cur.u.y();
    const double dth = normalize_angle(sc.ndir - s.dir);
    dl = ds - dth * m.height * 0.5;
    dr = ds + dth * m.height * 0.5;
  } else {
    dl = sc.wheel_v[0] * w.def.dt;
    dr = sc.wheel_v[1] * w.def.dt;
  }
  if (w.def.noise && m.encoder.slip_sd > 0) {
    dl *= 1.0 + m.encoder.slip_sd * rs.rng.gaussian();
    dr *= 1.0 + m.encoder.slip_sd * rs.rng.gaussian();
  }
  rs.wheel_travel[0] += dl;
  rs.wheel_travel[1] += dr;
  const double per_tick = kTwoPi * m.encoder.wheel_radius / m.encoder.ticks_per_rev;
  for (int k = 0; k < 2; ++k) {
    // A counter saturates rather than overflow (a Real robot teleported back and forth by its
    // agent can pile up travel; the conversion of a double beyond int64 would be undefined).
    const double ticks = std::floor(rs.wheel_travel[k] / per_tick);
    s.encoder_ticks[k] = ticks >= 9.2e18 ? INT64_MAX : ticks <= -9.2e18 ? INT64_MIN : ticks == ticks ? (int64_t)ticks : 0;
  }
  s.path_length += std::hypot(sc.nx - s.x, sc.ny - s.y);
  s.x = sc.nx;
  s.y = sc.ny;
  s.dir = sc.ndir;
  rs.has_cmd = 0;
}

// --- sensors -------------------------------------------------------------------------------

// Rounds to the sensor's step q (see SensorLanes::kQuantumInverse for q_inverse).
double quantise(double v, double q, double q_inverse) {
  if (!(q > 0)) return v;
  if (q_inverse > 0) return std::round(v * q_inverse) / q_inverse;
  return std::round(v / q) * q;
}

// Sensor k's output model for a true distance (iws_proximity_model_output, without its call for
// the common kinds, whose parameters are all in the lanes).
double output(const RobotModel& m, int k, double d) {
  const iws_output_kind kind = m.lanes->kind[k];
  if (kind == IWS_OUTPUT_DISTANCE) return d;
  if (kind == IWS_OUTPUT_CIBERRATO) return d <= 0.01 ? 100.0 : 1.0 / d;
  return iws_proximity_model_output(m.lanes->model[k], d);
}

// The readings (model output, noise, quantisation, status) for the distances, in sensor order:
// the noise stream is drawn in the same order whatever the scan did.
void read_proximity(iws_world& w, const RobotModel& m, RobotState& rs, const double* dist2) {
  iws_robot_state& s = rs.pub;
  const bool noise = w.def.noise != 0;
  const SensorLanes& lanes = *m.lanes;  // everything a reading needs but a curve's table
  // Every sensor first as if it saw nothing, without branches (which ones did is a coin toss to
  // the branch predictor); then the ones that did, in sensor order.
  uint32_t seen = 0;
  double dists[IWS_MAX_SENSORS];
  for (int k = 0; k < m.sensor_count; ++k) {
    // sqrt(+inf) is +inf, beyond any range: most sensors need no root.
    const double dist = dist2[k] == INFINITY ? INFINITY : std::sqrt(dist2[k]);
    iws_proximity_reading& out = s.proximity[k];
    out.id = lanes.id[k];
    out.status = IWS_PROX_NO_RETURN;
    out.value = lanes.at(SensorLanes::kNoReturn, k);
    out.distance = -1;
    dists[k] = dist;
    seen |= (uint32_t)(dist <= lanes.at(SensorLanes::kRange, k)) << k;
  }
  using L = SensorLanes;
  for (; seen != 0; seen &= seen - 1) {
    const int k = __builtin_ctz(seen);
    const double dist = dists[k];
    iws_proximity_reading& out = s.proximity[k];
    out.distance = dist;
    const double dropout = lanes.at(L::kDropout, k);
    if (noise && dropout > 0 && rs.rng.uniform() < dropout) {
      out.status = IWS_PROX_DROPOUT;
      out.value = lanes.at(L::kNoReturn, k);
      continue;
    }
    const double q = lanes.at(L::kQuantum, k), q_inverse = lanes.at(L::kQuantumInverse, k);
    const double min_range = lanes.at(L::kMinRange, k);
    if (dist < min_range) {
      out.status = IWS_PROX_TOO_CLOSE;
      out.value = quantise(output(m, k, min_range), q, q_inverse);
      continue;
    }
    double value = output(m, k, dist);
    const double noise_sd = lanes.at(L::kNoiseSd, k), noise_rel = lanes.at(L::kNoiseRel, k);
    if (noise && noise_sd > 0) value += noise_sd * rs.rng.gaussian();
    if (noise && noise_rel > 0) value += value * noise_rel * rs.rng.gaussian();
    out.status = IWS_PROX_OK;
    out.value = quantise(value, q, q_inverse);
  }
}

// Whether the target's disc holds the whole body: a disc's far rim (the test Ciber-Rato and the
// referee make), or all four corners of a rectangle (a disc is convex).
bool body_within(const Obb& body, const iws_target& tg) {
  if (body.radius > 0)
    return std::hypot(body.centre.x() - tg.x, body.centre.y() - tg.y) <= tg.radius - body.radius;
  for (const Vec& c : body.corner)
    if (!(std::hypot(c.x() - tg.x, c.y() - tg.y) <= tg.radius)) return false;
  return true;
}

// `body`: the robot's body at its final pose (the whole-body ground rule reads it).
void read_navigation(iws_world& w, const RobotModel& m, RobotState& rs, const Obb& body) {
  iws_robot_state& s = rs.pub;
  const iws_nav_def& nav = m.nav;
  const bool noise = w.def.noise != 0;
  auto noisy = [&](double value, double sd) {
    return noise && sd > 0 ? value + sd * rs.rng.gaussian() : value;
  };
  if (nav.sensors & IWS_SENSE_COMPASS) s.compass = normalize_angle(noisy(s.dir, nav.compass_noise));
  if (nav.sensors & IWS_SENSE_GPS) {
    s.gps_x = noisy(s.x, nav.gps_noise);
    s.gps_y = noisy(s.y, nav.gps_noise);
    s.gps_dir = normalize_angle(noisy(s.dir, nav.gps_dir_noise));
  }
  const Vec c(s.x, s.y);
  const int nb = (nav.sensors & IWS_SENSE_BEACON) ? (int)(w.beacons.size() < 8 ? w.beacons.size() : 8) : 0;
  s.beacon_count = nb;
  for (int b = 0; b < nb; ++b) {
    const Vec bp(w.beacons[(size_t)b].x, w.beacons[(size_t)b].y);
    bool hidden = false;
    for (int32_t e : w.beacon_occluders[(size_t)b]) {
      const Edge& edge = w.statics.edges[(size_t)e];
      if (segments_touch(c, bp, edge.a, edge.b)) {
        hidden = true;
        break;
      }
    }
    double angle = 0;
    if (!hidden) {
      const Vec dlt = bp - c;
      angle = normalize_angle(noisy(normalize_angle(std::atan2(dlt.y(), dlt.x()) - s.dir),
                                    nav.beacon_noise));
      hidden = std::fabs(angle) > nav.beacon_aperture;
    }
    s.beacon_visible[b] = !hidden;
    s.beacon_angle[b] = hidden ? 0.0 : angle;
  }
  s.ground = -1;
  if (!(nav.sensors & IWS_SENSE_GROUND)) return;
  const bool whole = nav.ground_rule == IWS_GROUND_WHOLE_BODY;
  for (size_t t = 0; t < w.targets.size(); ++t) {
    const iws_target& tg = w.targets[t];
    if (whole ? body_within(body, tg) : std::hypot(s.x - tg.x, s.y - tg.y) <= tg.radius)
      s.ground = (int)t;
  }
}

// Robots [b, e)'s readings from their bodies in scratch.next and the views.
void sense_range(iws_world& w, ThreadScratch& ts, size_t b, size_t e) {
  for (size_t j = b; j < e; ++j) {
    const size_t i = (size_t)w.visits[j];
    RobotState& rs = w.state.robots[i];
    const RobotModel& m = w.models[i];
    const Vec pos(rs.pub.x, rs.pub.y);
    const Vec& u = w.scratch[i].next.u;  // (cos dir, sin dir) of the final pose
    const Vec& v = w.scratch[i].next.v;
    if (m.sensor_count > 0) {
      double dist2[IWS_MAX_SENSORS];
      sensor_distances(w, ts, i, m, pos, u, v, dist2);
      read_proximity(w, m, rs, dist2);
    }
    read_navigation(w, m, rs, w.scratch[i].next);
  }
}

void set_view(iws_world& w, size_t i) {
  const Obb& body = w.scratch[i].next;
  BodyView& view = w.views[i];
  view.box = body.box;
  for (int k = 0; k < 4; ++k) body.edge(k, &view.ring[k], &view.ring[(k + 1) & 3]);
  view.centre = body.centre;
  view.radius = body.radius;
}

// --- messages ------------------------------------------------------------------------------

void deliver_messages(iws_world& w) {
  WorldState& st = w.state;
  const size_t n = st.robots.size();
  w.speakers.clear();
  for (size_t i = 0; i < n; ++i)
    if (st.robots[i].say_length > 0) w.speakers.push_back((int32_t)i);
  if (st.any_inbox)
    for (Inbox& in : st.inboxes) in.count = in.bytes = 0;
  st.any_inbox = false;
  if (w.speakers.empty()) return;
  st.counters.messages_sent += w.speakers.size();
  for (size_t r = 0; r < n; ++r) {
    const RobotState& to = st.robots[r];
    Inbox& in = st.inboxes[r];
    for (int32_t si : w.speakers) {
      const RobotState& from = st.robots[(size_t)si];
      const double dist = std::hypot(from.pub.x - to.pub.x, from.pub.y - to.pub.y);
      if (!(dist < w.def.message_range)) continue;
      if (in.bytes + from.say_length > IWS_MESSAGE_MAX_RECEIVE) {
        ++st.counters.messages_dropped;
        continue;
      }
      InboxEntry& e = in.entries[in.count++];
      e.from = from.pub.id;
      e.offset = (uint16_t)in.bytes;
      e.length = (uint16_t)from.say_length;
      std::memcpy(in.text + in.bytes, from.say, from.say_length);
      in.bytes += from.say_length;
      ++st.counters.messages_delivered;
      st.any_inbox = true;
    }
  }
  for (int32_t si : w.speakers) st.robots[(size_t)si].say_length = 0;
}

// The step's per-robot passes. Each reads the world as the previous pass left it and writes only
// robot i's slots (and its thread's scratch), so neither splitting robots over threads nor the
// order they are visited in changes anything. The passes that read only a robot's own slots take
// robots [b, e) in index order; those that look at its neighbours, the robots w.visits[b, e).
void pass_next(iws_world& w, size_t b, size_t e) {
  for (size_t i = b; i < e; ++i) {
    const RobotModel& d = w.models[i];
    RobotScratch& sc = w.scratch[i];
    iws_robot_state& s = w.state.robots[i].pub;
    // The last step's final body is this step's current one: the same Obb::at of the same pose.
    if (w.bodies_valid) sc.cur = sc.next;
    else sc.cur = body_at(s.x, s.y, s.dir, d.width, d.height, d.com, d.shape);
    next_pose(w, w.models[i], w.state.robots[i], sc);
    sc.next = body_at(sc.nx, sc.ny, sc.ndir, d.width, d.height, d.com, d.shape);
  }
}

// Every decision reads only the current and next bodies, never a committed pose: the result is
// the same whatever order robots were added in.
void pass_touch(iws_world& w, ThreadScratch& ts, size_t b, size_t e) {
  for (size_t j = b; j < e; ++j) {
    const size_t i = (size_t)w.visits[j];
    RobotScratch& sc = w.scratch[i];
    // Both kinds are looked for, so a referee knows what was hit. Before, a robot touching a wall
    // skipped the bodies' test; that case is rare, so asking both costs next to nothing.
    const bool wall = touches_limits(w.width, w.height, sc.next) ||
                      touches_walls(w.statics, sc.next, &ts.edge_seen, &ts.polygon_seen);
    sc.touch = (wall ? IWS_CONTACT_WALL : 0) | (touches_bodies(w, ts, (int)i, sc.next) ? IWS_CONTACT_BODY : 0);
  }
}

void pass_commit(iws_world& w, ThreadScratch& ts, size_t b, size_t e) {
  for (size_t i = b; i < e; ++i) {
    commit(w, ts, w.models[i], w.state.robots[i], w.scratch[i]);
    set_view(w, i);
  }
}

enum class Pass { kNext, kTouch, kCommit, kSense };

struct PassJob {
  iws_world* w;
  Pass pass;
};

void run_pass(void* ctx, size_t b, size_t e, int thread) {
  const PassJob& job = *static_cast<const PassJob*>(ctx);
  iws_world& w = *job.w;
  ThreadScratch& ts = w.per_thread[(size_t)thread];
  switch (job.pass) {
    case Pass::kNext: pass_next(w, b, e); break;
    case Pass::kTouch: pass_touch(w, ts, b, e); break;
    case Pass::kCommit: pass_commit(w, ts, b, e); break;
    case Pass::kSense: sense_range(w, ts, b, e); break;
  }
}

// Robots per thread below which a pass runs in the calling thread: waking the pool costs some
// tens of microseconds a pass, more than a few hundred robots' work (measured with iwsim bench
// --threads: liacc-1 fell from 940,000 to 5,000 steps/s on two threads, crowd-1000 gained nothing).
constexpr size_t kMinRobotsPerThread = 512;

// Runs a pass over every robot: on the world's threads, or in this one.
void for_robots(iws_world& w, Pass pass) {
  PassJob job{&w, pass};
  const size_t n = w.models.size();
  if (w.pool && n >= kMinRobotsPerThread * (size_t)w.pool->threads()) w.pool->run(n, run_pass, &job);
  else run_pass(&job, 0, n, 0);
}

// The counters the threads kept apart, into the world's (sums: the same for every split).
void gather_counters(iws_world& w) {
  for (ThreadScratch& ts : w.per_thread) {
    w.state.counters.blocked_moves += ts.blocked_moves;
    w.state.counters.real_contacts += ts.real_contacts;
    ts.blocked_moves = ts.real_contacts = 0;
  }
}

void sense_all(iws_world& w) { for_robots(w, Pass::kSense); }

// The passes' order: robots by the dynamic index's cell of where they stand, row by row, and by
// index within a cell (a counting sort, O(robots + cells)). Robots near each other gather the
// same neighbours, whose bodies are then still in the cache; in index order, when robots were
// added in no spatial order, every scan fetched its neighbours from memory (crowd-100k).
void order_visits(iws_world& w) {
  const size_t n = w.models.size();
  const GridShape& g = w.bodies.shape();
  int32_t* start = w.visit_cells.data();
  const size_t cells = w.visit_cells.size() - 1;
  auto cell_of = [&](size_t i) {
    const iws_robot_state& s = w.state.robots[i].pub;
    int ix0, iy0, ix1, iy1;
    g.range(Aabb{s.x, s.y, s.x, s.y}, &ix0, &iy0, &ix1, &iy1);
    return (size_t)iy0 * (size_t)g.nx + (size_t)ix0;
  };
  std::fill(start, start + cells + 1, 0);
  for (size_t i = 0; i < n; ++i) ++start[cell_of(i) + 1];
  for (size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  for (size_t i = 0; i < n; ++i) w.visits[(size_t)start[cell_of(i)]++] = (int32_t)i;
}

}  // namespace
}  // namespace iws

extern "C" void iws_world_step(iws_world* w) {
  using namespace iws;
  if (!w) return;
  w->placement.valid = false;  // bodies move: iws_world_pose_is_free indexes them again
  order_visits(*w);
  for_robots(*w, Pass::kNext);
  index_bodies(*w, w->models.size());
  for_robots(*w, Pass::kTouch);
  for_robots(*w, Pass::kCommit);
  gather_counters(*w);
  // Sensors see the committed bodies (scratch.next now holds each robot's final body).
  sense_all(*w);
  deliver_messages(*w);
  w->bodies_valid = true;
  ++w->state.steps;
  ++w->state.counters.steps;
}

extern "C" void iws_world_sense(iws_world* w) {
  using namespace iws;
  if (!w) return;
  const size_t n = w->models.size();
  for (size_t i = 0; i < n; ++i) {
    const RobotModel& d = w->models[i];
    RobotScratch& sc = w->scratch[i];
    const iws_robot_state& s = w->state.robots[i].pub;
    if (!w->bodies_valid) sc.next = body_at(s.x, s.y, s.dir, d.width, d.height, d.com, d.shape);
    sc.cur = sc.next;
  }
  index_bodies(*w, n);
  for (size_t i = 0; i < n; ++i) set_view(*w, i);
  // The noise comes from copies of the streams: the run that follows is the same however many
  // times the world was sensed before it (a server waiting for Start senses every cycle).
  std::vector<Rng>& saved = w->sense_rngs;
  saved.resize(n);
  for (size_t i = 0; i < n; ++i) saved[i] = w->state.robots[i].rng;
  order_visits(*w);
  sense_all(*w);
  for (size_t i = 0; i < n; ++i) w->state.robots[i].rng = saved[i];
  w->bodies_valid = true;
}
