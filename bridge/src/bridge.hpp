// SPDX-License-Identifier: MIT
// iwbridge's state: the chair's boards on a pty, the virtual world (in-process or the world
// server's), and in augmented and real modes the real boards. The members are defined by topic in
// bridge_pty.cpp, bridge_world.cpp and bridge_boards.cpp; iwbridge.cpp sets a Bridge up and runs it.
#pragma once
#include <poll.h>
#include <signal.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "boards.hpp"
#include "frame_cutter.hpp"
#include "iwhal/scenario.h"
#include "iwhal/sim_control.h"
#include "iwproto/world_report.h"
#include "iwproto/protocol.h"
#include "lcm_out.hpp"
#include "pty.hpp"
#include "tx_queue.hpp"
#include "world_link.hpp"

namespace iwb {

extern volatile sig_atomic_t g_stop;  // set by SIGINT and SIGTERM

// The chair's virtual readings of the latest cycle, from the in-process world or the server.
struct Readings {
  int64_t t_us = 0;  // simulation time
  iwp_channel ch[IWP_MAX_CHANNELS] = {};
  int n = 0;
  int32_t enc[2] = {0, 0};
  bool collision = false;
  float jx = 0, jy = 0;  // the scenario's joystick (in-process only)
  bool stale = false;    // the world server has not answered: no usable virtual reading
};

struct Bridge {
  Bridge() = default;
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;
  ~Bridge() {  // every way out of main, the early ones included
    if (sim) iwh_sim_destroy(sim);
    if (sc) iws_scenario_destroy(sc);
  }
  // The world: in-process (a scenario), or the world server over LCM (--server). Owned.
  iws_scenario* sc = nullptr;
  iwh_sim* sim = nullptr;
  iws_world* world = nullptr;
  bool server = false;
  WorldClient wc;
  int64_t server_timeout_us = 2000000;  // lockstep: no report for this long makes the world stale
  Readings rd;
  int robot = 1;
  Pty pty;
  iwp_decoder dec;
  iwp_counters totals{};  // the decoder's counters of the connections before this one
  // Every connection's counters: the summary's.
  iwp_counters counters() const {
    iwp_counters c = totals;
    iwp_counters_add(&c, &dec.counters);
    return c;
  }
  uint16_t seq = 0;
  bool connected = false, hung_up = false;
  bool lockstep = false;
  uint64_t cycles = 0, frames_in = 0;
  int64_t last_command_us = 0;  // real time: when the last motor command came
  int64_t watchdog_us = 250000;
  uint16_t faults = 0;
  uint64_t watchdog_trips = 0, hangups = 0;  // for the summary
  double cmd[2] = {0, 0};       // real time: the latest command, fractions of full power
  LcmOut out;              // LCM messages and the capture
  // Augmented mode: the real boards, the chair's odometry, and this cycle's readings.
  bool augmented = false;  // augmented or real mode: there are real boards
  bool real_only = false;  // real mode: passthrough, no merge, no world step
  std::string boards_path;
  Boards boards;
  bool boards_ok = false;
  Odometry odo;
  iwp_channel real_ch[IWP_MAX_CHANNELS];
  int real_n = 0;
  FrameCutter cutter;  // bytes from the pty cut into frames (for the capture)
  // Frames to the control software: written without ever blocking; a controller that does not read
  // loses report sets (coalesced or dropped, counted), never the cycle or the watchdog.
  TxQueue tx;
  // Declared faults of the link to the control software (the scenario's and --fault): frames
  // lost, corrupted, or the boards silent, drawn from a stream of the scenario's seed.
  std::vector<iws_fault> link_faults;
  // The scenario's faults of this chair's sensors and wheels, applied to its readings and
  // commands as the simulated HAL applies them (one implementation: iwproto/world_report.h).
  std::vector<iws_fault> board_fault_list;
  iwp_board_faults board_faults{};
  void update_board_faults();  // sets what is due at the current simulation time
  iws_rng fault_rng{};
  uint64_t frames_lost = 0, frames_corrupted = 0, frames_silenced = 0;  // for the summary
  // What the faults do to a frame about to go out: false when it is not sent at all.
  bool apply_link_faults(uint8_t* frame, size_t n);
  // REPORT_CONFIG from the control software: what a report set holds (STATUS always ends one) and,
  // in real time, how often one goes out (-1: every cycle; 0: only after a cycle with a command).
  // Lockstep answers every command with a set whatever the period.
  uint8_t report_mask = IWP_REPORT_PROXIMITY | IWP_REPORT_ENCODERS | IWP_REPORT_INPUTS | IWP_REPORT_STATUS;
  int64_t report_period_us = -1;
  int64_t last_set_us = 0;  // simulation time of the last set
  bool commanded = false;   // a MOTORS frame since the last set

