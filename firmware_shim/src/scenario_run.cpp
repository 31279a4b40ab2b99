// SPDX-License-Identifier: MIT
// A scenario on the simulated backend: firmware attached by name, joystick scripts and declared
// faults applied as time passes, and each robot judged by the scenario's pass rule.
#include "iwhal/scenario.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

// "joystick, avoid, door": the registry's names, for a message.
std::string registered_names() {
  std::string names;
  for (int k = 0; k < iwh_firmware_count(); ++k) names += (k ? ", " : "") + std::string(iwh_firmware_name(k));
  return names.empty() ? std::string("none") : names;
}

struct Progress {
  int id = 0;
  bool door = false;
  std::vector<double> times;  // when each checkpoint was reached, s, in order
};

bool is_hal_fault(iws_fault_kind k) { return k >= IWS_FAULT_STUCK && k <= IWS_FAULT_WEAK_MOTOR; }

}  // namespace

struct iwh_run {
  const iws_scenario* sc = nullptr;
  iwh_sim* sim = nullptr;
  std::vector<Progress> robots;
  long cycles = 0, limit = 0;
  double dt = 0.1;
};

namespace {

void check_checkpoints(iwh_run* run, double t) {
  const int ncp = iws_scenario_checkpoint_count(run->sc);
  const iws_world* w = iwh_sim_world(run->sim);
  for (Progress& p : run->robots) {
    if (p.door || (int)p.times.size() >= ncp) continue;
    const iws_robot_state* s = iws_world_robot_state(w, p.id);
    if (!s) continue;
    const iws_checkpoint c = iws_scenario_checkpoint(run->sc, (int)p.times.size());
    if (std::hypot(s->x - c.x, s->y - c.y) <= c.radius) p.times.push_back(t);
  }
}

}  // namespace

