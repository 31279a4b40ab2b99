// SPDX-License-Identifier: MIT
// iwsim run: a scenario's firmware and world in lockstep, as fast as the CPU allows; checkpoints,
// collisions, path length and final pose per robot, and the final state hash.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "clearance.hpp"
#include "commands.hpp"
#include "iwhal/scenario.h"
#include "json.hpp"
#include "junit.hpp"
#include "options.hpp"

namespace iwcli {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

void quiet_sink(void*, int, uint64_t, const char*) {}

const char kRunUsage[] =
    "usage: iwsim run SCENARIO [--seed N] [--no-noise] [--json] [--quiet] [--log FILE.csv]\n"
    "       [--annex-c FILE] [--cycles N] [--junit FILE.xml] [--firmware-lib LIB.so]...\n"
    "       [--fault kind=K,robot=N,...]...\n"
    "  runs the scenario's firmware and world in lockstep and judges every robot by the\n"
    "  scenario's <Pass> rule (default: every checkpoint, no collision, within the time limit);\n"
    "  reports each robot's checkpoint times, collisions, minimum clearance to any wall,\n"
    "  obstacle or lab limit (m, at most 5), path length and final pose\n"
    "  --cycles N        exactly N cycles, past the checkpoints and the time limit\n"
    "  --junit FILE      JUnit XML: a test case per robot and per robot and checkpoint\n"
    "  --firmware-lib L  a shared object whose symbol NAME is Firmware=\"NAME\" (repeatable)\n"
    "  --fault SPEC      a fault as in <Fault>, e.g. kind=stuck,robot=1,channel=0,value=300,\n"
    "                    from=5,to=9 (repeatable; see maps/scenarios/README.md)\n"
    "exit: 0 every robot passed, 1 a robot failed the pass rule, 2 bad input or usage,\n"
    "      3 internal error (an output could not be written, out of memory)\n";

// The per-step CSV: one row per robot per step (the state after the step).
void log_header(std::FILE* f, const iws_world* w, const int* ids, int n) {
  int sensors = 0;
  for (int i = 0; i < n; ++i) sensors = std::max(sensors, iws_world_robot_def(w, ids[i])->sensor_count);
  std::fprintf(f, "t,robot,x,y,dir_deg,v,motor_left,motor_right,enc_left,enc_right,collision,collisions");
  for (int k = 0; k < sensors; ++k) std::fprintf(f, ",s%d_value,s%d_distance", k, k);
  std::fprintf(f, "\n");
}

void log_rows(std::FILE* f, const iws_world* w, const int* ids, int n, double t) {
  for (int i = 0; i < n; ++i) {
    const iws_robot_state* s = iws_world_robot_state(w, ids[i]);
    std::fprintf(f, "%.4f,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%lld,%lld,%d,%u", t, s->id, s->x,
                 s->y, s->dir * kDeg, s->v, s->motor_out[0], s->motor_out[1],
                 (long long)s->encoder_ticks[0], (long long)s->encoder_ticks[1], s->collision,
                 s->collisions);
    for (int k = 0; k < s->proximity_count; ++k) {
      const iws_proximity_reading& p = s->proximity[k];
      if (p.distance < 0) std::fprintf(f, ",%.17g,", p.value);
      else std::fprintf(f, ",%.17g,%.17g", p.value, p.distance);
    }
    std::fprintf(f, "\n");
  }
}

// The seed's Annex C log of one chair: time; encoder ticks; sonars front, right, back, left as
// real/virtual in cm; orientation (deg); X, Y (m). A simulated chair has no real sonars: the
// virtual value stands in both places (what the control software would be given). Each sonar
// is the nearest of the sensors pointing that way (angle nearest 0, -90, 180, 90 degrees).
void annex_c_row(std::FILE* f, const iws_world* w, int id, double t) {
  const iws_robot_state* s = iws_world_robot_state(w, id);
  const iws_robot_def* d = iws_world_robot_def(w, id);
  double dir[4] = {-1, -1, -1, -1};  // front, right, back, left; cm, -1 = none yet
  for (int k = 0; k < d->sensor_count; ++k) {
    const double a = std::remainder(d->sensors[k].angle * kDeg, 360.0);
    const int side = std::fabs(a) <= 45 ? 0 : (std::fabs(a) >= 135 ? 2 : (a < 0 ? 1 : 3));
    const iws_proximity_reading& p = s->proximity[k];
    const double cm = (p.status == IWS_PROX_OK || p.status == IWS_PROX_TOO_CLOSE) ? p.value * 100 : 0;
    if (cm > 0 && (dir[side] < 0 || cm < dir[side])) dir[side] = cm;
  }
  std::fprintf(f, "%.4f,%.2f,%.2f", t, (double)s->encoder_ticks[0], (double)s->encoder_ticks[1]);
  for (double cm : dir) {
    const double v = cm < 0 ? 0 : cm;
    std::fprintf(f, ",%.2f/%.2f", v, v);
  }
  std::fprintf(f, ",%.2f,%.2f,%.2f\n", s->dir * kDeg, s->x, s->y);
}

}  // namespace

