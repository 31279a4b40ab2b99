// SPDX-License-Identifier: MIT
// iwbridge: the chair's RS-232 boards emulated on a pty (bridge/PROTOCOL.md).
//
// Augmented (--boards TTY): motor commands go to the real boards; their encoders give the chair's
// odometry pose, which places it (a Real robot) in the virtual world; the control software gets,
// per channel, the conservative merge of the real and virtual readings (merge.h).
// Real (--boards TTY): a passthrough between the control software and the boards, captured, with
// the odometry pose on LCM. The world file then only gives the chair's configuration. Both run in
// lockstep (one MOTORS frame, one exchange with the boards) or in real time (the boards' report
// sets pace the cycles).
//
//   iwbridge --mode virtual --world SCENARIO --pty LINK [--lockstep] [--robot ID] [--seed N]
//            [--no-noise] [--watchdog-ms 250] [--exit-on-hangup] [--lcm URL] [--capture FILE]
//            [--json]
//
// --server CHAIR.xml (virtual or augmented): the world is the world server's (iwsimd --lcm), joined
// over LCM (world_link.hpp) instead of a scenario in this process; its reports pace real time.
//
// Virtual mode, real time (the default): the world steps every dt of wall time and a report set
// (PROXIMITY, ENCODERS, INPUTS, STATUS) goes out after each step; motor commands take effect at
// the next step (the latest one wins). Safety: no motor command for --watchdog-ms zeroes the
// motors and raises IWP_FAULT_WATCHDOG until commands come again; a hang-up of the pty zeroes
// them too (the bridge then waits for the control software to come back, or exits with
// --exit-on-hangup); SIGINT and SIGTERM zero them and exit.
//
// Virtual mode, --lockstep: every MOTORS frame from the control software is one control cycle: the
// command goes to the robot, the world steps once, and a report set goes back. The boards' clock
// is simulation time, so a hardware-in-the-loop run is as reproducible as an in-process one. When
// the control software hangs up the motors are zeroed and the run is summarised.
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "iwhal/scenario.h"
#include "iwproto/protocol.h"
#include "boards.hpp"
#include "iwproto/merge.h"
#include "iwproto/world_report.h"
#include "lcm_out.hpp"
#include "pty.hpp"
#include "replay.hpp"
#include "serial_port.hpp"
#include "registry.h"
#include "wall_clock.hpp"
#include "world_link.hpp"

namespace {

using iwb::now_us;

volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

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
  // The world: in-process (a scenario), or the world server over LCM (--server).
  iwh_scenario* sc = nullptr;
  iwh_sim* sim = nullptr;
  iws_world* world = nullptr;
  bool server = false;
  iwb::WorldClient wc;
  int64_t server_timeout_us = 2000000;  // lockstep: no report for this long makes the world stale
  Readings rd;
  int robot = 1;
  iwb::Pty pty;
  iwp_decoder dec;
  uint16_t seq = 0;
  bool connected = false, hung_up = false;
  bool lockstep = false;
  uint64_t cycles = 0, frames_in = 0;
  int64_t last_command_us = 0;  // real time: when the last motor command came
  int64_t watchdog_us = 250000;
  uint16_t faults = 0;
  double cmd[2] = {0, 0};       // real time: the latest command, fractions of full power
  iwb::LcmOut out;              // LCM messages and the capture
  // Augmented mode: the real boards, the chair's odometry, and this cycle's readings.
  bool augmented = false;  // augmented or real mode: there are real boards
  bool real_only = false;  // real mode: passthrough, no merge, no world step
  std::string boards_path;
  iwb::Boards boards;
  bool boards_ok = false;
  iwb::Odometry odo;
  iwp_channel real_ch[IWP_MAX_CHANNELS];
  int real_n = 0;
  std::vector<uint8_t> in_frame;  // bytes from the pty since the last delimiter (for the capture)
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

  // Bytes from the control software: captured frame by frame as they came (garbage included),
  // then decoded.
  void receive(const uint8_t* data, size_t n) {
    if (out.active())
      for (size_t i = 0; i < n; ++i) {
        in_frame.push_back(data[i]);
        if (data[i] == 0) {
          out.frame(sim_us(), "pty", 0, in_frame.data(), in_frame.size());
          in_frame.clear();
        }
      }
    iwp_decoder_feed(&dec, data, n, on_msg, this);
  }

