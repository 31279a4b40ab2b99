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
#include "registry.h"
#include "wall_clock.hpp"

namespace {

using iwb::now_us;

volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

struct Bridge {
  iwh_scenario* sc = nullptr;
  iwh_sim* sim = nullptr;
  iws_world* world = nullptr;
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
  iwp_channel real_ch[IWP_MAX_CHANNELS], virt_ch[IWP_MAX_CHANNELS];
  int real_n = 0, virt_n = 0;
  std::vector<uint8_t> in_frame;  // bytes from the pty since the last delimiter (for the capture)

  // The capture's clock: simulation time, or in real mode (no world steps) the cycles' count.
  int64_t sim_us() const {
    return real_only ? (int64_t)cycles * period_us : (int64_t)iwh_sim_time_us(sim);
  }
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

  void report_set() {
    const iws_robot_state* s = iws_world_robot_state(world, robot);
    // Real mode passes the boards' clock through; otherwise the world's (in lockstep augmented
    // mode the two step together).
    const uint32_t t = real_only ? boards.reports().status.u.status.time_us
                                 : (uint32_t)iwh_sim_time_us(sim);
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
        const iwp_channel none{real_ch[k].kind, IWP_PROX_INVALID, 0};
        m.u.proximity.ch[k] = iwp_merge(real_ch[k], boards_ok, k < virt_n ? virt_ch[k] : none, k < virt_n);
      }
      out.proximity_as(sim_us(), "PROXIMITY_REAL", real_ch, real_n);
      out.proximity_as(sim_us(), "PROXIMITY_VIRTUAL", virt_ch, virt_n);
    } else {
      m.u.proximity.count = (uint8_t)iwp_world_channels(world, robot, m.u.proximity.ch, IWP_MAX_CHANNELS);
    }
    send(&m);
    out.proximity(sim_us(), m.u.proximity.ch, m.u.proximity.count);
    std::memset(&m, 0, sizeof m);
    m.type = IWP_ENCODERS;
    m.u.encoders.time_us = t;
    if (augmented) {
      m.u.encoders.left = boards.reports().encoders.u.encoders.left;
      m.u.encoders.right = boards.reports().encoders.u.encoders.right;
    } else {
      m.u.encoders.left = (int32_t)s->encoder_ticks[0];
      m.u.encoders.right = (int32_t)s->encoder_ticks[1];
    }
    send(&m);
    float jx, jy;
    iwh_scenario_joystick(sc, robot, iwh_sim_time_us(sim), &jx, &jy);
    std::memset(&m, 0, sizeof m);
    m.type = IWP_INPUTS;
    m.u.inputs.time_us = t;
    // Augmented: the real bumper, or a touch of a virtual body.
    m.u.inputs.bumper = (uint8_t)(s->collision || (augmented && boards.reports().inputs.u.inputs.bumper));
    m.u.inputs.joy_x = (int16_t)std::lround(jx * 10000.0f);
    m.u.inputs.joy_y = (int16_t)std::lround(jy * 10000.0f);
    send(&m);
    std::memset(&m, 0, sizeof m);
    m.type = IWP_STATUS;
    m.u.status.time_us = t;
    m.u.status.flags = (uint16_t)((faults & IWP_FAULT_WATCHDOG ? 0 : IWP_STATUS_MOTORS_ENABLED) |
                                  (lockstep ? IWP_STATUS_LOCKSTEP : 0));
    m.u.status.faults = faults;
    // The pose goes out before STATUS ends the set: a control software that stops after its
    // last cycle and hangs up must not race the last pose.
    if (augmented) {  // the chair's pose is its odometry
      iws_robot_state o = *s;
      o.x = odo.x, o.y = odo.y, o.dir = odo.dir;
      out.pose(sim_us(), o);
    } else {
      out.pose(sim_us(), *s);
    }
    send(&m);  // STATUS ends a report set
    out.status(sim_us(), real_only ? "real" : (augmented ? "augmented" : "virtual"),
               m.u.status.flags, faults, (int64_t)cycles);
  }

  // Fractions of full power (n / 10000.0 from the wire) to the world's powers; the simulated HAL
  // backend computes the same expression, so both give one trajectory.
  void set_motors(double left, double right) {
    iws_world_set_motors(world, robot, left * IWS_MOTOR_MAX_POWER, right * IWS_MOTOR_MAX_POWER);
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
    } else if (m.type == IWP_MOTORS) {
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
  void boards_cycle() {
    if (!real_only) {
      iws_world_set_pose(world, robot, odo.x, odo.y, odo.dir);
      iwh_scenario_script(sc, sim, iwh_sim_time_us(sim));
      iwh_sim_run(sim, 1);
      virt_n = iwp_world_channels(world, robot, virt_ch, IWP_MAX_CHANNELS);
    }
    ++cycles;
    if (connected) report_set();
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
        if (connected) report_set();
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
    ++cycles;
    if (connected) report_set();
  }

  // Real time: a tick every dt. The watchdog acts here: a silent control software stops the chair.
  void tick(int64_t now) {
    if (watchdog(now)) set_motors(0, 0);
    else set_motors(cmd[0], cmd[1]);
    step();
  }

  static void on_msg(void* user, const iwp_msg* m) { static_cast<Bridge*>(user)->handle(*m); }
};

