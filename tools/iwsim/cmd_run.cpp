// SPDX-License-Identifier: MIT
// iwsim run: a scenario's firmware and world in lockstep, as fast as the CPU allows; checkpoints,
// collisions, path length and final pose per robot, and the final state hash.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "commands.hpp"
#include "iwhal/scenario.h"
#include "json.hpp"
#include "registry.h"

namespace iwcli {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

struct Progress {
  int id = 0;
  std::vector<double> times;  // when each checkpoint was reached, s, in order
};

void quiet_sink(void*, int, uint64_t, const char*) {}

int usage() {
  std::fprintf(stderr,
               "usage: iwsim run SCENARIO [--seed N] [--no-noise] [--json] [--quiet] "
               "[--log FILE.csv] [--annex-c FILE] [--cycles N]\n"
               "  --cycles N: exactly N cycles, past the checkpoints and the time limit\n");
  return 2;
}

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
  if (argc != 2) {
    std::fprintf(stderr, "usage: iwsim params SCENARIO ROBOT_ID\n");
    return 2;
  }
  iws_error err;
  iwh_scenario* sc = iwh_scenario_load(argv[0], &err);
  if (!sc) {
    std::fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  char buf[8192];
  const int n = iwh_scenario_firmware_params(sc, std::atoi(argv[1]), buf, sizeof buf);
  iwh_scenario_destroy(sc);
  if (n < 0) {
    std::fprintf(stderr, "%s: no robot %s\n", argv[0], argv[1]);
    return 2;
  }
  std::printf("%s\n", buf);
  return 0;
}

int cmd_run(int argc, char** argv) {
  const char* path = nullptr;
  const char *log_path = nullptr, *annex_path = nullptr;
  bool json = false, quiet = false;
  iwh_run_options opts{0, 0, -1, 0, 0};
  long exact_cycles = -1;
  for (int i = 0; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--json")) json = true;
    else if (!std::strcmp(argv[i], "--quiet")) quiet = true;
    else if (!std::strcmp(argv[i], "--no-noise")) opts.noise = 0;
    else if (!std::strcmp(argv[i], "--log") && i + 1 < argc) log_path = argv[++i];
    else if (!std::strcmp(argv[i], "--cycles") && i + 1 < argc) exact_cycles = std::atol(argv[++i]);
    else if (!std::strcmp(argv[i], "--annex-c") && i + 1 < argc) annex_path = argv[++i];
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) {
      char* end = nullptr;
      opts.seed = std::strtoull(argv[++i], &end, 10);
      if (*end) return usage();
      opts.override_seed = 1;
    } else if (argv[i][0] != '-' && !path) path = argv[i];
    else return usage();
  }
  if (!path) return usage();
  iws_error err;
  iwh_scenario* sc = iwh_scenario_load(path, &err);
  if (!sc) {
    std::fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  iwh_sim* sim = iwh_scenario_start(sc, iwfw_table, iwfw_table_size, &opts, &err);
  if (!sim) {
    std::fprintf(stderr, "%s\n", err.message);
    iwh_scenario_destroy(sc);
    return 2;
  }
  if (quiet || json) iwh_sim_set_log(sim, quiet_sink, nullptr);
  const iws_world* world = iwh_sim_world(sim);
  const int ncp = iwh_scenario_checkpoint_count(sc);
  std::vector<Progress> robots;
  int ids[256];
  const int n = iws_world_robot_ids(world, ids, 256);
  for (int i = 0; i < n && i < 256; ++i) robots.push_back(Progress{ids[i], {}});
  const double dt = iws_world_get_def(world)->dt;
  const long limit = std::lround(iwh_scenario_time_limit(sc) / dt);
  long cycle = 0;
  std::FILE* log = log_path ? std::fopen(log_path, "w") : nullptr;
  std::FILE* annex = annex_path ? std::fopen(annex_path, "w") : nullptr;
  if ((log_path && !log) || (annex_path && !annex)) {
    std::fprintf(stderr, "%s: cannot write\n", log_path && !log ? log_path : annex_path);
    if (log) std::fclose(log);
    if (annex) std::fclose(annex);
    iwh_sim_destroy(sim);
    iwh_scenario_destroy(sc);
    return 2;
  }
  if (log) {
    log_header(log, world, ids, n);
    log_rows(log, world, ids, n, 0.0);
  }
  if (annex) {
    std::fprintf(annex, "V=[\n");
    annex_c_row(annex, world, ids[0], 0.0);
  }
  auto evaluate = [&](double t) {
    bool all = ncp > 0;
    for (Progress& p : robots) {
      const iws_robot_state* s = iws_world_robot_state(world, p.id);
      if (s->type == IWS_ROBOT_DOOR) continue;
      if ((int)p.times.size() < ncp) {
        const iwh_checkpoint c = iwh_scenario_checkpoint(sc, (int)p.times.size());
        if (std::hypot(s->x - c.x, s->y - c.y) <= c.radius) p.times.push_back(t);
      }
      all = all && (int)p.times.size() == ncp;
    }
    return all;
  };
  bool done = evaluate(0.0);
  if (exact_cycles >= 0) done = false;
  while ((exact_cycles >= 0 ? cycle < exact_cycles : !done && cycle < limit)) {
    iwh_scenario_script(sc, sim, iwh_sim_time_us(sim));
    if (iwh_sim_run(sim, 1) == 0) break;
    ++cycle;
    if (log) log_rows(log, world, ids, n, (double)cycle * dt);
    if (annex) annex_c_row(annex, world, ids[0], (double)cycle * dt);
    done = evaluate((double)cycle * dt);
  }
  if (log) std::fclose(log);
  if (annex) {
    std::fprintf(annex, "]\n");
    std::fclose(annex);
  }
  const uint64_t hash = iws_world_hash(world);
  const double t_end = (double)cycle * dt;
  const uint64_t seed = opts.override_seed ? opts.seed : iwh_scenario_seed(sc);
  const bool noise = opts.noise < 0 ? true : opts.noise == 1;
  Json j;
  j.begin_object().key("scenario").str(iwh_scenario_name(sc)).key("seed").integer((long long)seed);
  j.key("noise").boolean(noise && iws_world_get_def(world)->noise).key("time").num(t_end);
  j.key("cycles").integer(cycle).key("robots").begin_array();
  if (!json)
    std::printf("scenario %s, seed %llu: %.1f s simulated (%ld cycles)\n", iwh_scenario_name(sc),
                (unsigned long long)seed, t_end, cycle);
  for (const Progress& p : robots) {
    const iws_robot_state* s = iws_world_robot_state(world, p.id);
    const iws_robot_def* d = iws_world_robot_def(world, p.id);
    j.begin_object().key("id").integer(p.id).key("name").str(d->name);
    j.key("firmware").str(iwh_scenario_robot_firmware(sc, p.id));
    j.key("checkpoints").begin_array();
    for (double t : p.times) j.num(t);
    j.end_array().key("reached_all");
    if (s->type == IWS_ROBOT_DOOR) j.null();  // doors have no route
    else j.boolean(ncp > 0 && (int)p.times.size() == ncp);
    j.key("collisions").integer(s->collisions).key("path_length").num(s->path_length);
    j.key("final").begin_object().key("x").num(s->x).key("y").num(s->y);
    j.key("dir").num(s->dir * kDeg).end_object().end_object();
    if (!json) {
      std::printf("robot %d %-12s firmware %-9s checkpoints", p.id, d->name,
                  *iwh_scenario_robot_firmware(sc, p.id) ? iwh_scenario_robot_firmware(sc, p.id)
                                                         : "-");
      if (s->type == IWS_ROBOT_DOOR) std::printf(" -");  // doors have no route
      for (size_t k = 0; k < p.times.size(); ++k) std::printf(" %zu@%.1fs", k + 1, p.times[k]);
      if (s->type != IWS_ROBOT_DOOR && (int)p.times.size() < ncp)
        std::printf(" (%zu of %d)", p.times.size(), ncp);
      std::printf("  collisions %u  path %.2f m  final (%.2f, %.2f, %.1f deg)\n", s->collisions,
                  s->path_length, s->x, s->y, s->dir * kDeg);
    }
  }
  j.end_array().key("hash").hex64(hash).end_object();
  if (json) std::printf("%s\n", j.text().c_str());
  else std::printf("hash %016llx\n", (unsigned long long)hash);
  iwh_sim_destroy(sim);
  iwh_scenario_destroy(sc);
  return 0;
}

}  // namespace iwcli