  bool send(iwp_msg* m) {
    uint8_t frame[IWP_MAX_FRAME];
    m->sequence = seq++;
    const size_t n = iwp_encode(m, frame, sizeof frame);
    out.frame(sim_us(), "pty", 1, frame, n);
    for (size_t at = 0; at < n;) {
      const ssize_t w = write(pty.master, frame + at, n - at);
      if (w < 0 && (errno == EINTR || errno == EAGAIN)) {
        struct pollfd p = {pty.master, POLLOUT, 0};
        poll(&p, 1, 100);
        continue;
      }
      if (w <= 0) return false;
      at += (size_t)w;
    }
    return true;
  }

  bool report_due() const {
    if (lockstep || report_period_us < 0) return true;
    if (report_period_us == 0) return commanded;
    return sim_us() - last_set_us >= report_period_us;
  }

  void maybe_report() {
    if (connected && report_due()) report_set();
  }

  void report_set() {
    last_set_us = sim_us();
    commanded = false;
    // Real mode passes the boards' clock through; otherwise the world's (in lockstep augmented
    // mode the two step together).
    const uint32_t t = real_only ? boards.reports().status.u.status.time_us : (uint32_t)rd.t_us;
    iwp_msg m;
    std::memset(&m, 0, sizeof m);
    m.type = IWP_PROXIMITY;
    m.u.proximity.time_us = t;
    if (real_only) {
      m.u.proximity.count = (uint8_t)real_n;  // passthrough
      std::memcpy(m.u.proximity.ch, real_ch, sizeof real_ch[0] * (size_t)real_n);
    } else if (augmented) {
      // Per channel, the conservative merge of the real and the virtual reading. Both are this
      // cycle's (lockstep); the real ones are unusable while the boards are silent.
      m.u.proximity.count = (uint8_t)real_n;
      for (int k = 0; k < real_n; ++k) {
        const bool virt = k < rd.n && !rd.stale;  // stale virtual data: real only
        const iwp_channel none{real_ch[k].kind, IWP_PROX_INVALID, 0};
        m.u.proximity.ch[k] = iwp_merge(real_ch[k], boards_ok, virt ? rd.ch[k] : none, virt);
      }
      out.proximity_as(sim_us(), "PROXIMITY_REAL", real_ch, real_n);
      out.proximity_as(sim_us(), "PROXIMITY_VIRTUAL", rd.ch, rd.stale ? 0 : rd.n);
    } else {
      m.u.proximity.count = (uint8_t)rd.n;
      for (int k = 0; k < rd.n; ++k)  // a silent server vouches for nothing
        m.u.proximity.ch[k] = rd.stale ? iwp_channel{rd.ch[k].kind, IWP_PROX_INVALID, 0} : rd.ch[k];
    }
    if (report_mask & IWP_REPORT_PROXIMITY) send(&m);
    out.proximity(sim_us(), m.u.proximity.ch, m.u.proximity.count);
    std::memset(&m, 0, sizeof m);
    m.type = IWP_ENCODERS;
    m.u.encoders.time_us = t;
    if (augmented) {
      m.u.encoders.left = boards.reports().encoders.u.encoders.left;
      m.u.encoders.right = boards.reports().encoders.u.encoders.right;
    } else {
      m.u.encoders.left = rd.enc[0];
      m.u.encoders.right = rd.enc[1];
    }
    if (report_mask & IWP_REPORT_ENCODERS) send(&m);
    std::memset(&m, 0, sizeof m);
    m.type = IWP_INPUTS;
    m.u.inputs.time_us = t;
    // Augmented: the real bumper, or a touch of a virtual body.
    m.u.inputs.bumper = (uint8_t)(rd.collision || (augmented && boards.reports().inputs.u.inputs.bumper));
    m.u.inputs.joy_x = (int16_t)std::lround(rd.jx * 10000.0f);
    m.u.inputs.joy_y = (int16_t)std::lround(rd.jy * 10000.0f);
    if (report_mask & IWP_REPORT_INPUTS) send(&m);
    std::memset(&m, 0, sizeof m);
    m.type = IWP_STATUS;
    m.u.status.time_us = t;
    m.u.status.flags = (uint16_t)((faults & IWP_FAULT_WATCHDOG ? 0 : IWP_STATUS_MOTORS_ENABLED) |
                                  (lockstep ? IWP_STATUS_LOCKSTEP : 0) |
                                  (rd.stale && !real_only ? IWP_STATUS_VIRTUAL_STALE : 0));
    m.u.status.faults = faults;
    // The pose goes out before STATUS ends the set: a control software that stops after its
    // last cycle and hangs up must not race the last pose. With --server the server publishes it.
    if (!server) {
      iws_robot_state o = *iws_world_robot_state(world, robot);
      if (augmented) o.x = odo.x, o.y = odo.y, o.dir = odo.dir;  // the chair's pose is its odometry
      out.pose(sim_us(), o);
    }
    send(&m);  // STATUS ends a report set
    out.status(sim_us(), real_only ? "real" : (augmented ? "augmented" : "virtual"),
               m.u.status.flags, faults, (int64_t)cycles);
  }

