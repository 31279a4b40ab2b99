// SPDX-License-Identifier: MIT
// What the bridge and the world server tell the rest of the system: LCM messages on a URL (optional), and a capture
// in LCM's own event-log format (optional), holding every serial frame that crossed a port and
// every message the bridge published, stamped with simulation time. lcm-logplayer and lcm-spy
// read the capture; so does `python -c "import lcm; lcm.EventLog(path)"`.
//
// Channels (per robot N): IWSIM/N/POSE (pose_t), IWSIM/N/MOTORS (motor_cmd_t),
// IWSIM/N/PROXIMITY (proximity_t), IWSIM/N/STATUS (status_t), IWSIM/N/FRAME (frame_t, captures).
#pragma once
#include <lcm/lcm.h>
#include <lcm/eventlog.h>

#include <cstdint>
#include <string>
#include <vector>

#include "iwproto/protocol.h"
#include "iwsim/iwsim.h"

namespace iwb {

class LcmOut {
 public:
  // False with *err set when the URL or the capture file cannot be opened. `robot` names the
  // channels of everything but poses (a pose carries its robot: a world server publishes all).
  bool open(const std::string& url, const std::string& capture, int robot, std::string* err);
  void close();
  bool active() const { return lcm_ || log_; }
  // The capture stops growing at `bytes` (0: no limit): later records are dropped and counted, so
  // a controller flooding the pty cannot fill the disk. The capture stays whole and readable.
  void set_capture_limit(uint64_t bytes) { capture_limit_ = bytes; }
  uint64_t capture_dropped() const { return capture_dropped_; }

  void pose(int64_t utime, const iws_robot_state& s);
  void motors(int64_t utime, double left, double right, int enable);
  void proximity(int64_t utime, const iwp_channel* ch, int n) { proximity_as(utime, "PROXIMITY", ch, n); }
  // Augmented mode logs its sources too: PROXIMITY_REAL and PROXIMITY_VIRTUAL.
  void proximity_as(int64_t utime, const char* what, const iwp_channel* ch, int n);
  void status(int64_t utime, const char* mode, int flags, int faults, int64_t cycles);
  // A frame (with its delimiter) that came in (direction 0) or went out (1) of `port`.
  void frame(int64_t utime, const char* port, int direction, const uint8_t* data, size_t n);

  // Publishes encoded bytes on a channel (and captures them).
  void emit(const std::string& channel, int64_t utime, const std::vector<uint8_t>& data);
  // Captures a message that came in over LCM (it is not published again).
  void record(const std::string& channel, int64_t utime, const void* data, size_t n);
  // Subscribes `handler` to a channel pattern (a regular expression) with no per-subscription
  // queue limit. LCM's udpm receive thread drops a message when 30 already wait for their
  // subscription (the default capacity), so a burst from 30+ bridges, or a late handle, would lose
  // messages without a word. Memory stays bounded by LCM's own receive ring buffer.
  lcm_subscription_t* subscribe(const std::string& pattern, lcm_msg_handler_t handler, void* user);
  lcm_t* lcm() const { return lcm_; }  // null without a URL; owned here
  const std::string& url() const { return url_; }
  static std::string channel(const char* what, int robot);

 private:
  void write_event(const std::string& channel, int64_t utime, const void* data, size_t n);
  lcm_t* lcm_ = nullptr;
  std::string url_;
  lcm_eventlog_t* log_ = nullptr;
  int robot_ = 0;
  int64_t event_ = 0;
  uint64_t capture_limit_ = 0, captured_ = 0, capture_dropped_ = 0;
};

// Encodes a generated type into bytes (the same for publishing and for the capture).
template <class T>
std::vector<uint8_t> encode(const T& m, int (*size)(const T*), int (*enc)(void*, int, int, const T*)) {
  std::vector<uint8_t> bytes((size_t)size(&m));
  enc(bytes.data(), 0, (int)bytes.size(), &m);
  return bytes;
}

}  // namespace iwb
