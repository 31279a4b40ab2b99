/* SPDX-License-Identifier: MIT */
/* The slalom with `route` from a C-only program (no C++ compiler in its build), linked through
 * pkg-config or CMake against the static libraries. Prints the result line; exit 0 on a pass. */
#include <stdio.h>

#include "iwhal/scenario.h"

static void quiet(void* user, int robot_id, uint64_t t_us, const char* line) {
  (void)user, (void)robot_id, (void)t_us, (void)line;
}

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  iws_error err;
  iws_scenario* sc = iws_scenario_load(argv[1], &err);
  if (!sc) {
    fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  iwh_run* run = iwh_run_start(sc, NULL, &err);
  if (!run) {
    fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  iwh_sim_set_log(iwh_run_sim(run), quiet, NULL);
  iwh_run_to_end(run);
  const iwh_robot_result r = iwh_run_result(run, 0);
  printf("passed %d checkpoints %d collisions %u hash %016llx\n", r.passed, r.checkpoints,
         r.collisions, (unsigned long long)iws_world_hash(iwh_sim_world(iwh_run_sim(run))));
  const int passed = iwh_run_passed(run);
  iwh_run_destroy(run);
  iws_scenario_destroy(sc);
  return passed ? 0 : 1;
}