  // Fractions of full power (n / 10000.0 from the wire) to the world's powers; the simulated HAL
  // backend computes the same expression, so both give one trajectory.
  // With the server, the command goes with the next drive (stopping goes at once).
  void set_motors(double left, double right) {
    if (!server) {
      iws_world_set_motors(world, robot, left * IWS_MOTOR_MAX_POWER, right * IWS_MOTOR_MAX_POWER);
    } else if (left == 0 && right == 0 && !augmented && wc.has_report()) {
      iwb::Drive d = wc.answer();
      d.stop = true;
      wc.drive(d);
    }
  }

  // The in-process world's readings for the chair, after a step.
  void refresh_local() {
    const iws_robot_state* s = iws_world_robot_state(world, robot);
    rd.t_us = (int64_t)iwh_sim_time_us(sim);
    rd.n = iwp_world_channels(world, robot, rd.ch, IWP_MAX_CHANNELS);
    rd.enc[0] = (int32_t)s->encoder_ticks[0], rd.enc[1] = (int32_t)s->encoder_ticks[1];
    rd.collision = s->collision != 0;
    iwh_scenario_joystick(sc, robot, iwh_sim_time_us(sim), &rd.jx, &rd.jy);
  }

  // The server's latest report as the chair's readings.
  void take_report() {
    const iwb::WorldReport& r = wc.report();
    rd.t_us = r.utime;
    rd.n = r.count;
    std::memcpy(rd.ch, r.ch, sizeof rd.ch[0] * (size_t)r.count);
    rd.enc[0] = r.encoders[0], rd.enc[1] = r.encoders[1];
    rd.collision = r.collision;
    if (rd.stale) std::fprintf(stderr, "iwbridge: the world server answers again\n");
    rd.stale = false;
  }

  void server_silent() {
    if (!rd.stale) std::fprintf(stderr, "iwbridge: the world server is silent: virtual data stale\n");
    rd.stale = true;
  }

  // Lockstep with the server: this cycle's drive (motors, or augmented the odometry pose), then
  // the report of the step it caused; without one in time the virtual data go stale.
  void server_cycle(double left, double right) {
    iwb::Drive d = wc.answer();
    d.pose = augmented;
    d.left = left, d.right = right;
    d.x = odo.x, d.y = odo.y, d.dir = odo.dir;
    if (wc.exchange(d, 200, (int)(server_timeout_us / 1000), &g_stop)) take_report();
    else server_silent();
  }

  void handle(const iwp_msg& m) {
    ++frames_in;
    if (m.type == IWP_HELLO) {
      iwp_msg hello;
      std::memset(&hello, 0, sizeof hello);
      hello.type = IWP_HELLO;
      hello.u.hello.version_major = IWP_VERSION;
      hello.u.hello.board_id = (uint16_t)robot;
      send(&hello);
      connected = true;
      last_command_us = now_us();  // the watchdog counts from the greeting
      if (augmented) take_real();
      report_set();  // the readings before the first cycle
    } else if (m.type == IWP_REPORT_CONFIG) {
      report_mask = m.u.report_config.mask;
      report_period_us = (int64_t)m.u.report_config.period_ms * 1000;
    } else if (m.type == IWP_MOTORS) {
      commanded = true;
      out.motors(sim_us(), m.u.motors.left / 10000.0, m.u.motors.right / 10000.0, m.u.motors.enable);
    }
    if (m.type == IWP_MOTORS && !m.u.motors.enable) {
      cmd[0] = cmd[1] = 0;
      set_motors(0, 0);  // motors off at once; not a control cycle
    } else if (m.type == IWP_MOTORS && !lockstep) {
      cmd[0] = m.u.motors.left / 10000.0;  // taken at the next step (virtual) or forwarded now
      cmd[1] = m.u.motors.right / 10000.0;
      last_command_us = now_us();
      if (augmented && boards_ok && !(faults & IWP_FAULT_WATCHDOG))
        boards.send_motors(m.u.motors.left, m.u.motors.right, 1);
    } else if (m.type == IWP_MOTORS && augmented) {
      augmented_cycle(m.u.motors.left, m.u.motors.right);
    } else if (m.type == IWP_MOTORS && server) {
      server_cycle(m.u.motors.left / 10000.0, m.u.motors.right / 10000.0);
      ++cycles;
      maybe_report();
    } else if (m.type == IWP_MOTORS) {
      set_motors(m.u.motors.left / 10000.0, m.u.motors.right / 10000.0);
      step();
    }
  }

