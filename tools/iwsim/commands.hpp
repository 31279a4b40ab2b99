// SPDX-License-Identifier: MIT
// The iwsim command line's sub-commands. Each takes its own arguments (after the command words)
// and returns the process exit code.
#pragma once
#include <string>

namespace iwcli {

int cmd_map_check(int argc, char** argv);
int cmd_map_info(int argc, char** argv);
int cmd_trace(int argc, char** argv);
int cmd_bench(int argc, char** argv);
int cmd_run(int argc, char** argv);
int cmd_params(int argc, char** argv);
int cmd_feasible(int argc, char** argv);
int cmd_scenario_info(int argc, char** argv);

// Where the project's maps are: $IWSIM_MAPS, else the source tree's maps/ folder.
std::string maps_dir();

}  // namespace iwcli