int cmd_params(int argc, char** argv) {
  Args args("iwsim params", "usage: iwsim params SCENARIO ROBOT_ID\n"
                            "  the parameters that robot's firmware is given (name=value,...)\n", {});
  if (!args.parse(argc, argv)) return args.exit_code();
  if (args.positional().size() != 2) return args.fail("needs SCENARIO and ROBOT_ID");
  char* end = nullptr;
  const char* id_text = args.positional()[1];
  const long id = std::strtol(id_text, &end, 10);
  if (end == id_text || *end || id < 1 || id > 2147483647L)
    return args.fail("ROBOT_ID %s: not a whole number >= 1", id_text);
  iws_error err;
  iws_scenario* sc = iws_scenario_load(args.positional()[0], &err);
  if (!sc) {
    std::fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  char buf[8192];
  const int n = iws_scenario_firmware_params(sc, (int)id, buf, sizeof buf);
  iws_scenario_destroy(sc);
  if (n < 0) {
    std::fprintf(stderr, "%s: no robot %s\n", args.positional()[0], id_text);
    return 2;
  }
  std::printf("%s\n", buf);
  return 0;
}

int cmd_run(int argc, char** argv) {
  Args args("iwsim run", kRunUsage,
            {{"seed", true}, {"no-noise", false}, {"json", false}, {"quiet", false},
             {"log", true}, {"annex-c", true}, {"cycles", true}, {"junit", true},
             {"firmware-lib", true}, {"fault", true}});
  if (!args.parse(argc, argv)) return args.exit_code();
  if (args.positional().size() != 1)
    return args.fail(args.positional().empty() ? "needs a SCENARIO" : "one SCENARIO at a time");
  const char* path = args.positional()[0];
  const bool json = args.has("json"), quiet = args.has("quiet");
  iwh_run_options opts = iwh_run_options_default();
  if (args.has("no-noise")) opts.noise = 0;
  unsigned long long seed = 0;
  if (!args.unsigned64("seed", &seed)) return 2;
  if (args.has("seed")) opts.override_seed = 1, opts.seed = seed;
  long long exact_cycles = -1;
  if (!args.integer("cycles", 0, 1000000000LL, &exact_cycles)) return 2;
  for (const char* lib : args.values("firmware-lib")) {
    char msg[512];
    if (iwh_firmware_load_library(lib, msg, sizeof msg) != 0)
      return args.fail("--firmware-lib %s: %s", lib, msg);
  }
  const char* log_path = args.value("log");
  const char* annex_path = args.value("annex-c");
  const char* junit_path = args.value("junit");

  iws_error err;
  iws_scenario* sc = iws_scenario_load(path, &err);
  if (!sc) {
    std::fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  for (const char* f : args.values("fault"))
    if (iws_scenario_add_fault(sc, f, "--fault", &err) != IWS_OK) {
      std::fprintf(stderr, "iwsim run: %s\n", err.message);
      iws_scenario_destroy(sc);
      return 2;
    }
  iwh_run* run = iwh_run_start(sc, &opts, &err);
  if (!run) {
    std::fprintf(stderr, "%s\n", err.message);
    iws_scenario_destroy(sc);
    return 2;
  }
  iwh_sim* sim = iwh_run_sim(run);
  if (quiet || json) iwh_sim_set_log(sim, quiet_sink, nullptr);
  const iws_world* world = iwh_sim_world(sim);
  const int n = iwh_run_robot_count(run);
  std::vector<int> ids;
  for (int i = 0; i < n; ++i) ids.push_back(iwh_run_result(run, i).robot_id);
  const double dt = iws_world_get_def(world)->dt;
  std::FILE* log = log_path ? std::fopen(log_path, "w") : nullptr;
  std::FILE* annex = annex_path ? std::fopen(annex_path, "w") : nullptr;
  auto finish = [&](int code) {
    if (log) std::fclose(log);
    if (annex) std::fclose(annex);
    iwh_run_destroy(run);
    iws_scenario_destroy(sc);
    return code;
  };
  if ((log_path && !log) || (annex_path && !annex)) {
    const char* which = log_path && !log ? log_path : annex_path;
    std::fprintf(stderr, "iwsim run: %s: cannot write: %s\n", which, std::strerror(errno));
    return finish(2);
  }
  if (log) {
    log_header(log, world, ids.data(), n);
    log_rows(log, world, ids.data(), n, 0.0);
  }
  // Each robot's nearest approach to a wall, obstacle or lab limit over the run (m, at most 5).
  const Clearance clearance(iws_scenario_map(sc), 5.0);
  std::vector<double> min_clear((size_t)n, 5.0);
  auto measure = [&] {
    for (int i = 0; i < n; ++i) {
      const iws_robot_def* d = iws_world_robot_def(world, ids[(size_t)i]);
      double c;
      if (d->shape == IWS_BODY_DISC) {
        const iws_robot_state* st = iws_world_robot_state(world, ids[(size_t)i]);
        c = clearance.disc({st->x, st->y}, 0.5 * d->width);
      } else {
        iws_vec2 corners[4];
        iws_world_robot_corners(world, ids[(size_t)i], corners);
        c = clearance.rectangle(corners);
      }
      min_clear[(size_t)i] = std::fmin(min_clear[(size_t)i], c);
    }
  };
  measure();
  if (annex && n > 0) {
    std::fprintf(annex, "V=[\n");
    annex_c_row(annex, world, ids[0], 0.0);
  }
  while (exact_cycles >= 0 ? iwh_run_cycles(run) < exact_cycles : !iwh_run_finished(run)) {
    if (!iwh_run_cycle(run)) break;
    const double t = (double)iwh_run_cycles(run) * dt;
    measure();
    if (log) log_rows(log, world, ids.data(), n, t);
    if (annex && n > 0) annex_c_row(annex, world, ids[0], t);
  }
  if (annex && n > 0) std::fprintf(annex, "]\n");
  bool written = true;
  for (std::FILE** f : {&log, &annex}) {
    if (*f && (std::ferror(*f) || std::fclose(*f) != 0)) written = false;
    *f = nullptr;
  }
  if (!written) {
    std::fprintf(stderr, "iwsim run: writing %s failed\n", log_path ? log_path : annex_path);
    return finish(3);
  }
  const long cycle = iwh_run_cycles(run);
  const uint64_t hash = iws_world_hash(world);
  const double t_end = (double)cycle * dt;
  const uint64_t used_seed = opts.override_seed ? opts.seed : iws_scenario_seed(sc);
  const bool noise = opts.noise < 0 ? true : opts.noise == 1;
  const int ncp = iws_scenario_checkpoint_count(sc);
  Json j;
  j.begin_object().key("scenario").str(iws_scenario_name(sc)).key("seed").integer((long long)used_seed);
  j.key("noise").boolean(noise && iws_world_get_def(world)->noise).key("time").num(t_end);
  j.key("cycles").integer(cycle).key("robots").begin_array();
  if (!json)
    std::printf("scenario %s, seed %llu: %.1f s simulated (%ld cycles)\n", iws_scenario_name(sc),
                (unsigned long long)used_seed, t_end, cycle);
  std::vector<JunitRobot> junit;
  for (int i = 0; i < n; ++i) {
    const iwh_robot_result r = iwh_run_result(run, i);
    const iws_robot_def* d = iws_world_robot_def(world, r.robot_id);
    const char* fw = iws_scenario_robot_firmware(sc, r.robot_id);
    JunitRobot jr{r, d->name, {}, iws_scenario_pass_rule(sc, r.robot_id).within};
    for (int k = 0; k < ncp; ++k) jr.times.push_back(iwh_run_checkpoint_time(run, i, k));
    junit.push_back(jr);
    j.begin_object().key("id").integer(r.robot_id).key("name").str(d->name);
    j.key("firmware").str(fw);
    j.key("checkpoints").begin_array();
    for (int k = 0; k < r.checkpoints; ++k) j.num(iwh_run_checkpoint_time(run, i, k));
    j.end_array().key("reached_all");
    if (r.is_door) j.null();  // doors have no route
    else j.boolean(ncp > 0 && r.checkpoints == ncp);
    j.key("collisions").integer(r.collisions).key("path_length").num(r.path_length);
    j.key("min_clearance").num(min_clear[(size_t)i]);
    j.key("final").begin_object().key("x").num(r.x).key("y").num(r.y);
    j.key("dir").num(r.dir * kDeg).end_object();
    j.key("passed").boolean(r.passed).key("reason").str(r.reason).end_object();
    if (!json) {
      std::printf("robot %d %-12s firmware %-9s checkpoints", r.robot_id, d->name, *fw ? fw : "-");
      if (r.is_door) std::printf(" -");  // doors have no route
      for (int k = 0; k < r.checkpoints; ++k)
        std::printf(" %d@%.1fs", k + 1, iwh_run_checkpoint_time(run, i, k));
      if (!r.is_door && r.checkpoints < ncp) std::printf(" (%d of %d)", r.checkpoints, ncp);
      std::printf("  collisions %u  clearance %.2f m  path %.2f m  final (%.2f, %.2f, %.1f deg)  %s%s%s\n",
                  r.collisions, min_clear[(size_t)i], r.path_length, r.x, r.y, r.dir * kDeg, r.passed ? "PASS" : "FAIL",
                  r.passed ? "" : ": ", r.reason);
    }
  }
  const bool passed = iwh_run_passed(run);
  j.end_array().key("passed").boolean(passed).key("hash").hex64(hash).end_object();
  if (json) std::printf("%s\n", j.text().c_str());
  else std::printf("hash %016llx\n%s\n", (unsigned long long)hash, passed ? "PASS" : "FAIL");
  if (junit_path) {
    JunitRun jrun{path, iws_scenario_name(sc), used_seed, hash, t_end, junit};
    std::string why;
    if (!write_junit(junit_path, jrun, &why)) {
      std::fprintf(stderr, "iwsim run: --junit %s: %s\n", junit_path, why.c_str());
      return finish(3);
    }
  }
  std::fflush(stdout);
  if (std::ferror(stdout)) return finish(3);
  return finish(passed ? 0 : 1);
}

}  // namespace iwcli