  // Silent boards: a fault, and the link closed (a reconnection is tried later).
  void lose_boards() {
    std::fprintf(stderr, "iwbridge: the real boards stopped answering: fault\n");
    boards.close();
    boards_ok = false;
  }

  // While the boards are silent their readings are unusable (the merge then takes the virtual).
  void invalidate_real() {
    for (int k = 0; k < real_n; ++k) real_ch[k].status = IWP_PROX_INVALID, real_ch[k].value = 0;
  }

  // The watchdog: true while the control software is silent (or not there). Raising the fault
  // zeroes the latest command; the caller stops the motors (world or boards).
  bool watchdog(int64_t now) {
    const bool silent = !connected || now - last_command_us > watchdog_us;
    if (silent && connected && !(faults & IWP_FAULT_WATCHDOG)) {
      std::fprintf(stderr, "iwbridge: watchdog: no motor command for %lld ms: motors off\n",
                   (long long)(watchdog_us / 1000));
      faults |= IWP_FAULT_WATCHDOG;
      cmd[0] = cmd[1] = 0;
    }
    if (!silent) faults &= (uint16_t)~IWP_FAULT_WATCHDOG;
    return silent;
  }

  // Real time: the control software hung up: motors off (world and boards), then wait for it to
  // come back with a fresh decoder.
  void hang_up() {
    std::fprintf(stderr, "iwbridge: the control software hung up: motors off\n");
    cmd[0] = cmd[1] = 0;
    set_motors(0, 0);
    if (boards_ok) boards.send_motors(0, 0, 1);
    connected = hung_up = false;
    iwp_decoder_init(&dec);
  }

