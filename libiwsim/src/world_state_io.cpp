// SPDX-License-Identifier: MIT
// The state's hash and snapshots. One visitor walks every state field in a fixed order; the hash
// feeds the bytes to FNV-1a, the snapshot writes them, the restore reads them back. A field added
// to the state is added here once and is then hashed, saved and restored alike.
#include <cstring>
#include <vector>

#include "error.hpp"
#include "world_impl.hpp"

namespace iws {
namespace {

constexpr uint32_t kMagic = 0x53535749u;  // "IWSS"
constexpr uint32_t kFormat = 3;           // bump when the visited fields or the fingerprint change

template <class V>
void visit_robot(V& v, RobotState& r) {
  iws_robot_state& s = r.pub;
  v(s.id); v(s.x); v(s.y); v(s.dir); v(s.v); v(s.omega);
  v(s.motor_in[0]); v(s.motor_in[1]); v(s.motor_out[0]); v(s.motor_out[1]);
  v(s.collision); v(s.contact); v(s.collisions); v(s.path_length);
  v(s.encoder_ticks[0]); v(s.encoder_ticks[1]);
  v(s.compass); v(s.gps_x); v(s.gps_y); v(s.gps_dir);
  v(s.beacon_count);
  for (int b = 0; b < 8; ++b) { v(s.beacon_visible[b]); v(s.beacon_angle[b]); }
  v(s.ground);
  v(s.proximity_count);
  for (int k = 0; k < IWS_MAX_SENSORS; ++k) {
    iws_proximity_reading& p = s.proximity[k];
    int32_t status = (int32_t)p.status;
    v(p.id); v(status); v(p.value); v(p.distance);
    p.status = (iws_proximity_status)status;
  }
  for (uint64_t& x : r.rng.s) v(x);
  v(r.rng.spare); v(r.rng.has_spare);
  v(r.wheel_travel[0]); v(r.wheel_travel[1]);
  v(r.cmd_x); v(r.cmd_y); v(r.cmd_dir); v(r.has_cmd); v(r.held);
  v(r.say_length);
  v.bytes(r.say, sizeof r.say);
}

// Only the used part of an inbox: its size is fixed by `count` and `bytes`, read first.
template <class V>
void visit_inbox(V& v, Inbox& in) {
  v(in.count); v(in.bytes);
  if (in.count > IWS_MESSAGE_MAX_RECEIVE || in.bytes > IWS_MESSAGE_MAX_RECEIVE) {
    v.invalid();
    return;
  }
  v.bytes(in.text, in.bytes);
  for (uint32_t k = 0; k < in.count; ++k) {
    InboxEntry& e = in.entries[k];
    v(e.from); v(e.offset); v(e.length);
  }
}

template <class V>
void visit_world(V& v, WorldState& st) {
  v(st.steps);
  iws_world_counters& c = st.counters;
  v(c.steps); v(c.blocked_moves); v(c.real_contacts);
  v(c.messages_sent); v(c.messages_delivered); v(c.messages_dropped);
  for (RobotState& r : st.robots) visit_robot(v, r);
  for (Inbox& in : st.inboxes) visit_inbox(v, in);
}

struct Hasher {
  uint64_t h = 0xcbf29ce484222325ull;
  void bytes(const void* p, size_t n) {
    const unsigned char* b = (const unsigned char*)p;
    for (size_t i = 0; i < n; ++i) {
      h ^= b[i];
      h *= 0x100000001b3ull;
    }
  }
  template <class T> void operator()(T& x) { bytes(&x, sizeof x); }
  void invalid() {}
};

struct Writer {
  unsigned char* out;  // NULL: only count
  size_t cap, n = 0;
  void bytes(const void* p, size_t len) {
    if (out && n + len <= cap) std::memcpy(out + n, p, len);
    n += len;
  }
  template <class T> void operator()(T& x) { bytes(&x, sizeof x); }
  void invalid() {}
};

struct Reader {
  const unsigned char* in;
  size_t len, n = 0;
  bool ok = true;
  void bytes(void* p, size_t k) {
    if (!ok || n + k > len) {
      ok = false;
      return;
    }
    std::memcpy(p, in + n, k);
    n += k;
  }
  template <class T> void operator()(T& x) { bytes(&x, sizeof x); }
  void invalid() { ok = false; }
};

// What a snapshot must match: the format, and each robot's id and definition bytes.
template <class V>
void visit_header(V& v, uint32_t& magic, uint32_t& format, uint32_t& count,
                  std::vector<uint64_t>& fingerprints) {
  v(magic); v(format); v(count);
  for (uint64_t& f : fingerprints) v(f);
}

uint64_t fingerprint(const iws_robot_def& d) {
  Hasher h;
  // Field by field: the struct has padding whose bytes are unspecified.
  h.bytes(d.name, sizeof d.name);
  int32_t id = d.id, type = (int32_t)d.type, n = d.sensor_count;
  h(id); h(type); h(n);
  double body[] = {d.width, d.height, d.com, d.max_speed, d.acceleration_curve};
  h.bytes(body, sizeof body);
  if (d.shape != IWS_BODY_RECTANGLE) {  // only when set: older snapshots keep their fingerprints
    int32_t shape = (int32_t)d.shape;
    h(shape);
  }
  // The encoders and the navigation sensors shape what a step does with the state as much as the
  // body does: a snapshot restored into a robot with other noise figures would not go on as the
  // run it came from.
  double encoder[] = {d.encoder.wheel_radius, d.encoder.slip_sd};
  int32_t ticks = d.encoder.ticks_per_rev, sensors = (int32_t)d.nav.sensors,
          ground = (int32_t)d.nav.ground_rule;
  double nav[] = {d.nav.compass_noise, d.nav.gps_noise, d.nav.gps_dir_noise, d.nav.beacon_noise,
                  d.nav.beacon_aperture, d.nav.motor_noise};
  h.bytes(encoder, sizeof encoder);
  h.bytes(nav, sizeof nav);
  h(ticks); h(sensors); h(ground);
  for (int k = 0; k < d.sensor_count; ++k) {
    const iws_proximity_def& s = d.sensors[k];
    double geo[] = {s.x, s.y, s.angle, s.cone, s.model.min_range, s.model.max_range,
                    s.model.no_return, s.model.noise_sd, s.model.noise_rel, s.model.quantum,
                    s.model.dropout};
    int32_t ids[] = {s.id, (int32_t)s.model.kind, s.model.curve_points};
    h.bytes(geo, sizeof geo);
    h.bytes(ids, sizeof ids);
    if (s.geometry != IWS_GEOMETRY_CONE) {
      int32_t geometry = (int32_t)s.geometry;
      h(geometry);
    }
  }
  return h.h;
}

}  // namespace
}  // namespace iws