extern "C" {

iwh_run_options iwh_run_options_default(void) { return iwh_run_options{0, 0, -1, 0, 0}; }

iwh_sim* iwh_scenario_start(const iws_scenario* sc, const iwh_run_options* opts, iws_error* err) {
  if (!sc) {
    iws_error_set(err, IWS_ERR_ARGUMENT, "iwh_scenario_start: NULL scenario");
    return nullptr;
  }
  iws_scenario_world_options wo{0, 0, -1, 0};
  if (opts) wo = iws_scenario_world_options{opts->override_seed, opts->seed, opts->noise, opts->max_robots};
  iws_world* world = nullptr;
  if (iws_scenario_create_world(sc, &wo, &world, err) != IWS_OK) return nullptr;
  iwh_sim* sim = iwh_sim_create(world, err);
  if (!sim) {
    iws_world_destroy(world);
    return nullptr;
  }
  for (int i = 0; i < iws_scenario_robot_count(sc); ++i) {
    const int id = iws_scenario_robot_id(sc, i);
    const char* name = iws_scenario_robot_firmware(sc, id);
    if (!*name || (opts && opts->external_robot == id)) continue;
    iwh_firmware_main fw = iwh_firmware_find(name);
    if (!fw) {
      iws_error_set(err, IWS_ERR_VALUE,
                    "%s: robot %d: no firmware named \"%s\" (registered: %s; nor a symbol of a "
                    "--firmware-lib)",
                    iws_scenario_robot_firmware_at(sc, id), id, name, registered_names().c_str());
      iwh_sim_destroy(sim);
      return nullptr;
    }
    char params[8192];
    const bool fits = iws_scenario_firmware_params(sc, id, params, sizeof params) >= 0;
    if (!fits) iws_error_set(err, IWS_ERR_LIMIT, "robot %d: its firmware parameters are over %zu bytes", id,
                             sizeof params);
    if (!fits || iwh_sim_attach(sim, id, fw, params, err) != IWS_OK) {
      iwh_sim_destroy(sim);
      return nullptr;
    }
  }
  return sim;
}

void iwh_scenario_script(const iws_scenario* sc, iwh_sim* sim, uint64_t t_us) {
  if (!sc || !sim) return;
  // The latest event at or before t wins; a robot with no event yet keeps what a test set.
  for (int i = 0; i < iws_scenario_robot_count(sc); ++i) {
    const int id = iws_scenario_robot_id(sc, i);
    float x, y;
    if (iws_scenario_joystick(sc, id, t_us, &x, &y)) iwh_sim_set_joystick(sim, id, x, y);
  }
  const int nf = iws_scenario_fault_count(sc);
  if (!nf) return;
  const double t = (double)t_us * 1e-6;
  // Every channel and wheel a fault names is set afresh: cleared, then each fault active now,
  // in declaration order (a later one wins where two overlap).
  for (int k = 0; k < nf; ++k) {
    const iws_fault f = iws_scenario_fault(sc, k);
    if (!is_hal_fault(f.kind)) continue;
    if (f.kind <= IWS_FAULT_NOISE) iwh_sim_fault(sim, f.robot, f.channel, IWH_FAULT_NONE, 0);
    else iwh_sim_wheel_fault(sim, f.robot, f.channel, IWH_FAULT_NONE, 0);
  }
  for (int k = 0; k < nf; ++k) {
    const iws_fault f = iws_scenario_fault(sc, k);
    if (!is_hal_fault(f.kind) || !(f.from <= t && t < f.to)) continue;
    if (f.kind <= IWS_FAULT_NOISE)
      iwh_sim_fault(sim, f.robot, f.channel, (iwh_fault)f.kind, (int32_t)std::lround(f.value));
    else iwh_sim_wheel_fault(sim, f.robot, f.channel, (iwh_fault)f.kind, f.value);
  }
}

iwh_run* iwh_run_start(const iws_scenario* sc, const iwh_run_options* opts, iws_error* err) {
  iwh_sim* sim = iwh_scenario_start(sc, opts, err);
  if (!sim) return nullptr;
  iwh_run* run = new iwh_run();
  run->sc = sc;
  run->sim = sim;
  const iws_world* w = iwh_sim_world(sim);
  const int n = iws_world_robot_count(w);
  std::vector<int> ids((size_t)(n > 0 ? n : 1));
  const int got = iws_world_robot_ids(w, ids.data(), n);
  for (int i = 0; i < got; ++i) {
    Progress p;
    p.id = ids[(size_t)i];
    p.door = iws_world_robot_state(w, p.id)->type == IWS_ROBOT_DOOR;
    run->robots.push_back(p);
  }
  run->dt = iws_world_get_def(w)->dt;
  run->limit = std::lround(iws_scenario_time_limit(sc) / run->dt);
  check_checkpoints(run, 0.0);
  return run;
}

void iwh_run_destroy(iwh_run* run) {
  if (!run) return;
  iwh_sim_destroy(run->sim);
  delete run;
}

iwh_sim* iwh_run_sim(iwh_run* run) { return run ? run->sim : nullptr; }
long iwh_run_cycles(const iwh_run* run) { return run ? run->cycles : 0; }
double iwh_run_time(const iwh_run* run) { return run ? (double)run->cycles * run->dt : 0; }

int iwh_run_cycle(iwh_run* run) {
  if (!run) return 0;
  iwh_scenario_script(run->sc, run->sim, iwh_sim_time_us(run->sim));
  if (iwh_sim_run(run->sim, 1) == 0) return 0;
  ++run->cycles;
  check_checkpoints(run, (double)run->cycles * run->dt);
  return 1;
}

int iwh_run_finished(const iwh_run* run) {
  if (!run) return 1;
  if (run->cycles >= run->limit) return 1;
  const int ncp = iws_scenario_checkpoint_count(run->sc);
  if (ncp == 0) return 0;  // nothing to reach: the run lasts its time limit
  for (const Progress& p : run->robots)
    if (!p.door && (int)p.times.size() < ncp) return 0;
  return 1;
}

long iwh_run_to_end(iwh_run* run) {
  const long start = iwh_run_cycles(run);
  while (!iwh_run_finished(run))
    if (!iwh_run_cycle(run)) break;
  return iwh_run_cycles(run) - start;
}

int iwh_run_robot_count(const iwh_run* run) { return run ? (int)run->robots.size() : 0; }

iwh_robot_result iwh_run_result(const iwh_run* run, int i) {
  iwh_robot_result r;
  std::memset(&r, 0, sizeof r);
  if (!run || i < 0 || i >= (int)run->robots.size()) return r;
  const Progress& p = run->robots[(size_t)i];
  const iws_robot_state* s = iws_world_robot_state(iwh_sim_world(run->sim), p.id);
  const iws_pass_rule rule = iws_scenario_pass_rule(run->sc, p.id);
  r.robot_id = p.id;
  r.is_door = p.door;
  r.checkpoints = (int)p.times.size();
  r.checkpoint_total = iws_scenario_checkpoint_count(run->sc);
  r.last_checkpoint = r.checkpoints == r.checkpoint_total && r.checkpoints ? p.times.back() : -1;
  if (s) {
    r.collisions = s->collisions;
    r.path_length = s->path_length;
    r.x = s->x, r.y = s->y, r.dir = s->dir;
  }
  r.passed = 1;
  if (!s) {
    r.passed = 0;
    std::snprintf(r.reason, sizeof r.reason, "the robot left the world");
  } else if (!p.door && rule.reach_all && r.checkpoints < r.checkpoint_total) {
    r.passed = 0;
    std::snprintf(r.reason, sizeof r.reason, "reached %d of %d checkpoints in %.1f s", r.checkpoints,
                  r.checkpoint_total, iwh_run_time(run));
  } else if (!p.door && rule.reach_all && r.checkpoint_total && r.last_checkpoint > rule.within) {
    r.passed = 0;
    std::snprintf(r.reason, sizeof r.reason, "reached the last checkpoint at %.1f s, after Within=%g s",
                  r.last_checkpoint, rule.within);
  }
  if (s && (long long)s->collisions > rule.max_collisions) {
    const size_t used = std::strlen(r.reason);
    std::snprintf(r.reason + used, sizeof r.reason - used, "%s%u collisions, over MaxCollisions=%d",
                  used ? "; " : "", s->collisions, rule.max_collisions);
    r.passed = 0;
  }
  return r;
}

double iwh_run_checkpoint_time(const iwh_run* run, int i, int k) {
  if (!run || i < 0 || i >= (int)run->robots.size()) return -1;
  const Progress& p = run->robots[(size_t)i];
  return k >= 0 && k < (int)p.times.size() ? p.times[(size_t)k] : -1;
}

int iwh_run_passed(const iwh_run* run) {
  for (int i = 0; i < iwh_run_robot_count(run); ++i)
    if (!iwh_run_result(run, i).passed) return 0;
  return run != nullptr;
}

}  // extern "C"