  // Bytes from the control software, if any; a hang-up is noted (before it came: wait).
  void read_pty() {
    uint8_t buf[1024];
    const ssize_t n = read(pty.master, buf, sizeof buf);
    if (n > 0) {
      receive(buf, (size_t)n);
    } else if (n < 0 && errno == EIO) {  // no one has the slave open
      if (connected) hung_up = true;
      else usleep(10000);
    } else if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
      hung_up = connected;
    }
  }

  // The real boards' latest readings, and the chair's odometry pose from their encoders.
  void take_real() {
    const iwp_msg& p = boards.reports().proximity;
    real_n = p.u.proximity.count;
    std::memcpy(real_ch, p.u.proximity.ch, sizeof real_ch[0] * (size_t)real_n);
    odo.update(boards.reports().encoders.u.encoders.left, boards.reports().encoders.u.encoders.right);
  }

  // Augmented, lockstep: the command goes to the real boards; their encoders place the chair in
  // the virtual world (a Real robot); the world's readings for that pose are merged with the real
  // ones. Silent boards: a fault, the real readings unusable, a reconnection tried every cycle.
  void augmented_cycle(int16_t left, int16_t right) {
    if (!boards_ok) {
      std::string err;
      boards_ok = boards.open(boards_path, capture_hook(), &err);
      if (boards_ok) std::fprintf(stderr, "iwbridge: the real boards are back\n");
    }
    if (boards_ok && !boards.exchange(left, right, 1, 5000)) lose_boards();
    if (boards_ok) {
      faults &= (uint16_t)~IWP_FAULT_BOARDS_SILENT;
      take_real();
    } else {
      faults |= IWP_FAULT_BOARDS_SILENT;
      invalidate_real();
    }
    boards_cycle();
  }

  // A cycle with real boards: the chair placed in the virtual world by its odometry, the world
  // stepped, its readings for that pose taken (all skipped in real mode), the reports sent.
  // With the server in real time the pose goes out and the latest report is taken (the virtual
  // readings are then a cycle behind the pose; stale after 5 cycles without a report).
  void boards_cycle() {
    if (server && lockstep) {
      server_cycle(0, 0);
    } else if (server) {
      iwb::Drive d = wc.answer();
      d.pose = true;
      d.x = odo.x, d.y = odo.y, d.dir = odo.dir;
      wc.drive(d);
      if (wc.poll(0) || now_us() - wc.report_wall_us() <= 5 * period_us) take_report();
      else server_silent();
    } else if (!real_only) {
      iws_world_set_pose(world, robot, odo.x, odo.y, odo.dir);
      iwh_scenario_script(sc, sim, iwh_sim_time_us(sim));
      iwh_sim_run(sim, 1);
      refresh_local();
    }
    ++cycles;
    maybe_report();
  }

  // Real time, augmented or real: the boards' report sets pace the cycles. Each one is merged
  // and sent on, and the current command goes back to the boards (a controller keeps commanding:
  // the boards have a watchdog of their own).
  void realtime_boards_set() {
    take_real();
    faults &= (uint16_t)~IWP_FAULT_BOARDS_SILENT;
    boards_cycle();
    const bool quiet = faults & IWP_FAULT_WATCHDOG;
    boards.send_motors(quiet ? 0 : (int16_t)std::lround(cmd[0] * 10000),
                       quiet ? 0 : (int16_t)std::lround(cmd[1] * 10000), 1);
  }

  // Real time, augmented or real: the watchdog (commands to the boards zeroed), and silent boards
  // (a fault, the real readings unusable, report sets of the bridge's own, a reconnection tried
  // every second).
  void realtime_checks(int64_t now, int64_t* last_boards, int64_t* next_own_set,
                       int64_t* next_reconnect) {
    const bool was_quiet = faults & IWP_FAULT_WATCHDOG;
    if (watchdog(now) && connected && !was_quiet && boards_ok) boards.send_motors(0, 0, 1);
    if (boards_ok && now - *last_boards > 5 * period_us) lose_boards();
    if (!boards_ok) {
      faults |= IWP_FAULT_BOARDS_SILENT;
      if (now >= *next_reconnect) {
        std::string err;
        boards_ok = boards.open(boards_path, capture_hook(), &err, 200);
        *next_reconnect = now + 1000000;
        if (boards_ok) {
          std::fprintf(stderr, "iwbridge: the real boards are back\n");
          *last_boards = now_us();
          return;
        }
      }
      if (now >= *next_own_set) {  // keep the control software informed, at the cycle's pace
        invalidate_real();
        maybe_report();
        *next_own_set = now + period_us;
      }
    }
  }

  std::function<void(int, const uint8_t*, size_t)> capture_hook() {
    return [this](int dir, const uint8_t* d, size_t n) { out.frame(sim_us(), "boards", dir, d, n); };
  }

  // One step of the world (and of any in-process firmware such as doors), then the reports.
  void step() {
    iwh_scenario_script(sc, sim, iwh_sim_time_us(sim));
    iwh_sim_run(sim, 1);
    refresh_local();
    ++cycles;
    maybe_report();
  }

  // Real time: a tick every dt. The watchdog acts here: a silent control software stops the chair.
  void tick(int64_t now) {
    if (watchdog(now)) set_motors(0, 0);
    else set_motors(cmd[0], cmd[1]);
    step();
  }

  // Real time with the server, which paces the cycles: each report is a cycle; the drive that
  // answers it carries the latest command (zero while the watchdog holds).
  void server_tick(int64_t now) {
    take_report();
    const bool quiet = watchdog(now);
    iwb::Drive d = wc.answer();
    d.left = quiet ? 0 : cmd[0], d.right = quiet ? 0 : cmd[1];
    wc.drive(d);
    ++cycles;
    maybe_report();
  }

  static void on_msg(void* user, const iwp_msg* m) { static_cast<Bridge*>(user)->handle(*m); }
};

int usage() {
  std::fprintf(stderr,
               "usage: iwbridge --mode virtual --world SCENARIO --pty LINK [--lockstep] [--robot ID] "
               "[--seed N] [--no-noise] [--watchdog-ms 250] [--exit-on-hangup] [--lcm URL]\n"
               "       [--capture FILE.lcmlog] [--json]\n"
               "       iwbridge --mode virtual|augmented --server CHAIR.xml --lcm URL --pty LINK ... "
               "[--server-timeout-ms 2000]\n"
               "       iwbridge --mode augmented|real --boards TTY [--baud 115200] ... [--lockstep]\n"
               "       iwbridge replay CAPTURE.lcmlog [--robot ID]\n");
  return 2;
}

}  // namespace

