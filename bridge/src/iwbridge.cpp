// SPDX-License-Identifier: MIT
// iwbridge: the chair's RS-232 boards emulated on a pty (bridge/PROTOCOL.md).
//
//   iwbridge --mode virtual --world SCENARIO --pty LINK --lockstep [--robot ID] [--seed N]
//            [--no-noise] [--json]
//
// Virtual mode, lockstep: every MOTORS frame from the control software is one control cycle: the
// command goes to the robot, the world steps once, and a report set (PROXIMITY, ENCODERS, INPUTS,
// STATUS) goes back. The boards' clock is simulation time, so a hardware-in-the-loop run is as
// reproducible as an in-process one. When the control software hangs up the motors are zeroed
// and the run is summarised.
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "iwhal/scenario.h"
#include "iwproto/protocol.h"
#include "iwproto/world_report.h"
#include "pty.hpp"
#include "registry.h"

namespace {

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
  uint64_t cycles = 0, frames_in = 0;

  bool send(iwp_msg* m) {
    uint8_t frame[IWP_MAX_FRAME];
    m->sequence = seq++;
    const size_t n = iwp_encode(m, frame, sizeof frame);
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
    const uint32_t t = (uint32_t)iwh_sim_time_us(sim);
    iwp_msg m;
    std::memset(&m, 0, sizeof m);
    m.type = IWP_PROXIMITY;
    m.u.proximity.time_us = t;
    m.u.proximity.count = (uint8_t)iwp_world_channels(world, robot, m.u.proximity.ch, IWP_MAX_CHANNELS);
    send(&m);
    std::memset(&m, 0, sizeof m);
    m.type = IWP_ENCODERS;
    m.u.encoders.time_us = t;
    m.u.encoders.left = (int32_t)s->encoder_ticks[0];
    m.u.encoders.right = (int32_t)s->encoder_ticks[1];
    send(&m);
    float jx, jy;
    iwh_scenario_joystick(sc, robot, iwh_sim_time_us(sim), &jx, &jy);
    std::memset(&m, 0, sizeof m);
    m.type = IWP_INPUTS;
    m.u.inputs.time_us = t;
    m.u.inputs.bumper = (uint8_t)s->collision;
    m.u.inputs.joy_x = (int16_t)std::lround(jx * 10000.0f);
    m.u.inputs.joy_y = (int16_t)std::lround(jy * 10000.0f);
    send(&m);
    std::memset(&m, 0, sizeof m);
    m.type = IWP_STATUS;
    m.u.status.time_us = t;
    m.u.status.flags = IWP_STATUS_MOTORS_ENABLED | IWP_STATUS_LOCKSTEP;
    send(&m);  // STATUS ends a report set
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
      report_set();  // the readings before the first cycle
    } else if (m.type == IWP_MOTORS && !m.u.motors.enable) {
      set_motors(0, 0);  // motors off at once; not a control cycle
    } else if (m.type == IWP_MOTORS) {
      set_motors(m.u.motors.left / 10000.0, m.u.motors.right / 10000.0);
      iwh_scenario_script(sc, sim, iwh_sim_time_us(sim));
      iwh_sim_run(sim, 1);  // the world and any in-process firmware (doors) step once
      ++cycles;
      report_set();
    }
  }

  static void on_msg(void* user, const iwp_msg* m) { static_cast<Bridge*>(user)->handle(*m); }
};

int usage() {
  std::fprintf(stderr,
               "usage: iwbridge --mode virtual --world SCENARIO --pty LINK --lockstep [--robot ID] "
               "[--seed N] [--no-noise] [--json]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string mode, world_path, link;
  bool lockstep = false, json = false;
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
    else if (a == "--json") json = true;
    else return usage();
  }
  if (mode != "virtual") {
    std::fprintf(stderr, "iwbridge: only --mode virtual is available yet (real and augmented "
                         "modes are still to come)\n");
    return 2;
  }
  if (world_path.empty() || link.empty()) return usage();
  if (!lockstep) {
    std::fprintf(stderr, "iwbridge: only --lockstep is available yet (real time is still to come)\n");
    return 2;
  }
  Bridge b;
  b.robot = robot;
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
  std::string perr;
  if (!iwb::pty_open(&b.pty, link, &perr)) {
    std::fprintf(stderr, "iwbridge: %s\n", perr.c_str());
    return 1;
  }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  std::fprintf(stderr, "iwbridge: virtual boards of robot %d on %s (%s), lockstep\n", robot,
               link.c_str(), b.pty.slave_name.c_str());
  iwp_decoder_init(&b.dec);
  while (!g_stop && !b.hung_up) {
    struct pollfd p = {b.pty.master, POLLIN, 0};
    const int r = poll(&p, 1, 100);
    if (r < 0 && errno != EINTR) break;
    if (r <= 0) continue;
    uint8_t buf[1024];
    const ssize_t n = read(b.pty.master, buf, sizeof buf);
    if (n > 0) {
      iwp_decoder_feed(&b.dec, buf, (size_t)n, Bridge::on_msg, &b);
    } else if (n < 0 && errno == EIO) {
      // No one has the slave open: before the control software came, wait; after, it hung up.
      if (b.connected) b.hung_up = true;
      else usleep(10000);
    } else if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
      b.hung_up = b.connected;
    }
  }
  b.set_motors(0, 0);  // safety: hang-up and signals stop the chair
  iwb::pty_close(&b.pty);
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
