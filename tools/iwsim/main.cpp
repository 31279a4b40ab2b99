// SPDX-License-Identifier: MIT
// iwsim: the command line over libiwsim.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "commands.hpp"
#include "iwsim/iwsim.h"

namespace iwcli {
std::string maps_dir() {
  const char* env = std::getenv("IWSIM_MAPS");
  if (env && *env) return env;
  return IWSIM_DEFAULT_MAPS_DIR;
}
}  // namespace iwcli

static void usage(std::FILE* f) {
  std::fprintf(f,
               "usage: iwsim COMMAND ...\n"
               "  map check FILE...            load each file as what it is (lab, grid,\n"
               "                               parameters); exit 1 on any error\n"
               "  map info FILE [--json]       what a file holds\n"
               "  scenario info SCENARIO [--json]   its map, checkpoints and robots\n"
               "  trace --map MAP --robot ROBOT.xml [--pose X,Y,DIR] [--seed N] [--no-noise]\n"
               "        [--dt S] --actions FILE|-   one JSON object per step\n"
               "  bench [--json] [--case NAME] [--steps N]   speed of named cases\n"
               "  run SCENARIO [--seed N] [--no-noise] [--json] [--quiet]\n"
               "        [--log FILE.csv] [--annex-c FILE] [--cycles N] [--junit FILE.xml]\n"
               "        [--firmware-lib LIB.so]... [--fault SPEC]...\n"
               "        firmware and world in lockstep: checkpoints, collisions, path, final pose;\n"
               "        exit 0 every robot passed the scenario's <Pass>, 1 one failed, 2 bad input\n"
               "  params SCENARIO ROBOT_ID       the parameters that robot's firmware is given\n"
               "  feasible SCENARIO [--json] [--witness FILE.csv]   is there a collision-free way\n"
               "        of the robot's footprint through the checkpoints; exit 0 yes, 1 no\n"
               "  version                        (or --version)\n"
               "Each command takes --help.\n");
}

static int dispatch(int argc, char** argv) {
  if (argc < 2) {
    usage(stderr);
    return 2;
  }
  const char* cmd = argv[1];
  if (!std::strcmp(cmd, "map")) {
    if (argc >= 3 && !std::strcmp(argv[2], "check")) return iwcli::cmd_map_check(argc - 3, argv + 3);
    if (argc >= 3 && !std::strcmp(argv[2], "info")) return iwcli::cmd_map_info(argc - 3, argv + 3);
    const bool help = argc >= 3 && !std::strcmp(argv[2], "--help");
    std::fprintf(help ? stdout : stderr, "usage: iwsim map check FILE... | iwsim map info FILE [--json]\n");
    return help ? 0 : 2;
  }
  if (!std::strcmp(cmd, "scenario")) {
    if (argc >= 3 && !std::strcmp(argv[2], "info")) return iwcli::cmd_scenario_info(argc - 3, argv + 3);
    const bool help = argc >= 3 && !std::strcmp(argv[2], "--help");
    std::fprintf(help ? stdout : stderr, "usage: iwsim scenario info SCENARIO [--json]\n");
    return help ? 0 : 2;
  }
  if (!std::strcmp(cmd, "trace")) return iwcli::cmd_trace(argc - 2, argv + 2);
  if (!std::strcmp(cmd, "bench")) return iwcli::cmd_bench(argc - 2, argv + 2);
  if (!std::strcmp(cmd, "run")) return iwcli::cmd_run(argc - 2, argv + 2);
  if (!std::strcmp(cmd, "params")) return iwcli::cmd_params(argc - 2, argv + 2);
  if (!std::strcmp(cmd, "feasible")) return iwcli::cmd_feasible(argc - 2, argv + 2);
  if (!std::strcmp(cmd, "version") || !std::strcmp(cmd, "--version")) {
    std::printf("iwsim %s\n", iws_version());
    return 0;
  }
  if (!std::strcmp(cmd, "-h") || !std::strcmp(cmd, "--help") || !std::strcmp(cmd, "help")) {
    usage(stdout);
    return 0;
  }
  std::fprintf(stderr, "iwsim: unknown command '%s'\n", cmd);
  usage(stderr);
  return 2;
}

// An internal error (out of memory, a bug that throws) is exit 3, apart from bad input (2).
int main(int argc, char** argv) {
  try {
    return dispatch(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "iwsim: internal error: %s\n", e.what());
    return 3;
  }
}
