// SPDX-License-Identifier: MIT
// iwsimd: the world server. Agents register over UDP with the Ciber-Rato / Intellwheels XML
// protocol (../../shared/CIBERRATO-PROTOCOL.md) and drive robots in one iwsim world.
//
//   iwsimd (--lab LAB | --scenario FILE) [--grid GRID] [--param PARAMS] [--port 6000]
//          [--bind 127.0.0.1] [--cycle-ms N] [--lockstep] [--autostart] [--cycles N] [--seed N]
//          [--no-noise] [--agents N] [--agent-timeout-ms 1000] [--max-per-cycle 16] [--max-agents 256]
//          [--vanish-ms N [--keep-vanished]] [--lcm URL] [--json] [--realtime | --speed K]
//          [--status-every N] [--log FILE] [--sim-time N]
//
// This file holds the command line, the set-up and the main loop; the server itself is
// server.hpp (agents, counters) and the server_*.cpp files. With --lcm, every body's pose goes out
// every cycle on IWSIM/<id>/POSE (pose_t, simulation time), and robots may join over LCM too
// (iwbridge --server: ../src/world_link.hpp). --scenario serves a firmware-shim scenario's world
// (its map, obstacles and firmware robots) instead of a lab. Only the registered source may drive
// a robot; an agent may send --max-per-cycle datagrams a cycle; an agent silent for --vanish-ms is
// dropped (its robot removed, or kept as an obstacle with --keep-vanished); all counted. A taken
// port is refused (no SO_REUSEADDR).
//
// SimTime (--sim-time N, else the parameters' SimTime for a --lab world; a --scenario world is
// untimed unless asked): after that many cycles the simulation is Finished, as Ciber-Rato's:
// nothing moves any more, Measures and status go on, Start is ignored. With --cycles the server
// then exits. Ciber-Rato's referee (referee.hpp) keeps every robot's state and score.
//
// Time: real time runs a cycle every --cycle-ms / --speed; --lockstep steps as soon as every robot
// agent has answered the last Measures (or, counted, after --agent-timeout-ms), so a run does not
// depend on wall time; it starts once --agents N robot agents have registered.
#include <arpa/inet.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "options.hpp"
#include "server.hpp"
#include "wall_clock.hpp"

namespace {

using iwb::now_us;
using iwb::sleep_until_us;
using iwsd::Agent;
using iwsd::Server;

volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

const char kUsage[] =
    "usage: iwsimd (--lab LAB | --scenario FILE) [--grid GRID] [--param PARAMS] [--port 6000]\n"
    "       [--bind ADDR] [--cycle-ms N] [--lockstep] [--autostart] [--cycles N] [--seed N]\n"
    "       [--no-noise] [--agents N] [--agent-timeout-ms 1000] [--max-per-cycle 16]\n"
    "       [--max-agents 256] [--vanish-ms N [--keep-vanished]] [--lcm URL] [--json]\n"
    "       [--realtime | --speed K] [--status-every N] [--log FILE] [--sim-time N]\n"
    "       [--firmware-lib LIB.so]...\n"
    "       iwsimd --help | --version\n"
    "  the world server: agents register over UDP (Ciber-Rato / Intellwheels XML) or LCM\n";

}  // namespace