using namespace iws;

extern "C" {

uint64_t iws_world_hash(const iws_world* w) {
  if (!w) return 0;
  Hasher h;
  visit_world(h, const_cast<WorldState&>(w->state));  // the hasher only reads
  return h.h;
}

size_t iws_world_snapshot(const iws_world* w, void* buf, size_t cap) {
  if (!w) return 0;
  uint32_t magic = kMagic, format = kFormat, count = (uint32_t)w->models.size();
  std::vector<uint64_t> fps;
  for (const iws_robot_def& d : w->defs) fps.push_back(fingerprint(d));
  Writer counter{nullptr, 0};
  visit_header(counter, magic, format, count, fps);
  visit_world(counter, const_cast<WorldState&>(w->state));
  if (buf && cap >= counter.n) {
    Writer out{(unsigned char*)buf, cap};
    visit_header(out, magic, format, count, fps);
    visit_world(out, const_cast<WorldState&>(w->state));
  }
  return counter.n;
}

iws_status iws_world_restore(iws_world* w, const void* buf, size_t len, iws_error* err) {
  if (!w || !buf) return fail(err, IWS_ERR_ARGUMENT, "iws_world_restore: NULL argument");
  Reader r{(const unsigned char*)buf, len};
  uint32_t magic = 0, format = 0, count = 0;
  r(magic); r(format); r(count);
  if (!r.ok || magic != kMagic)
    return fail(err, IWS_ERR_STATE, "not an iwsim snapshot");
  if (format != kFormat)
    return fail(err, IWS_ERR_STATE, "snapshot format %u, this library reads %u", format, kFormat);
  if (count != w->models.size())
    return fail(err, IWS_ERR_STATE, "snapshot has %u robots, the world has %zu", count,
                w->models.size());
  for (const iws_robot_def& d : w->defs) {
    uint64_t f = 0;
    r(f);
    if (!r.ok || f != fingerprint(d))
      return fail(err, IWS_ERR_STATE, "robot %d differs from the snapshot's", d.id);
  }
  WorldState copy = w->state;  // restore into a copy: a bad image leaves the world unchanged
  visit_world(r, copy);
  if (!r.ok || r.n != len)
    return fail(err, IWS_ERR_STATE, "snapshot is %zu bytes, expected %zu", len, r.n);
  copy.any_inbox = false;
  for (size_t i = 0; i < copy.robots.size(); ++i) {
    const Inbox& in = copy.inboxes[i];
    bool entries_ok = true;
    for (uint32_t k = 0; k < in.count; ++k)
      entries_ok = entries_ok && in.entries[k].offset + in.entries[k].length <= in.bytes;
    if (copy.robots[i].pub.id != w->models[i].id || !entries_ok ||
        copy.robots[i].say_length > IWS_MESSAGE_MAX_SEND)
      return fail(err, IWS_ERR_STATE, "snapshot robot %zu is inconsistent", i);
    copy.any_inbox = copy.any_inbox || in.count > 0;
  }
  w->state = std::move(copy);
  w->bodies_valid = false;
  w->placement.valid = false;
  return IWS_OK;
}

}  // extern "C"
