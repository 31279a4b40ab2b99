// SPDX-License-Identifier: MIT
// The LCM link between a robot that lives outside the world server (iwbridge --server) and the
// server (iwsimd --lcm). Channels, per robot N:
//   IWSIM/N/REGISTER    register_t      bridge -> server, repeated until answered
//   IWSIM/N/REGISTERED  registered_t    server -> bridge
//   IWSIM/N/DRIVE       drive_t         bridge -> server: motors (Simulated) or pose (Real)
//   IWSIM/N/WORLD       world_report_t  server -> bridge, every cycle
// Lockstep: a drive names the cycle of the report it answers, and the server steps once every
// robot agent has answered that cycle. A drive for an older cycle (a resend: a report was lost)
// gets the current report again and changes nothing, so a lost datagram costs a resend, never the
// run's reproducibility.
#pragma once
#include <signal.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "iwproto/protocol.h"
#include "lcm_checked.hpp"
#include "lcm_out.hpp"

namespace iwb {

// A robot's readings for one cycle of the server, as its boards would report them.
struct WorldReport {
  int64_t utime = 0;  // simulation time, us
  int64_t cycle = -1;  // steps the world has taken
  int robot = 0;
  double x = 0, y = 0, dir = 0;  // the robot's pose: m, m, rad (world frame)
  int32_t encoders[2] = {0, 0};
  bool collision = false;
  uint32_t collisions = 0;
  int count = 0;
  iwp_channel ch[IWP_MAX_CHANNELS] = {};
};

struct Drive {
  int64_t utime = 0;   // of the report it answers
  int64_t cycle = -1;  // the report it answers; -1 before the first
  int robot = 0;
  int64_t session = 0;
  bool pose = false;   // false: motors (fractions of full power); true: the pose (m, m, rad)
  bool stop = false;   // motors off at once; not an answer (a firmware's last word)
  double left = 0, right = 0, x = 0, y = 0, dir = 0;
};

struct Registered {
  int robot = 0;
  int64_t session = 0;
  bool ok = false;
  std::string reason;  // why it was refused
  double x = 0, y = 0, dir = 0;  // where the server placed it
  int cycle_ms = 0;
};

// The bridge's side.
class WorldClient {
 public:
  // Subscribes on out's LCM (which must have a URL); out also captures what comes in.
  bool open(LcmOut* out, int robot, std::string* err);
  void close();
  // Registers (xml: a <Robot> registration), repeating every 200 ms until the server answers or
  // timeout_ms pass. False with *err: refused (the server's reason) or no answer.
  bool join(const std::string& xml, int timeout_ms, Registered* r, std::string* err);
  void drive(const Drive& d);
  // A drive answering the latest report (its time and cycle set; the rest for the caller).
  Drive answer() const {
    Drive d;
    d.utime = report_.utime, d.cycle = report_.cycle, d.robot = robot_;
    return d;
  }
  // Handles what has come in, waiting up to timeout_ms; true when a newer report came.
  bool poll(int timeout_ms);
  // Lockstep: sends d and waits for a report of a later cycle than d.cycle, resending d every
  // resend_ms; false after timeout_ms (or when *stop is set).
  bool exchange(const Drive& d, int resend_ms, int timeout_ms, const volatile sig_atomic_t* stop);
  int fd() const;
  bool has_report() const { return report_.cycle >= 0; }
  const WorldReport& report() const { return report_; }
  int64_t report_wall_us() const { return report_wall_us_; }  // when it came (wall clock)
  uint64_t bad_messages() const { return bad_.count; }  // malformed, dropped (lcm_checked.hpp)

 private:
  static void on_world(const lcm_recv_buf_t* rbuf, const char* channel, void* user);
  static void on_registered(const lcm_recv_buf_t* rbuf, const char* channel, void* user);
  LcmOut* out_ = nullptr;
  int robot_ = 0;
  int64_t session_ = 0;  // this process's identity towards the server
  lcm_subscription_t* subs_[2] = {nullptr, nullptr};
  WorldReport report_;
  int64_t report_wall_us_ = 0;
  bool fresh_ = false;
  bool answered_ = false;
  Registered registered_;
  BadMessages bad_;
};

// The server's side: registrations and drives come in, reports and answers go out.
class WorldHost {
 public:
  using OnRegister = std::function<void(int robot, int64_t session, const std::string& xml)>;
  using OnDrive = std::function<void(const Drive&)>;
  bool open(LcmOut* out, OnRegister on_register, OnDrive on_drive);
  void close();
  int fd() const;  // -1 without LCM
  void handle(int max_messages);  // what has come in, without waiting
  void report(const WorldReport& r);
  void registered(const Registered& r, int64_t utime);
  uint64_t bad_messages() const { return bad_.count; }  // malformed, dropped (lcm_checked.hpp)

 private:
  static void on_message(const lcm_recv_buf_t* rbuf, const char* channel, void* user);
  LcmOut* out_ = nullptr;
  lcm_subscription_t* sub_ = nullptr;
  OnRegister on_register_;
  OnDrive on_drive_;
  BadMessages bad_;
};

}  // namespace iwb