int main(int argc, char** argv) {
  Server sv;
  std::string param_path, bind = "127.0.0.1", lcm_url, scenario_path, log_path;
  double speed = 1;  // real time: cycles at K times the cycle rate; lockstep: 0 = as fast as answered
  int port = 6000, cycle_ms = 0;
  long max_cycles = -1, agent_timeout_ms = 1000;
  int min_agents = 1;
  long sim_time = -1;  // -1: the parameters' (a --lab world) or none (a --scenario world)
  bool started = false;  // lockstep: the first exact step has been taken
  bool was_exact = false;  // lockstep: the last pass waited for every agent
  bool lockstep = false, json = false, seed_given = false, speed_given = false;
  iws_world_def wd = iws_world_def_default();
  iwcli::Args args("iwsimd", kUsage,
                   {{"lab", true}, {"scenario", true}, {"grid", true}, {"param", true}, {"port", true},
                    {"bind", true}, {"cycle-ms", true}, {"cycles", true}, {"seed", true},
                    {"agent-timeout-ms", true}, {"max-per-cycle", true}, {"vanish-ms", true},
                    {"keep-vanished", false}, {"max-agents", true}, {"agents", true}, {"lcm", true},
                    {"speed", true}, {"realtime", false}, {"status-every", true}, {"log", true},
                    {"sim-time", true}, {"no-noise", false}, {"lockstep", false},
                    {"autostart", false}, {"json", false}, {"firmware-lib", true}});
  if (!args.parse(argc - 1, argv + 1)) return args.exit_code();
  if (!args.positional().empty()) return args.fail("unexpected argument '%s'", args.positional()[0]);
  auto text = [&](const char* name, std::string* out) { if (args.value(name)) *out = args.value(name); };
  text("lab", &sv.lab_path);
  text("scenario", &scenario_path);
  text("grid", &sv.grid_path);
  text("param", &param_path);
  text("bind", &bind);
  text("lcm", &lcm_url);
  text("log", &log_path);
  long long port_ll = port, cycle_ms_ll = 0, cycles_ll = -1, timeout_ll = agent_timeout_ms;
  long long per_cycle = sv.max_per_cycle, vanish_ms = -1, max_agents = sv.max_agents, agents = 1;
  long long status_every = sv.status_every, sim_time_ll = -1;
  unsigned long long seed = wd.seed;
  if (!args.integer("port", 1, 65535, &port_ll) || !args.integer("cycle-ms", 1, 60000, &cycle_ms_ll) ||
      !args.integer("cycles", 0, 1000000000000LL, &cycles_ll) ||
      !args.integer("agent-timeout-ms", 1, 3600000, &timeout_ll) ||
      !args.integer("max-per-cycle", 1, 100000, &per_cycle) ||
      !args.integer("vanish-ms", 0, 3600000, &vanish_ms) ||
      !args.integer("max-agents", 1, 65535, &max_agents) || !args.integer("agents", 1, 65535, &agents) ||
      !args.integer("status-every", 0, 1000000000, &status_every) ||
      !args.integer("sim-time", 0, 1000000000, &sim_time_ll) || !args.real("speed", 0, 1e6, &speed) ||
      !args.unsigned64("seed", &seed))
    return 2;
  port = (int)port_ll;
  cycle_ms = (int)cycle_ms_ll;
  max_cycles = (long)cycles_ll;
  agent_timeout_ms = (long)timeout_ll;
  sv.max_per_cycle = (int)per_cycle;
  if (vanish_ms >= 0) sv.vanish_us = (long)vanish_ms * 1000L;
  sv.keep_vanished = args.has("keep-vanished");
  sv.max_agents = (int)max_agents;
  min_agents = (int)agents;
  sv.status_every = (int)status_every;
  sim_time = (long)sim_time_ll;
  if (args.has("seed")) wd.seed = seed, seed_given = true;
  speed_given = args.has("speed") || args.has("realtime");
  if (args.has("realtime")) speed = 1;
  if (args.has("no-noise")) wd.noise = 0;
  lockstep = args.has("lockstep");
  if (args.has("autostart")) sv.running = true;
  json = args.has("json");
  for (const char* lib : args.values("firmware-lib")) {
    char msg[512];
    if (iwh_firmware_load_library(lib, msg, sizeof msg) != 0)
      return args.fail("--firmware-lib %s: %s", lib, msg);
  }
  if (sv.lab_path.empty() == scenario_path.empty()) return args.fail("give one of --lab and --scenario");
  if (!lockstep && speed == 0) return args.fail("--speed 0 (as fast as answered) needs --lockstep");
  iws_error err;
  sv.params = iws_params_default();
  if ((!param_path.empty() && iws_params_load(param_path.c_str(), &sv.params, &err) != IWS_OK) ||
      (!sv.lab_path.empty() && iws_map_load_lab(sv.lab_path.c_str(), &sv.own_map, &err) != IWS_OK) ||
      (!sv.grid_path.empty() && iws_grid_load(sv.grid_path.c_str(), &sv.grid, &err) != IWS_OK)) {
    std::fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  if (!scenario_path.empty()) {
    // A scenario's world: its map and obstacles, its robots, their firmware run here (doors);
    // agents' robots join them. Its dt is the cycle.
    if (!(sv.sc = iws_scenario_load(scenario_path.c_str(), &err))) {
      std::fprintf(stderr, "%s\n", err.message);
      return 2;
    }
    iwh_run_options opts{seed_given, wd.seed, wd.noise ? -1 : 0, 0,
                         IWS_MAX_GRID_POSITIONS};
    if (!(sv.sim = iwh_scenario_start(sv.sc, &opts, &err))) {
      std::fprintf(stderr, "%s\n", err.message);
      return 2;
    }
    sv.world = iwh_sim_world_mutable(sv.sim);
    sv.map = iws_scenario_map(sv.sc);
    sv.lab_path = scenario_path;
    const int dt_ms = (int)std::lround(iws_world_get_def(sv.world)->dt * 1000);
    if (cycle_ms && cycle_ms != dt_ms) {
      std::fprintf(stderr, "iwsimd: --cycle-ms %d: %s steps %d ms\n", cycle_ms, scenario_path.c_str(), dt_ms);
      return 2;
    }
    cycle_ms = dt_ms;
  } else {
    if (cycle_ms == 0) cycle_ms = sv.params.cycle_time_ms;
    wd.dt = cycle_ms / 1000.0;
    wd.max_robots = IWS_MAX_GRID_POSITIONS;
    sv.map = sv.own_map;
    if (iws_world_create(&wd, sv.map, &sv.world, &err) != IWS_OK) {
      std::fprintf(stderr, "iwsimd: %s\n", err.message);
      return 2;
    }
  }
  // The Reply tells agents the cycle the world really steps (a scenario's dt, or --cycle-ms).
  sv.params.cycle_time_ms = cycle_ms;
  sv.sim_time = (int)(sim_time >= 0 ? sim_time : (sv.sc ? 0 : sv.params.sim_time));
  sv.referee = std::make_unique<iwsd::Referee>(sv.map, sv.params);
  std::string lerr;
  if (!sv.out.open(lcm_url, "", 0, &lerr)) {
    std::fprintf(stderr, "iwsimd: %s\n", lerr.c_str());
    return 1;
  }
  sv.host.open(&sv.out, [&sv](int robot, int64_t session, const std::string& xml) { sv.on_lcm_register(robot, session, xml); },
               [&sv](const iwb::Drive& d) { sv.on_lcm_drive(d); });
  sv.lockstep = lockstep;
  sv.cycle_ms = cycle_ms;
  sv.bind_addr.sin_family = AF_INET;
  sv.bind_addr.sin_port = htons((uint16_t)port);
  if (inet_pton(AF_INET, bind.c_str(), &sv.bind_addr.sin_addr) != 1) {
    std::fprintf(stderr, "iwsimd: --bind %s is not an IPv4 address\n", bind.c_str());
    return 2;
  }
  // No SO_REUSEADDR: a second server on a taken port is an error, not a silent share.
  sv.reception = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (sv.reception < 0 || ::bind(sv.reception, (const sockaddr*)&sv.bind_addr, sizeof sv.bind_addr) != 0) {
    std::fprintf(stderr, "iwsimd: cannot listen on %s:%d: %s\n", bind.c_str(), port,
                 std::strerror(errno));
    return 1;
  }
  if (!log_path.empty() && !(sv.log = std::fopen(log_path.c_str(), "w"))) {
    std::fprintf(stderr, "iwsimd: %s: cannot write the log: %s\n", log_path.c_str(), std::strerror(errno));
    return 1;
  }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  std::fprintf(stderr, "iwsimd: listening on %s:%d, cycle %d ms, %s\n", bind.c_str(), port, cycle_ms,
               lockstep ? "lockstep" : "real time");
  // --speed K: real time runs a cycle every cycle_ms / K; lockstep steps no sooner than that after
  // the last step (--speed 0, lockstep's default: as soon as every agent has answered).
  if (lockstep && !speed_given) speed = 0;
  const int64_t period_us = (int64_t)std::llround(cycle_ms * 1000 / (speed > 0 ? speed : 1));
  const int64_t pace_us = speed > 0 ? period_us : 0;
  int64_t next = now_us() + period_us, not_before = 0;
  // Once Finished, nothing more happens in a run of --cycles N: it ends.
  while (!g_stop && (max_cycles < 0 || (sv.time < max_cycles && !sv.finished))) {
    const int64_t now = now_us();
    // Lockstep, running: a step as soon as every robot agent has answered. Otherwise (real time,
    // or stopped) a cycle every period; a lockstep agent silent past the timeout is counted.
    sv.drop_vanished(now);
    // --agents N is the start condition; once started, the run goes on with whoever is left.
    const bool exact = lockstep && sv.running && (started || sv.robot_agents() >= min_agents);
    started = started || exact;
    // Lockstep begins (the last agent came, or the run was started again): the agents get their
    // whole timeout from now. The deadline until then was a cycle's period, and counting a late
    // answer to a Measures sent before the start as a lockstep timeout forced a step on a busy
    // machine.
    if (exact && !was_exact) next = now + agent_timeout_ms * 1000;
    was_exact = exact;
    if (lockstep && sv.start_pending) {
      // The Start: at once, the Measures of time 0 with Start="On" (no step), whose answers
      // step 1 waits for.
      sv.cycle(true);
      next = now + (exact ? agent_timeout_ms * 1000 : period_us);
      continue;
    }
    if (exact && sv.all_answered() && now >= not_before) {
      sv.cycle(true);
      // Finished at SimTime: the Measures go on at the cycle's period, as while stopped.
      next = now + (sv.finished ? period_us : agent_timeout_ms * 1000);
      not_before = now + pace_us;
      continue;
    }
    if (now >= next) {
      // Lockstep never steps a world without robot agents: how many such steps there would be
      // depends on wall time.
      const bool step = sv.running && (!lockstep || (exact && sv.robot_agents() > 0));
      if (lockstep && step) ++sv.c.lockstep_timeouts;
      if (!lockstep && sv.period_error_us.size() < 1000000) sv.period_error_us.push_back(now - next);
      sv.cycle(step);
      if (exact) {
        next = now + agent_timeout_ms * 1000;
      } else {
        next += period_us;
        if (next < now) next = now + period_us;  // fell behind: do not burst
      }
      continue;
    }
    if (!lockstep) {
      // Real time: what agents send is taken at the next step anyway, so sleep to the cycle's
      // due time (to the microsecond) and read everything that came meanwhile at once: one
      // wake-up a cycle, not one a datagram.
      sleep_until_us(next);
      sv.receive(0);
      continue;
    }
    int64_t due = next;
    if (exact && sv.all_answered()) due = std::min(due, not_before);  // paced lockstep
    int wait_ms = (int)((due - now + 999) / 1000);
    if (sv.vanish_us > 0) wait_ms = std::min(wait_ms, 20);  // look for vanished agents often
    sv.receive(wait_ms);
  }
  const std::string summary = sv.status_json();
  if (json) std::printf("%s\n", summary.c_str());
  else std::printf("iwsimd: %s\n", summary.c_str());
  if (sv.log) {
    std::fprintf(sv.log, "end %s\n", summary.c_str());
    std::fclose(sv.log);
    sv.log = nullptr;
  }
  return 0;  // ~Server releases everything
}
