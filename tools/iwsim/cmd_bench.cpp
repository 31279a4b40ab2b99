// SPDX-License-Identifier: MIT
// iwsim bench: steps per second of named cases. Figures, not tests: the machine is shared, so a
// calibration kernel is timed in the same run for comparison between runs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cases.hpp"
#include "commands.hpp"
#include "iwhal/scenario.h"
#include "json.hpp"
#include "options.hpp"

namespace iwcli {
namespace {

using Clock = std::chrono::steady_clock;
constexpr long kChunks = 10;  // the timed run's parts

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// A fixed floating-point kernel (sin, cos, sqrt): ns per iteration on this machine, now.
double calibrate() {
  volatile double sink = 0;
  double x = 0.1;
  const int n = 2000000;
  auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    x = std::sin(x) + std::cos(x * 0.5) + std::sqrt(x * x + 1.0) * 1e-3;
  }
  sink = x;
  (void)sink;
  return seconds_since(t0) * 1e9 / n;
}

void quiet(void*, int, uint64_t, const char*) {}

// The avoid firmware and the world in lockstep: the slalom scenario, run past its goal (the
// firmware keeps running its loop while holding still).
bool slalom_fw(long cycles, double* seconds, uint64_t* hash, std::string* err) {
  iws_error e;
  const std::string path = maps_dir() + "/scenarios/liacc_slalom.xml";
  iws_scenario* sc = iws_scenario_load(path.c_str(), &e);
  iwh_sim* sim = sc ? iwh_scenario_start(sc, nullptr, &e) : nullptr;
  if (!sim) {
    *err = e.message;
    iws_scenario_destroy(sc);
    return false;
  }
  iwh_sim_set_log(sim, quiet, nullptr);
  auto t0 = Clock::now();
  iwh_sim_run(sim, (int)cycles);
  *seconds = seconds_since(t0);
  *hash = iws_world_hash(iwh_sim_world(sim));
  iwh_sim_destroy(sim);
  iws_scenario_destroy(sc);
  return true;
}

long default_steps(const std::string& name) {
  if (name == "slalom-fw") return 200000;
  if (name == "liacc-1") return 400000;
  if (name == "crowd-100") return 20000;
  if (name == "crowd-10k") return 200;
  if (name == "crowd-100k") return 20;
  return 2000;
}

}  // namespace

int cmd_bench(int argc, char** argv) {
  Args args("iwsim bench",
            "usage: iwsim bench [--json] [--case NAME]... [--steps N] [--threads T]\n"
            "  the speed of named cases (a benchmark: figures, no pass or fail)\n"
            "cases: liacc-1 crowd-100 crowd-1000 slalom-fw (the default: all four)\n"
            "       crowd-10k crowd-100k (only when named: 0.25 and 2.5 GB of memory)\n",
            {{"json", false}, {"case", true}, {"steps", true}, {"threads", true}});
  if (!args.parse(argc, argv)) return args.exit_code();
  if (!args.positional().empty()) return args.fail("unexpected argument '%s'", args.positional()[0]);
  const bool json = args.has("json");
  long long steps_ll = 0;
  long long threads_ll = 1;
  if (!args.integer("steps", 1, 1000000000LL, &steps_ll) ||
      !args.integer("threads", 1, IWS_MAX_THREADS, &threads_ll))
    return 2;
  const int threads = (int)threads_ll;
  const long steps_override = (long)steps_ll;
  std::vector<std::string> names;
  for (const char* c : args.values("case")) names.push_back(c);
  if (names.empty()) {
    names = case_names();
    names.push_back("slalom-fw");
  }
  const double calib = calibrate();
  Json out;
  out.begin_object().key("calibration_ns").num(calib).key("cases").begin_array();
  if (!json) std::printf("calibration kernel: %.1f ns/iteration\n", calib);
  for (const std::string& name : names) {
    if (name == "slalom-fw") {
      const long cycles = steps_override > 0 ? steps_override : default_steps(name);
      double secs = 0;
      uint64_t hash = 0;
      std::string err;
      if (!slalom_fw(cycles, &secs, &hash, &err)) {
        std::fprintf(stderr, "iwsim bench: %s\n", err.c_str());
        return 2;
      }
      const double cps = cycles / secs;
      out.begin_object().key("case").str(name).key("robots").integer(1);
      out.key("steps").integer(cycles).key("seconds").num(secs).key("steps_per_second").num(cps);
      out.key("times_real_time").num(cps * 0.1).key("robot_steps_per_second").num(cps);
      out.key("hash").hex64(hash).end_object();
      if (!json)
        std::printf("%-11s %5d robots %8ld cycles %8.3f s %12.0f cycles/s %9.0fx real time  "
                    "hash %016llx\n",
                    name.c_str(), 1, cycles, secs, cps, cps * 0.1, (unsigned long long)hash);
      continue;
    }
    Case c;
    std::string err;
    const auto built0 = Clock::now();
    if (!build_case(name, maps_dir(), 1, &c, &err, threads)) {
      std::fprintf(stderr, "iwsim bench: %s\n", err.c_str());
      return 2;
    }
    const double build_secs = seconds_since(built0);  // the map, and each chair checked and added
    const long steps = steps_override > 0 ? steps_override : default_steps(name);
    const double dt = iws_world_get_def(c.world)->dt;
    for (long s = 0; s < steps / 20; ++s) {  // warm-up, excluded from the timing
      wander(c.world, c.ids);
      iws_world_step(c.world);
    }
    // Timed in ten chunks as well as whole: on a shared machine a neighbour only ever slows a
    // chunk down, so the fastest chunk is the best estimate of the code's own speed, the median
    // a typical one, and the whole run what this run got.
    std::vector<double> chunk_rates;
    double secs = 0;
    for (long done = 0, k = 0; done < steps; ++k) {
      const long n = (steps - done) / (kChunks - k);
      auto t0 = Clock::now();
      for (long s = 0; s < n; ++s) {
        wander(c.world, c.ids);
        iws_world_step(c.world);
      }
      const double t = seconds_since(t0);
      secs += t;
      done += n;
      if (n > 0) chunk_rates.push_back(n / t);
    }
    std::sort(chunk_rates.begin(), chunk_rates.end());
    const double sps = steps / secs;
    const double best = chunk_rates.back(), median = chunk_rates[chunk_rates.size() / 2];
    const uint64_t hash = iws_world_hash(c.world);
    const iws_world_counters k = iws_world_get_counters(c.world);
    out.begin_object().key("case").str(name).key("robots").integer((long long)c.ids.size());
    out.key("threads").integer(threads).key("steps").integer(steps).key("seconds").num(secs).key("steps_per_second").num(sps);
    out.key("times_real_time").num(sps * dt);
    out.key("robot_steps_per_second").num(sps * (double)c.ids.size());
    out.key("best_chunk_steps_per_second").num(best).key("median_chunk_steps_per_second").num(median);
    out.key("blocked_moves").integer((long long)k.blocked_moves).key("build_seconds").num(build_secs);
    out.key("hash").hex64(hash).end_object();
    if (!json)
      std::printf("%-11s %5zu robots %8ld steps %8.3f s %12.0f steps/s %10.0fx real time  "
                  "hash %016llx  (chunks: best %.0f, median %.0f steps/s; built in %.2f s)\n",
                  name.c_str(), c.ids.size(), steps, secs, sps, sps * dt,
                  (unsigned long long)hash, best, median, build_secs);
  }
  out.end_array().end_object();
  if (json) std::printf("%s\n", out.text().c_str());
  return 0;
}

}  // namespace iwcli
