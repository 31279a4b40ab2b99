// SPDX-License-Identifier: MIT
#include "world_link.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>

#include "iwsim_drive_t.h"
#include "iwsim_register_t.h"
#include "iwsim_registered_t.h"
#include "iwsim_world_report_t.h"
#include "wall_clock.hpp"

namespace iwb {
namespace {

// The robot id in "IWSIM/<id>/WHAT", or 0.
int channel_robot(const char* channel) {
  if (std::strncmp(channel, "IWSIM/", 6) != 0) return 0;
  return std::atoi(channel + 6);
}

bool ends_with(const char* s, const char* tail) {
  const size_t n = std::strlen(s), k = std::strlen(tail);
  return n >= k && std::strcmp(s + n - k, tail) == 0;
}

// Waits up to timeout_ms for LCM traffic and handles one message; false when none came.
bool handle_once(lcm_t* lcm, int timeout_ms) { return lcm_handle_timeout(lcm, timeout_ms) > 0; }

}  // namespace

// ---- the bridge's side ----

bool WorldClient::open(LcmOut* out, int robot, std::string* err) {
  out_ = out;
  robot_ = robot;
  // An identity, not a simulation input: the wall clock and the pid make a repeat unlikely.
  session_ = (int64_t)(((uint64_t)getpid() << 40) ^ (uint64_t)now_us());
  if (!out->lcm() || out->url().rfind("file://", 0) == 0) {
    *err = "--server needs --lcm URL, the world server's bus (udpm:// or memq://, not a file)";
    return false;
  }
  subs_[0] = out->subscribe(LcmOut::channel("WORLD", robot), on_world, this);
  subs_[1] = out->subscribe(LcmOut::channel("REGISTERED", robot), on_registered, this);
  return true;
}

void WorldClient::close() {
  for (lcm_subscription_t*& s : subs_)
    if (s) lcm_unsubscribe(out_->lcm(), s), s = nullptr;
}

int WorldClient::fd() const { return lcm_get_fileno(out_->lcm()); }

void WorldClient::on_world(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  WorldClient* c = static_cast<WorldClient*>(user);
  iwsim_world_report_t m;
  std::string why;
  if (!lcm_decode_checked(kWorldReportLayout, rbuf->data, rbuf->data_size, &m,
                          iwsim_world_report_t_decode, &why))
    return c->bad_.note("iwbridge", channel, why);
  c->out_->record(channel, m.utime, rbuf->data, rbuf->data_size);
  if (m.cycle > c->report_.cycle && m.count >= 0 && m.count <= IWP_MAX_CHANNELS) {
    WorldReport& r = c->report_;
    r.utime = m.utime, r.cycle = m.cycle, r.robot = m.robot;
    r.x = m.x, r.y = m.y, r.dir = m.dir;
    r.encoders[0] = m.encoders[0], r.encoders[1] = m.encoders[1];
    r.collision = m.collision != 0, r.collisions = (uint32_t)m.collisions;
    r.count = m.count;
    for (int k = 0; k < m.count; ++k)
      r.ch[k] = iwp_channel{(uint8_t)m.kind[k], (uint8_t)m.status[k], (uint16_t)m.value[k]};
    c->report_wall_us_ = now_us();
    c->fresh_ = true;
  }
  iwsim_world_report_t_decode_cleanup(&m);
}

void WorldClient::on_registered(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  WorldClient* c = static_cast<WorldClient*>(user);
  iwsim_registered_t m;
  std::string why;
  if (!lcm_decode_checked(kRegisteredLayout, rbuf->data, rbuf->data_size, &m,
                          iwsim_registered_t_decode, &why))
    return c->bad_.note("iwbridge", channel, why);
  c->out_->record(channel, m.utime, rbuf->data, rbuf->data_size);
  if (m.session != c->session_) {  // another bridge's answer
    iwsim_registered_t_decode_cleanup(&m);
    return;
  }
  c->registered_ = Registered{m.robot, m.session, m.ok != 0, m.reason ? m.reason : "", m.x, m.y, m.dir, m.cycle_ms};
  c->answered_ = true;
  iwsim_registered_t_decode_cleanup(&m);
}

bool WorldClient::join(const std::string& xml, int timeout_ms, Registered* r, std::string* err) {
  iwsim_register_t m{0, robot_, session_, const_cast<char*>(xml.c_str())};
  const std::vector<uint8_t> bytes = encode(m, iwsim_register_t_encoded_size, iwsim_register_t_encode);
  answered_ = false;
  const int64_t end = now_us() + (int64_t)timeout_ms * 1000;
  while (!answered_ && now_us() < end) {
    out_->emit(LcmOut::channel("REGISTER", robot_), 0, bytes);
    const int64_t resend = now_us() + 200000;
    while (!answered_ && now_us() < resend) handle_once(out_->lcm(), 50);
  }
  if (!answered_) {
    *err = "no world server answered the registration of robot " + std::to_string(robot_);
    return false;
  }
  *r = registered_;
  if (!r->ok) *err = "the world server refused robot " + std::to_string(robot_) + ": " + r->reason;
  return r->ok;
}

void WorldClient::drive(const Drive& d) {
  const int8_t kind = d.stop ? 2 : d.pose ? 1 : 0;
  iwsim_drive_t m{d.utime, robot_, session_, d.cycle, kind, d.left, d.right, d.x, d.y, d.dir};
  out_->emit(LcmOut::channel("DRIVE", robot_), d.utime, encode(m, iwsim_drive_t_encoded_size, iwsim_drive_t_encode));
}

bool WorldClient::poll(int timeout_ms) {
  fresh_ = false;
  if (handle_once(out_->lcm(), timeout_ms))
    while (handle_once(out_->lcm(), 0)) {}
  return fresh_;
}

bool WorldClient::exchange(const Drive& d, int resend_ms, int timeout_ms, const volatile sig_atomic_t* stop) {
  const int64_t end = now_us() + (int64_t)timeout_ms * 1000;
  while (!*stop && now_us() < end) {
    drive(d);
    const int64_t resend = now_us() + (int64_t)resend_ms * 1000;
    while (!*stop && now_us() < resend) {
      poll(10);
      if (report_.cycle > d.cycle) return true;
    }
  }
  return false;
}

// ---- the server's side ----

bool WorldHost::open(LcmOut* out, OnRegister on_register, OnDrive on_drive) {
  out_ = out;
  on_register_ = std::move(on_register);
  on_drive_ = std::move(on_drive);
  // A file:// log being written has nothing to receive (and no file descriptor).
  if (out->lcm() && out->url().rfind("file://", 0) != 0)
    sub_ = out->subscribe("IWSIM/[0-9]+/(REGISTER|DRIVE)", on_message, this);
  return true;
}

void WorldHost::close() {
  if (sub_) lcm_unsubscribe(out_->lcm(), sub_);
  sub_ = nullptr;
}

int WorldHost::fd() const { return sub_ ? lcm_get_fileno(out_->lcm()) : -1; }

void WorldHost::handle(int max_messages) {
  for (int n = 0; sub_ && n < max_messages && handle_once(out_->lcm(), 0); ++n) {}
}

void WorldHost::on_message(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  WorldHost* h = static_cast<WorldHost*>(user);
  const int robot = channel_robot(channel);
  if (ends_with(channel, "/REGISTER")) {
    iwsim_register_t m;
    std::string why;
    if (!lcm_decode_checked(kRegisterLayout, rbuf->data, rbuf->data_size, &m,
                            iwsim_register_t_decode, &why))
      return h->bad_.note("iwsimd", channel, why);
    if (m.robot == robot && m.xml) h->on_register_(robot, m.session, m.xml);
    iwsim_register_t_decode_cleanup(&m);
  } else {
    iwsim_drive_t m;
    std::string why;
    if (!lcm_decode_checked(kDriveLayout, rbuf->data, rbuf->data_size, &m, iwsim_drive_t_decode,
                            &why))
      return h->bad_.note("iwsimd", channel, why);
    if (m.robot == robot)
      h->on_drive_(Drive{m.utime, m.cycle, m.robot, m.session, m.kind == 1, m.kind == 2, m.left, m.right, m.x, m.y, m.dir});
    iwsim_drive_t_decode_cleanup(&m);
  }
}

void WorldHost::report(const WorldReport& r) {
  int8_t kind[IWP_MAX_CHANNELS + 1], status[IWP_MAX_CHANNELS + 1];
  int32_t value[IWP_MAX_CHANNELS + 1];
  for (int k = 0; k < r.count; ++k) kind[k] = (int8_t)r.ch[k].kind, status[k] = (int8_t)r.ch[k].status, value[k] = r.ch[k].value;
  iwsim_world_report_t m{r.utime, r.robot, r.cycle, r.x, r.y, r.dir, {r.encoders[0], r.encoders[1]},
                         (int8_t)r.collision, (int32_t)r.collisions, r.count, kind, status, value};
  out_->emit(LcmOut::channel("WORLD", r.robot), r.utime,
             encode(m, iwsim_world_report_t_encoded_size, iwsim_world_report_t_encode));
}

void WorldHost::registered(const Registered& r, int64_t utime) {
  iwsim_registered_t m{utime, r.robot, r.session, (int8_t)r.ok, const_cast<char*>(r.reason.c_str()), r.x, r.y, r.dir, r.cycle_ms};
  out_->emit(LcmOut::channel("REGISTERED", r.robot), utime,
             encode(m, iwsim_registered_t_encoded_size, iwsim_registered_t_encode));
}

}  // namespace iwb
