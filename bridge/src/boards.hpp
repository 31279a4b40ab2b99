// SPDX-License-Identifier: MIT
// The link from the bridge to the chair's real boards (or to a chair emulator playing them): a
// tty, the boards' protocol, one report set per exchange.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "frame_cutter.hpp"
#include "iwproto/protocol.h"
#include "tx_queue.hpp"

namespace iwb {

constexpr double kPi = 3.14159265358979323846;

struct ReportSet {
  iwp_msg proximity, encoders, inputs, status;  // the last of each in the set
};

class Boards {
 public:
  // Opens the tty (raw 8N1 at `baud`, serial_port.hpp) and greets the boards; reads their first
  // report set. On_frame sees every frame in (0) and out (1), for the capture.
  bool open(const std::string& path, std::function<void(int, const uint8_t*, size_t)> on_frame,
            std::string* err, int timeout_ms = 5000);
  long baud = 115200;
  void close();
  // Sends a motor command and waits (up to timeout_ms) for the next report set.
  bool exchange(int16_t left, int16_t right, int enable, int timeout_ms);
  // Real time: send a command without waiting (a command the tty has not taken yet gives way to
  // the newer one); read what has arrived (false: the boards are gone); take_set() is true once
  // per complete report set. Writes never block: frames wait in a bounded queue (tx_queue.hpp).
  bool send_motors(int16_t left, int16_t right, int enable);
  // Writes what the tty takes now of the queued frames; pending() says whether any wait.
  bool flush() { return tx_.flush(fd_); }
  bool pending() const { return !tx_.empty(); }
  const TxQueue& tx() const { return tx_; }
  bool read_available();
  bool take_set() {
    const bool done = set_done_;
    set_done_ = false;
    return done;
  }
  int fd() const { return fd_; }
  const ReportSet& reports() const { return reports_; }
  const iwp_counters& counters() const { return dec_.counters; }

 private:
  bool send(iwp_msg* m);
  bool wait_set(int timeout_ms);
  void consume(const uint8_t* buf, size_t n);
  static void on_msg(void* user, const iwp_msg* m);
  int fd_ = -1;
  iwp_decoder dec_;
  uint16_t seq_ = 0;
  bool set_done_ = false, hello_ = false;
  ReportSet reports_{};
  std::function<void(int, const uint8_t*, size_t)> on_frame_;
  FrameCutter cutter_;
  TxQueue tx_;
};

// Dead reckoning from encoder ticks (midpoint heading), as the chair's control software does.
struct Odometry {
  double x = 0, y = 0, dir = 0;  // m, m, rad
  double per_tick = 0, track = 0;
  int32_t last[2] = {0, 0};
  bool started = false;
  void update(int32_t left, int32_t right);
};

}  // namespace iwb