// The chair's odometry starts at its start pose, with its wheels' geometry.
void start_odometry(Bridge& b, const iws_robot_def& d, double x, double y, double dir) {
  b.odo.x = x, b.odo.y = y, b.odo.dir = dir;
  b.odo.per_tick = 2 * iwb::kPi * d.encoder.wheel_radius / d.encoder.ticks_per_rev;
  b.odo.track = d.height;
}

bool check_augmented_type(const Bridge& b, const iws_robot_def& d, const std::string& path) {
  if (b.real_only || !b.augmented || d.type == IWS_ROBOT_REAL) return true;
  std::fprintf(stderr, "iwbridge: %s: in augmented mode robot %d must be Type=\"Real\" (its pose "
                       "comes from the real chair's odometry)\n", path.c_str(), b.robot);
  return false;
}

// The in-process world: a scenario (its firmware, doors, runs in the bridge). 0, or an exit code.
int load_world(Bridge& b, const std::string& path, iwh_run_options opts) {
  iws_error err;
  b.sc = iwh_scenario_load(path.c_str(), &err);
  if (!b.sc) {
    std::fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  opts.external_robot = b.robot;
  b.sim = iwh_scenario_start(b.sc, iwfw_table, iwfw_table_size, &opts, &err);
  if (!b.sim) {
    std::fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  b.world = iwh_sim_world_mutable(b.sim);
  if (!iws_world_robot_state(b.world, b.robot)) {
    std::fprintf(stderr, "iwbridge: %s has no robot %d\n", path.c_str(), b.robot);
    return 2;
  }
  b.period_us = std::llround(iws_world_get_def(b.world)->dt * 1e6);
  const iws_robot_def* d = iws_world_robot_def(b.world, b.robot);
  if (!check_augmented_type(b, *d, path)) return 2;
  start_odometry(b, *d, d->x, d->y, d->dir);  // the world file's robot is the chair
  b.refresh_local();
  return 0;
}

// The world server over LCM: the chair (a <Robot> registration file) joins it as robot --robot,
// and its first report is waited for. 0, or an exit code.
int join_server(Bridge& b, const std::string& chair_path) {
  iws_robot_def d;
  iws_error err;
  if (iws_robot_def_load(chair_path.c_str(), &d, nullptr, &err) != IWS_OK) {
    std::fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  if (!check_augmented_type(b, d, chair_path)) return 2;
  if (b.real_only) {
    std::fprintf(stderr, "iwbridge: --mode real has no virtual world: no --server\n");
    return 2;
  }
  FILE* f = std::fopen(chair_path.c_str(), "rb");
  std::string xml;
  char buf[4096];
  for (size_t n; f && (n = std::fread(buf, 1, sizeof buf, f)) > 0;) xml.append(buf, n);
  if (f) std::fclose(f);
  std::string msg;
  iwb::Registered reg;
  if (!b.wc.open(&b.out, b.robot, &msg) || !b.wc.join(xml, 10000, &reg, &msg)) {
    std::fprintf(stderr, "iwbridge: %s\n", msg.c_str());
    return msg.find("refused") != std::string::npos ? 2 : 1;
  }
  b.period_us = (int64_t)reg.cycle_ms * 1000;
  start_odometry(b, d, reg.x, reg.y, reg.dir);  // where the server placed it
  for (int64_t end = now_us() + 10000000; !b.wc.has_report() && now_us() < end && !g_stop;) b.wc.poll(50);
  if (!b.wc.has_report()) {
    std::fprintf(stderr, "iwbridge: the world server registered robot %d but sends no reports\n", b.robot);
    return 1;
  }
  b.take_report();
  std::fprintf(stderr, "iwbridge: robot %d joined the world server at (%.2f, %.2f), cycle %d ms\n",
               b.robot, reg.x, reg.y, reg.cycle_ms);
  return 0;
}

// The benchmark's baseline: a raw echo on a pty, with the same poll loop and nothing else.
int echo_main(const std::string& link) {
  iwb::Pty pty;
  std::string err;
  if (!iwb::pty_open(&pty, link, &err)) {
    std::fprintf(stderr, "iwbridge: %s\n", err.c_str());
    return 1;
  }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  bool connected = false;
  while (!g_stop) {
    struct pollfd p = {pty.master, POLLIN, 0};
    if (poll(&p, 1, 100) <= 0) continue;
    uint8_t buf[1024];
    const ssize_t n = read(pty.master, buf, sizeof buf);
    if (n > 0) {
      connected = true;
      for (ssize_t at = 0; at < n;) {
        const ssize_t w = write(pty.master, buf + at, (size_t)(n - at));
        if (w > 0) at += w;
        else if (errno != EAGAIN && errno != EINTR) break;
      }
    } else if (n < 0 && errno == EIO) {
      if (connected) break;
      usleep(10000);
    }
  }
  iwb::pty_close(&pty);
  return 0;
}

int main(int argc, char** argv) {
  if (argc == 5 && !std::strcmp(argv[1], "--mode") && !std::strcmp(argv[2], "echo") &&
      !std::strcmp(argv[3], "--pty"))
    return echo_main(argv[4]);
  if (argc >= 3 && !std::strcmp(argv[1], "replay"))
    return iwb::replay_main(argv[2], argc >= 5 && !std::strcmp(argv[3], "--robot") ? std::atoi(argv[4]) : 1);
  std::string mode, world_path, link;
  bool lockstep = false, json = false, exit_on_hangup = false;
  std::string lcm_url, capture, boards_path, chair_path;
  long watchdog_ms = 250, server_timeout_ms = 2000, baud = 115200;
  iwh_run_options opts{0, 0, -1, 0, 0};
  int robot = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--mode" && i + 1 < argc) mode = value();
    else if (a == "--world" && i + 1 < argc) world_path = value();
    else if (a == "--pty" && i + 1 < argc) link = value();
    else if (a == "--robot" && i + 1 < argc) robot = std::atoi(value());
    else if (a == "--seed" && i + 1 < argc) opts.override_seed = 1, opts.seed = std::strtoull(value(), nullptr, 10);
    else if (a == "--no-noise") opts.noise = 0;
    else if (a == "--lockstep") lockstep = true;
    else if (a == "--exit-on-hangup") exit_on_hangup = true;
    else if (a == "--lcm" && i + 1 < argc) lcm_url = value();
    else if (a == "--capture" && i + 1 < argc) capture = value();
    else if (a == "--boards" && i + 1 < argc) boards_path = value();
    else if (a == "--watchdog-ms" && i + 1 < argc) watchdog_ms = std::atol(value());
    else if (a == "--server" && i + 1 < argc) chair_path = value();
    else if (a == "--server-timeout-ms" && i + 1 < argc) server_timeout_ms = std::atol(value());
    else if (a == "--baud" && i + 1 < argc) baud = std::atol(value());
    else if (a == "--json") json = true;
    else return usage();
  }
  if (mode != "virtual" && mode != "augmented" && mode != "real") return usage();
  if (mode != "virtual" && boards_path.empty()) {
    std::fprintf(stderr, "iwbridge: --mode %s needs --boards TTY\n", mode.c_str());
    return 2;
  }
  if (world_path.empty() == chair_path.empty() || link.empty()) return usage();
  if (watchdog_ms <= 0 || server_timeout_ms <= 0) return usage();
  if (!iwb::is_standard_baud(baud)) {
    std::fprintf(stderr, "iwbridge: --baud %ld is not a standard rate (9600, 19200, 38400, 57600, "
                         "115200, ...)\n", baud);
    return 2;
  }
  Bridge b;
  b.robot = robot;
  b.lockstep = lockstep;
  b.watchdog_us = watchdog_ms * 1000;
  b.server = !chair_path.empty();
  b.server_timeout_us = server_timeout_ms * 1000;
  b.augmented = mode != "virtual";
  b.real_only = mode == "real";
  b.boards_path = boards_path;
  b.boards.baud = baud;
  std::string perr;
  if (!b.out.open(lcm_url, capture, robot, &perr)) {
    std::fprintf(stderr, "iwbridge: %s\n", perr.c_str());
    return 1;
  }
  const int status = b.server ? join_server(b, chair_path) : load_world(b, world_path, opts);
  if (status) return status;
  if (b.augmented) {
    b.boards_ok = b.boards.open(boards_path, b.capture_hook(), &perr);
    if (!b.boards_ok) {
      std::fprintf(stderr, "iwbridge: %s\n", perr.c_str());
      return 1;
    }
  }
  if (!iwb::pty_open(&b.pty, link, &perr)) {
    std::fprintf(stderr, "iwbridge: %s\n", perr.c_str());
    return 1;
  }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  std::fprintf(stderr, "iwbridge: %s boards of robot %d on %s (%s), %s\n", mode.c_str(), robot,
               link.c_str(), b.pty.slave_name.c_str(), lockstep ? "lockstep" : "real time");
  iwp_decoder_init(&b.dec);
  const int64_t period_us = b.period_us;
  int64_t next_tick = now_us() + period_us;
  int64_t last_boards = now_us(), next_own_set = 0, next_reconnect = 0;
  if (b.augmented && !lockstep) b.boards.send_motors(0, 0, 1);  // start the boards' cycle
  while (!g_stop && !(b.hung_up && (lockstep || exit_on_hangup))) {
    if (b.augmented && !lockstep) {  // real time with real boards
      if (b.hung_up) b.hang_up();
      struct pollfd p[2] = {{b.pty.master, POLLIN, 0}, {b.boards_ok ? b.boards.fd() : -1, POLLIN, 0}};
      poll(p, 2, 20);
      if (p[0].revents & (POLLIN | POLLHUP)) b.read_pty();
      if (b.boards_ok && (p[1].revents & (POLLIN | POLLHUP | POLLERR))) {
        if (!b.boards.read_available()) b.lose_boards();
        while (b.boards_ok && b.boards.take_set()) {
          b.realtime_boards_set();
          last_boards = now_us();
        }
      }
      b.realtime_checks(now_us(), &last_boards, &next_own_set, &next_reconnect);
      continue;
    }
    if (b.server && !lockstep) {  // virtual, real time: the server's reports pace the cycles
      if (b.hung_up) b.hang_up();
      struct pollfd p[2] = {{b.pty.master, POLLIN, 0}, {b.wc.fd(), POLLIN, 0}};
      poll(p, 2, 20);
      if (p[0].revents & (POLLIN | POLLHUP)) b.read_pty();
      const int64_t now = now_us();
      if ((p[1].revents & POLLIN) && b.wc.poll(0)) {
        b.server_tick(now);
      } else if (now - b.wc.report_wall_us() > 5 * period_us && now >= next_own_set) {
        b.server_silent();  // keep the control software informed, at the cycle's pace
        b.watchdog(now);
        b.maybe_report();
        next_own_set = now + period_us;
      }
      continue;
    }
    if (b.hung_up) b.hang_up();  // real time: wait for the control software to come back
    int timeout_ms = 100;
    if (!lockstep) {
      const int64_t now = now_us();
      if (now >= next_tick) {
        b.tick(now);
        next_tick += period_us;
        if (next_tick < now) next_tick = now + period_us;  // fell behind: do not burst
        continue;
      }
      timeout_ms = (int)((next_tick - now + 999) / 1000);
    }
    struct pollfd p = {b.pty.master, POLLIN, 0};
    const int r = poll(&p, 1, timeout_ms);
    if (r < 0 && errno != EINTR) break;
    if (r <= 0) continue;
    b.read_pty();
  }
  b.set_motors(0, 0);  // safety: hang-up and signals stop the chair
  if (b.augmented) b.boards.close();  // its last word: motors off
  iwb::pty_close(&b.pty);
  b.wc.close();
  b.out.close();  // the capture ends with a whole record
  // The chair's final state: the in-process world's (with its hash), or the server's last report
  // (the server prints the world's hash).
  const iws_robot_state* s = b.server ? nullptr : iws_world_robot_state(b.world, robot);
  const unsigned collisions = s ? s->collisions : b.wc.report().collisions;
  const double x = s ? s->x : b.wc.report().x, y = s ? s->y : b.wc.report().y;
  char hash[24] = "null";
  if (!b.server) std::snprintf(hash, sizeof hash, "\"%016llx\"", (unsigned long long)iws_world_hash(b.world));
  const iwp_counters& c = b.dec.counters;
  if (json)
    std::printf("{\"cycles\":%llu,\"frames\":%llu,\"garbage_bytes\":%llu,\"crc_errors\":%llu,"
                "\"collisions\":%u,\"x\":%.17g,\"y\":%.17g,\"hash\":%s}\n",
                (unsigned long long)b.cycles, (unsigned long long)c.frames,
                (unsigned long long)c.garbage_bytes, (unsigned long long)c.crc_errors,
                collisions, x, y, hash);
  else
    std::printf("iwbridge: %llu cycles, %llu frames in (%llu garbage bytes, %llu CRC errors); "
                "robot %d collisions %u final (%.2f, %.2f); hash %s\n",
                (unsigned long long)b.cycles, (unsigned long long)c.frames,
                (unsigned long long)c.garbage_bytes, (unsigned long long)c.crc_errors, robot,
                collisions, x, y, hash);
  if (b.sim) iwh_sim_destroy(b.sim);
  if (b.sc) iwh_scenario_destroy(b.sc);
  return 0;
}