  // The capture's clock: simulation time, or in real mode (no world steps) the cycles' count.
  int64_t sim_us() const { return real_only ? (int64_t)cycles * period_us : rd.t_us; }
  int64_t period_us = 100000;

  static void on_msg(void* user, const iwp_msg* m) { static_cast<Bridge*>(user)->handle(*m); }

  // --- the control software (bridge_pty.cpp) ---
  // Bytes from the control software: captured frame by frame as they came (garbage included),
  // then decoded.
  void receive(const uint8_t* data, size_t n);
  // The bytes since the last delimiter go to the capture (a hang-up, the end of the run).
  void finish_received();
  // Queues a frame for the control software (`report`: part of a report set, which a newer set
  // replaces while it waits) and writes what the pty takes now.
  bool send(iwp_msg* m, bool report = false);
  // Writes what the pty takes now of the queued frames.
  void flush_pty();
  short pty_events() const { return (short)(POLLIN | (tx.empty() ? 0 : POLLOUT)); }
  bool report_due() const;
  // A report set when one is due; with no control software connected, the pose and the status
  // still go to LCM and the capture (no hole while a controller is away).
  void maybe_report();
  uint16_t status_flags() const;
  void publish_pose();   // the chair's pose on LCM (the world's, or augmented the odometry)
  void publish_state();  // the pose and the status, without a report set
  void report_set();
  void handle(const iwp_msg& m);
  // The watchdog: true while the control software is silent (or not there). Raising the fault
  // zeroes the latest command; the caller stops the motors (world or boards).
  bool watchdog(int64_t now);
  // Real time: the control software hung up: motors off (world and boards), then wait for it to
  // come back with a fresh decoder.
  void hang_up();
  // Bytes from the control software, if any; a hang-up is noted (before it came: wait).
  void read_pty();

  // --- the virtual world (bridge_world.cpp) ---
  // Fractions of full power (n / 10000.0 from the wire) to the world's powers; the simulated HAL
  // backend computes the same expression, so both give one trajectory.
  // With the server, the command goes with the next drive (stopping goes at once).
  void set_motors(double left, double right);
  // The in-process world's readings for the chair, after a step.
  void refresh_local();
  // The server's latest report as the chair's readings.
  void take_report();
  void server_silent();
  // Lockstep with the server: this cycle's drive (motors, or augmented the odometry pose), then
  // the report of the step it caused; without one in time the virtual data go stale.
  void server_cycle(double left, double right);
  // One step of the world (and of any in-process firmware such as doors), then the reports.
  void step();
  // Real time: a tick every dt. The watchdog acts here: a silent control software stops the chair.
  void tick(int64_t now);
  // Real time with the server, which paces the cycles: each report is a cycle; the drive that
  // answers it carries the latest command (zero while the watchdog holds).
  void server_tick(int64_t now);

  // --- the real boards (bridge_boards.cpp) ---
  // Silent boards: a fault, and the link closed (a reconnection is tried later).
  void lose_boards();
  // While the boards are silent their readings are unusable (the merge then takes the virtual).
  void invalidate_real();
  // The real boards' latest readings, and the chair's odometry pose from their encoders.
  void take_real();
  // Augmented, lockstep: the command goes to the real boards; their encoders place the chair in
  // the virtual world (a Real robot); the world's readings for that pose are merged with the real
  // ones. Silent boards: a fault, the real readings unusable, a reconnection tried every cycle.
  void augmented_cycle(int16_t left, int16_t right);
  // A cycle with real boards: the chair placed in the virtual world by its odometry, the world
  // stepped, its readings for that pose taken (all skipped in real mode), the reports sent.
  // With the server in real time the pose goes out and the latest report is taken (the virtual
  // readings are then a cycle behind the pose; stale after 5 cycles without a report).
  void boards_cycle();
  // Real time, augmented or real: the boards' report sets pace the cycles. Each one is merged
  // and sent on, and the current command goes back to the boards (a controller keeps commanding:
  // the boards have a watchdog of their own).
  void realtime_boards_set();
  // Real time, augmented or real: the watchdog (commands to the boards zeroed), and silent boards
  // (a fault, the real readings unusable, report sets of the bridge's own, a reconnection tried
  // every second).
  void realtime_checks(int64_t now, int64_t* last_boards, int64_t* next_own_set,
                       int64_t* next_reconnect);
  std::function<void(int, const uint8_t*, size_t)> capture_hook();
};

}  // namespace iwb