int usage() {
  std::fprintf(stderr,
               "usage: iwbridge --mode virtual --world SCENARIO --pty LINK [--lockstep] [--robot ID] "
               "[--seed N] [--no-noise] [--watchdog-ms 250] [--exit-on-hangup] [--lcm URL]\n"
               "       [--capture FILE.lcmlog] [--json]\n"
               "       iwbridge --mode augmented|real --boards TTY ... [--lockstep]\n"
               "       iwbridge replay CAPTURE.lcmlog [--robot ID]\n");
  return 2;
}

}  // namespace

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
  std::string lcm_url, capture, boards_path;
  long watchdog_ms = 250;
  iwh_run_options opts{0, 0, -1, 0};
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
    else if (a == "--json") json = true;
    else return usage();
  }
  if (mode != "virtual" && mode != "augmented" && mode != "real") return usage();
  if (mode != "virtual" && boards_path.empty()) {
    std::fprintf(stderr, "iwbridge: --mode %s needs --boards TTY\n", mode.c_str());
    return 2;
  }
  if (world_path.empty() || link.empty()) return usage();
  if (watchdog_ms <= 0) return usage();
  Bridge b;
  b.robot = robot;
  b.lockstep = lockstep;
  b.watchdog_us = watchdog_ms * 1000;
  iws_error err;
  b.sc = iwh_scenario_load(world_path.c_str(), &err);
  if (!b.sc) {
    std::fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  opts.external_robot = robot;
  b.sim = iwh_scenario_start(b.sc, iwfw_table, iwfw_table_size, &opts, &err);
  if (!b.sim) {
    std::fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  b.world = iwh_sim_world_mutable(b.sim);
  if (!iws_world_robot_state(b.world, robot)) {
    std::fprintf(stderr, "iwbridge: %s has no robot %d\n", world_path.c_str(), robot);
    return 2;
  }
  b.augmented = mode != "virtual";
  b.real_only = mode == "real";
  b.period_us = std::llround(iws_world_get_def(b.world)->dt * 1e6);
  b.boards_path = boards_path;
  if (b.augmented) {
    // The chair's configuration (start pose, wheels) comes from the world file's robot.
    const iws_robot_def* d = iws_world_robot_def(b.world, robot);
    if (!b.real_only && d->type != IWS_ROBOT_REAL) {
      std::fprintf(stderr, "iwbridge: %s: in augmented mode robot %d must be Type=\"Real\" (its "
                           "pose comes from the real chair's odometry)\n", world_path.c_str(), robot);
      return 2;
    }
    b.odo.x = d->x, b.odo.y = d->y, b.odo.dir = d->dir;
    b.odo.per_tick = 2 * iwb::kPi * d->encoder.wheel_radius / d->encoder.ticks_per_rev;
    b.odo.track = d->height;
  }
  std::string perr;
  if (!b.out.open(lcm_url, capture, robot, &perr)) {
    std::fprintf(stderr, "iwbridge: %s\n", perr.c_str());
    return 1;
  }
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
  b.out.close();  // the capture ends with a whole record
  const iws_robot_state* s = iws_world_robot_state(b.world, robot);
  const uint64_t hash = iws_world_hash(b.world);
  const iwp_counters& c = b.dec.counters;
  if (json)
    std::printf("{\"cycles\":%llu,\"frames\":%llu,\"garbage_bytes\":%llu,\"crc_errors\":%llu,"
                "\"collisions\":%u,\"x\":%.17g,\"y\":%.17g,\"hash\":\"%016llx\"}\n",
                (unsigned long long)b.cycles, (unsigned long long)c.frames,
                (unsigned long long)c.garbage_bytes, (unsigned long long)c.crc_errors,
                s->collisions, s->x, s->y, (unsigned long long)hash);
  else
    std::printf("iwbridge: %llu cycles, %llu frames in (%llu garbage bytes, %llu CRC errors); "
                "robot %d collisions %u final (%.2f, %.2f); hash %016llx\n",
                (unsigned long long)b.cycles, (unsigned long long)c.frames,
                (unsigned long long)c.garbage_bytes, (unsigned long long)c.crc_errors, robot,
                s->collisions, s->x, s->y, (unsigned long long)hash);
  iwh_sim_destroy(b.sim);
  iwh_scenario_destroy(b.sc);
  return 0;
}
