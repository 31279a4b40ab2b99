// SPDX-License-Identifier: MIT
#include "lcm_out.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <cstring>

#include "iwsim_frame_t.h"
#include "iwsim_motor_cmd_t.h"
#include "iwsim_pose_t.h"
#include "iwsim_proximity_t.h"
#include "iwsim_status_t.h"

namespace iwb {

namespace {

// A capture may replace only an empty file or an earlier capture (an LCM event log, which starts
// with its sync word): never a world file named by mistake, nor anything that is not a file.
bool may_replace(const std::string& path, std::string* err) {
  struct stat st;
  if (lstat(path.c_str(), &st) != 0) return true;  // nothing there
  if (!S_ISREG(st.st_mode)) {
    *err = path + ": exists and is not a regular file: refusing to write a capture over it";
    return false;
  }
  if (st.st_size == 0) return true;
  unsigned char head[4] = {0, 0, 0, 0};
  std::FILE* f = std::fopen(path.c_str(), "rb");
  const bool read = f && std::fread(head, 1, 4, f) == 4;
  if (f) std::fclose(f);
  if (read && head[0] == 0xED && head[1] == 0xA1 && head[2] == 0xDA && head[3] == 0x01) return true;
  *err = path + ": exists and is not an LCM capture: refusing to overwrite it";
  return false;
}

}  // namespace

bool LcmOut::open(const std::string& url, const std::string& capture, int robot, std::string* err) {
  robot_ = robot;
  url_ = url;
  if (!url.empty() && !(lcm_ = lcm_create(url.c_str()))) {
    *err = "cannot open LCM " + url;
    return false;
  }
  if (!capture.empty() && !may_replace(capture, err)) return false;
  if (!capture.empty() && !(log_ = lcm_eventlog_create(capture.c_str(), "w"))) {
    *err = capture + ": cannot write the capture";
    return false;
  }
  return true;
}

void LcmOut::close() {
  if (log_) lcm_eventlog_destroy(log_);  // flushes: a capture ends with a whole record
  if (lcm_) lcm_destroy(lcm_);
  log_ = nullptr;
  lcm_ = nullptr;
}

std::string LcmOut::channel(const char* what, int robot) {
  return "IWSIM/" + std::to_string(robot) + "/" + what;
}

void LcmOut::emit(const std::string& ch, int64_t utime, const std::vector<uint8_t>& data) {
  if (lcm_) lcm_publish(lcm_, ch.c_str(), data.data(), (unsigned)data.size());
  write_event(ch, utime, data.data(), data.size());
}

lcm_subscription_t* LcmOut::subscribe(const std::string& pattern, lcm_msg_handler_t handler, void* user) {
  lcm_subscription_t* s = lcm_ ? lcm_subscribe(lcm_, pattern.c_str(), handler, user) : nullptr;
  if (s) lcm_subscription_set_queue_capacity(s, 0);
  return s;
}

void LcmOut::record(const std::string& ch, int64_t utime, const void* data, size_t n) {
  write_event(ch, utime, data, n);
}

void LcmOut::write_event(const std::string& ch, int64_t utime, const void* data, size_t n) {
  if (!log_) return;
  const uint64_t bytes = 28 + ch.size() + n;  // the record's header, channel and data
  if (capture_limit_ > 0 && captured_ + bytes > capture_limit_) {
    if (capture_dropped_++ == 0)
      std::fprintf(stderr, "iwbridge: the capture reached its limit of %llu bytes: later records "
                           "are dropped (counted)\n", (unsigned long long)capture_limit_);
    return;
  }
  captured_ += bytes;
  lcm_eventlog_event_t ev;
  std::memset(&ev, 0, sizeof ev);
  ev.eventnum = event_++;
  ev.timestamp = utime;
  ev.channellen = (int32_t)ch.size();
  ev.channel = const_cast<char*>(ch.c_str());
  ev.datalen = (int32_t)n;
  ev.data = const_cast<void*>(data);
  lcm_eventlog_write_event(log_, &ev);
}

void LcmOut::pose(int64_t utime, const iws_robot_state& s) {
  if (!active()) return;
  iwsim_pose_t m{utime, s.id, s.x, s.y, s.dir, s.v, s.omega, (int8_t)s.collision,
                 (int32_t)s.collisions};
  emit(channel("POSE", s.id), utime, encode(m, iwsim_pose_t_encoded_size, iwsim_pose_t_encode));
}

void LcmOut::motors(int64_t utime, double left, double right, int enable) {
  if (!active()) return;
  iwsim_motor_cmd_t m{utime, robot_, left, right, (int8_t)enable};
  emit(channel("MOTORS", robot_), utime, encode(m, iwsim_motor_cmd_t_encoded_size, iwsim_motor_cmd_t_encode));
}

void LcmOut::proximity_as(int64_t utime, const char* what, const iwp_channel* ch, int n) {
  if (!active()) return;
  std::vector<int8_t> kind((size_t)n + 1), status((size_t)n + 1);
  std::vector<int32_t> value((size_t)n + 1);
  for (int k = 0; k < n; ++k) kind[(size_t)k] = (int8_t)ch[k].kind, status[(size_t)k] = (int8_t)ch[k].status, value[(size_t)k] = ch[k].value;
  iwsim_proximity_t m{utime, robot_, n, kind.data(), status.data(), value.data()};
  emit(channel(what, robot_), utime, encode(m, iwsim_proximity_t_encoded_size, iwsim_proximity_t_encode));
}

void LcmOut::status(int64_t utime, const char* mode, int flags, int faults, int64_t cycles) {
  if (!active()) return;
  iwsim_status_t m{utime, robot_, const_cast<char*>(mode), flags, faults, cycles};
  emit(channel("STATUS", robot_), utime, encode(m, iwsim_status_t_encoded_size, iwsim_status_t_encode));
}

void LcmOut::frame(int64_t utime, const char* port, int direction, const uint8_t* data, size_t n) {
  if (!active()) return;
  iwsim_frame_t m{utime, robot_, const_cast<char*>(port), (int8_t)direction, (int32_t)n,
                  const_cast<uint8_t*>(data)};
  emit(channel("FRAME", robot_), utime, encode(m, iwsim_frame_t_encoded_size, iwsim_frame_t_encode));
}

}  // namespace iwb
