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
//            [--capture-limit-mb N] [--json]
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
#include <string>

#include "bridge.hpp"
#include "options.hpp"
#include "replay.hpp"
#include "serial_port.hpp"
#include "wall_clock.hpp"

namespace iwb {
volatile sig_atomic_t g_stop = 0;
}  // namespace iwb

namespace {

using iwb::Bridge;
using iwb::g_stop;
using iwb::now_us;

void on_signal(int) { g_stop = 1; }

const char kUsage[] =
    "usage: iwbridge --mode virtual --world SCENARIO --pty LINK [--lockstep] [--robot ID]\n"
    "       [--seed N] [--no-noise] [--watchdog-ms 250] [--exit-on-hangup] [--lcm URL]\n"
    "       [--capture FILE.lcmlog [--capture-limit-mb N]] [--fault kind=K,...]... [--json]\n"
    "       [--firmware-lib LIB.so]... (firmware for the scenario's other robots)\n"
    "       iwbridge --mode virtual|augmented --server CHAIR.xml --lcm URL --pty LINK ...\n"
    "       [--server-timeout-ms 2000]\n"
    "       iwbridge --mode augmented|real --boards TTY [--baud 115200] ... [--lockstep]\n"
    "       iwbridge replay CAPTURE.lcmlog [--robot ID]\n"
    "       iwbridge --help | --version\n"
    "  --fault: frame-loss, frame-corrupt or board-silent on the frames to the control software\n"
    "  (as a scenario's <Fault>, e.g. kind=frame-loss,robot=1,value=0.1,from=2,to=5)\n";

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

// The scenario's link faults and the command line's (--fault), for this bridge's robot.
bool take_link_faults(Bridge& b, const std::vector<const char*>& extra) {
  iws_error err;
  if (!b.sc && !extra.empty()) {
    std::fprintf(stderr, "iwbridge: --fault needs a scenario as --world\n");
    return false;
  }
  for (const char* f : extra)
    if (iws_scenario_add_fault(b.sc, f, "--fault", &err) != IWS_OK) {
      std::fprintf(stderr, "iwbridge: %s\n", err.message);
      return false;
    }
  for (int i = 0; i < iws_scenario_fault_count(b.sc); ++i) {
    const iws_fault f = iws_scenario_fault(b.sc, i);
    if (f.robot != b.robot) continue;  // other robots' run in the bridge's simulated HAL
    if (f.kind >= IWS_FAULT_FRAME_LOSS) b.link_faults.push_back(f);
    else if (!b.real_only) b.board_fault_list.push_back(f);
  }
  b.fault_rng = iws_rng_seeded(iws_world_get_def(b.world)->seed, 0x11F7000000ull + (uint64_t)b.robot);
  b.refresh_local();  // the first report set with the faults due at time 0
  return true;
}

// The in-process world: a scenario (its firmware, doors, runs in the bridge). 0, or an exit code.
// Real mode's world: only the chair (a <Robot> file), for its wheels' geometry and start pose;
// nothing virtual is sensed. 0, or an exit code.
int load_chair_only(Bridge& b, const std::string& path, iwh_run_options opts) {
  iws_robot_def d;
  int has_pose = 0;
  iws_error err;
  if (iws_robot_def_load(path.c_str(), &d, &has_pose, &err) != IWS_OK) {
    std::fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  constexpr double kSize = 1000;  // m: room for the chair's odometry pose (no walls)
  if (!has_pose) d.x = d.y = kSize / 2, d.dir = 0;
  d.id = b.robot;
  iws_map* map = iws_map_create("real", kSize, kSize, &err);
  iws_world_def wd = iws_world_def_default();
  wd.noise = opts.noise == 0 ? 0 : 1;
  iws_world* world = nullptr;
  const bool ok = map && iws_world_create(&wd, map, &world, &err) == IWS_OK &&
                  iws_world_add_robot(world, &d, nullptr, &err) == IWS_OK;
  iws_map_destroy(map);  // the world keeps its own copy
  if (!ok || !(b.sim = iwh_sim_create(world, &err))) {
    if (!ok) iws_world_destroy(world);
    std::fprintf(stderr, "%s: %s\n", path.c_str(), err.message);
    return 2;
  }
  return 0;
}

// A <Robot> registration file (what real mode's --world may be).
bool is_robot_file(const std::string& path) {
  iws_robot_def d;
  iws_error err;
  return iws_robot_def_load(path.c_str(), &d, nullptr, &err) == IWS_OK;
}

int load_world(Bridge& b, const std::string& path, iwh_run_options opts) {
  iws_error err;
  b.sc = iws_scenario_load(path.c_str(), &err);
  if (!b.sc && b.real_only && is_robot_file(path)) {
    if (const int st = load_chair_only(b, path, opts)) return st;
  } else {
    if (!b.sc) {
      std::fprintf(stderr, "%s%s\n", err.message,
                   is_robot_file(path) ? " (a robot file is a --world only in --mode real)" : "");
      return 2;
    }
    opts.external_robot = b.robot;
    b.sim = iwh_scenario_start(b.sc, &opts, &err);
    if (!b.sim) {
      std::fprintf(stderr, "%s\n", err.message);
      return 2;
    }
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
  const iws_robot_state* s = iws_world_robot_state(b.world, b.robot);
  const int64_t ticks[2] = {s->encoder_ticks[0], s->encoder_ticks[1]};
  iwp_board_faults_init(&b.board_faults, iws_world_get_def(b.world)->seed, b.robot, ticks);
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
  iwcli::Args args("iwbridge", kUsage,
                   {{"mode", true}, {"world", true}, {"pty", true}, {"robot", true}, {"seed", true},
                    {"no-noise", false}, {"lockstep", false}, {"exit-on-hangup", false},
                    {"lcm", true}, {"capture", true}, {"capture-limit-mb", true}, {"boards", true},
                    {"watchdog-ms", true}, {"server", true}, {"server-timeout-ms", true},
                    {"baud", true}, {"json", false}, {"fault", true}, {"firmware-lib", true}});
  if (!args.parse(argc - 1, argv + 1)) return args.exit_code();
  if (!args.positional().empty()) return args.fail("unexpected argument '%s'", args.positional()[0]);
  auto text = [&](const char* name) { const char* v = args.value(name); return std::string(v ? v : ""); };
  const std::string mode = text("mode"), world_path = text("world"), link = text("pty");
  const std::string lcm_url = text("lcm"), capture = text("capture"), boards_path = text("boards");
  const std::string chair_path = text("server");
  const bool lockstep = args.has("lockstep"), json = args.has("json");
  const bool exit_on_hangup = args.has("exit-on-hangup");
  long long watchdog_ms = 250, server_timeout_ms = 2000, baud = 115200, robot_id = 1;
  double capture_limit_mb = 0;
  unsigned long long seed = 0;
  iwh_run_options opts = iwh_run_options_default();
  if (!args.integer("watchdog-ms", 1, 3600000, &watchdog_ms) ||
      !args.integer("server-timeout-ms", 1, 3600000, &server_timeout_ms) ||
      !args.integer("baud", 1, 4000000, &baud) || !args.integer("robot", 1, 2147483647LL, &robot_id) ||
      !args.real("capture-limit-mb", 0, 1e7, &capture_limit_mb) || !args.unsigned64("seed", &seed))
    return 2;
  if (args.has("seed")) opts.override_seed = 1, opts.seed = seed;
  if (args.has("no-noise")) opts.noise = 0;
  const int robot = (int)robot_id;
  for (const char* lib : args.values("firmware-lib")) {  // for the scenario's other robots
    char msg[512];
    if (iwh_firmware_load_library(lib, msg, sizeof msg) != 0)
      return args.fail("--firmware-lib %s: %s", lib, msg);
  }
  if (mode != "virtual" && mode != "augmented" && mode != "real")
    return args.fail(mode.empty() ? "--mode is needed" : "--mode %s: not virtual, augmented or real",
                     mode.c_str());
  if (mode != "virtual" && boards_path.empty()) return args.fail("--mode %s needs --boards TTY", mode.c_str());
  if (world_path.empty() == chair_path.empty()) return args.fail("give one of --world and --server");
  if (link.empty()) return args.fail("--pty is needed");
  if (!args.values("fault").empty() && !chair_path.empty())
    return args.fail("--fault needs --world (the server's world has its own)");
  if (!iwb::is_standard_baud(baud)) {
    std::fprintf(stderr, "iwbridge: --baud %lld is not a standard rate (9600, 19200, 38400, 57600, "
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
  b.out.set_capture_limit((uint64_t)(capture_limit_mb * 1048576.0));
  const int status = b.server ? join_server(b, chair_path) : load_world(b, world_path, opts);
  if (status) return status;
  if (!b.server && !take_link_faults(b, args.values("fault"))) return 2;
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
      struct pollfd p[2] = {{b.pty.master, b.pty_events(), 0},
                            {b.boards_ok ? b.boards.fd() : -1, (short)(POLLIN | (b.boards.pending() ? POLLOUT : 0)), 0}};
      poll(p, 2, 20);
      if (p[0].revents & POLLOUT) b.flush_pty();
      if (p[0].revents & (POLLIN | POLLHUP)) b.read_pty();
      if (b.boards_ok && (p[1].revents & POLLOUT) && !b.boards.flush()) b.lose_boards();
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
      struct pollfd p[2] = {{b.pty.master, b.pty_events(), 0}, {b.wc.fd(), POLLIN, 0}};
      poll(p, 2, 20);
      if (p[0].revents & POLLOUT) b.flush_pty();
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
    struct pollfd p = {b.pty.master, b.pty_events(), 0};
    const int r = poll(&p, 1, timeout_ms);
    if (r < 0 && errno != EINTR) break;
    if (r <= 0) continue;
    if (p.revents & POLLOUT) b.flush_pty();
    if (p.revents & (POLLIN | POLLHUP | POLLERR)) b.read_pty();
  }
  b.set_motors(0, 0);  // safety: hang-up and signals stop the chair
  if (b.augmented) b.boards.close();  // its last word: motors off
  iwb::pty_close(&b.pty);
  b.wc.close();
  b.finish_received();
  b.out.close();  // the capture ends with a whole record
  // The chair's final state: the in-process world's (with its hash), or the server's last report
  // (the server prints the world's hash).
  const iws_robot_state* s = b.server ? nullptr : iws_world_robot_state(b.world, robot);
  const unsigned collisions = s ? s->collisions : b.wc.report().collisions;
  // With real boards the chair's pose is its odometry (what POSE publishes), not the world's.
  const double x = b.augmented ? b.odo.x : (s ? s->x : b.wc.report().x);
  const double y = b.augmented ? b.odo.y : (s ? s->y : b.wc.report().y);
  char hash[24] = "null";
  if (!b.server) std::snprintf(hash, sizeof hash, "\"%016llx\"", (unsigned long long)iws_world_hash(b.world));
  const iwp_counters c = b.counters();
  if (json)
    std::printf("{\"cycles\":%llu,\"frames\":%llu,\"garbage_bytes\":%llu,\"crc_errors\":%llu,"
                "\"watchdog_trips\":%llu,\"hangups\":%llu,\"tx_coalesced\":%llu,\"tx_dropped\":%llu,"
                "\"capture_dropped\":%llu,\"fault_frames_lost\":%llu,\"fault_frames_corrupted\":%llu,"
                "\"fault_frames_silenced\":%llu,"
                "\"collisions\":%u,\"x\":%.17g,\"y\":%.17g,\"hash\":%s}\n",
                (unsigned long long)b.cycles, (unsigned long long)c.frames,
                (unsigned long long)c.garbage_bytes, (unsigned long long)c.crc_errors,
                (unsigned long long)b.watchdog_trips, (unsigned long long)b.hangups,
                (unsigned long long)b.tx.coalesced(), (unsigned long long)b.tx.dropped(),
                (unsigned long long)b.out.capture_dropped(), (unsigned long long)b.frames_lost,
                (unsigned long long)b.frames_corrupted, (unsigned long long)b.frames_silenced,
                collisions, x, y, hash);
  else
    std::printf("iwbridge: %llu cycles, %llu frames in (%llu garbage bytes, %llu CRC errors), "
                "%llu watchdog trips, %llu hang-ups, %llu report frames coalesced and %llu dropped "
                "for a control software that did not read; robot %d collisions %u final (%.2f, "
                "%.2f); hash %s\n",
                (unsigned long long)b.cycles, (unsigned long long)c.frames,
                (unsigned long long)c.garbage_bytes, (unsigned long long)c.crc_errors,
                (unsigned long long)b.watchdog_trips, (unsigned long long)b.hangups,
                (unsigned long long)b.tx.coalesced(), (unsigned long long)b.tx.dropped(), robot,
                collisions, x, y, hash);
  return 0;
}
