// SPDX-License-Identifier: MIT
// iwsim feasible: is there a collision-free way for a scenario's robot through its checkpoints?
// The robot is taken out of the scenario's world and its body is tried at poses along short moves
// with the library's own iws_world_pose_is_free (walls, obstacles, the lab's limits and the other
// robots where they start), so a path found is one the simulation accepts.
#include <cmath>
#include <cstdio>
#include <vector>

#include "commands.hpp"
#include "iwsim/iwsim.h"
#include "iwsim/scenario.h"
#include "json.hpp"
#include "options.hpp"
#include "path_search.hpp"

namespace iwcli {
namespace {

const char kUsage[] =
    "usage: iwsim feasible SCENARIO [--robot ID] [--resolution M] [--headings N] [--margin M]\n"
    "        [--max-expansions N] [--json] [--witness FILE.csv]\n"
    "  searches (x, y, heading) for a collision-free way of the robot's true footprint from its\n"
    "  start through every checkpoint in order, with the library's collision test. The centre\n"
    "  stays within --margin m (default 2) of the box around the start and the checkpoints.\n"
    "  Defaults: the first robot, 0.05 m cells, 64 headings, 1000000 expansions; at most\n"
    "  4000000 states are kept (about 500 MB), past which the answer is undecided.\n"
    "  exit 0 a path exists (the witness), 1 none on this lattice, 2 bad input, 3 undecided\n"
    "  (the expansion limit was reached)\n";

const char* result_name(SearchResult r) {
  switch (r) {
    case SearchResult::kFound: return "found";
    case SearchResult::kNoPath: return "no_path";
    case SearchResult::kUndecided: return "undecided";
    case SearchResult::kStartBlocked: return "start_blocked";
  }
  return "?";
}

struct Owned {
  iws_scenario* sc = nullptr;
  iws_world* world = nullptr;
  ~Owned() {
    iws_world_destroy(world);
    iws_scenario_destroy(sc);
  }
};

}  // namespace

int cmd_feasible(int argc, char** argv) {
  Args args("iwsim feasible", kUsage,
            {{"robot", true}, {"resolution", true}, {"headings", true}, {"margin", true},
             {"max-expansions", true}, {"json", false}, {"witness", true}});
  if (!args.parse(argc, argv)) return args.exit_code();
  if (args.positional().size() != 1)
    return args.fail(args.positional().empty() ? "needs a SCENARIO" : "one SCENARIO at a time");
  const char* path = args.positional()[0];
  SearchOptions o;
  long long robot = 0, headings = o.headings, max_exp = (long long)o.max_expansions;
  double margin = 2.0;
  if (!args.integer("robot", 1, 2147483647LL, &robot) ||
      !args.real("resolution", 0.005, 1.0, &o.resolution) ||
      !args.integer("headings", 8, 360, &headings) || !args.real("margin", 0.0, 100.0, &margin) ||
      !args.integer("max-expansions", 1, 100000000LL, &max_exp))
    return 2;
  o.headings = (int)headings;
  o.max_expansions = (uint64_t)max_exp;
  o.step = 2 * o.resolution;

  Owned own;
  iws_error err;
  own.sc = iws_scenario_load(path, &err);
  if (!own.sc) {
    std::fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  if (iws_scenario_robot_count(own.sc) == 0) {
    std::fprintf(stderr, "%s: the scenario has no robot\n", path);
    return 2;
  }
  const int id = robot ? (int)robot : iws_scenario_robot_id(own.sc, 0);
  if (iws_scenario_create_world(own.sc, nullptr, &own.world, &err) != IWS_OK) {
    std::fprintf(stderr, "%s: %s\n", path, err.message);
    return 2;
  }
  const iws_robot_def* in_world = iws_world_robot_def(own.world, id);
  if (!in_world) {
    std::fprintf(stderr, "%s: no robot %d\n", path, id);
    return 2;
  }
  const iws_robot_def def = *in_world;  // a copy: removing the robot frees the world's
  iws_world_remove_robot(own.world, id);

  std::vector<SearchGoal> goals;
  const int n = iws_scenario_checkpoint_count(own.sc);
  double bx0 = def.x, by0 = def.y, bx1 = def.x, by1 = def.y;
  for (int i = 0; i < n; ++i) {
    const iws_checkpoint c = iws_scenario_checkpoint(own.sc, i);
    goals.push_back({c.x, c.y, c.radius});
    bx0 = std::fmin(bx0, c.x), by0 = std::fmin(by0, c.y);
    bx1 = std::fmax(bx1, c.x), by1 = std::fmax(by1, c.y);
  }
  const iws_map* map = iws_scenario_map(own.sc);
  o.x0 = std::fmax(0.0, bx0 - margin), o.y0 = std::fmax(0.0, by0 - margin);
  o.x1 = std::fmin(iws_map_width(map), bx1 + margin);
  o.y1 = std::fmin(iws_map_height(map), by1 + margin);
  if ((o.x1 - o.x0) / o.resolution * ((o.y1 - o.y0) / o.resolution) > 1e9)
    return args.fail("the region is over 1e9 cells: a larger --resolution or a smaller --margin");

  const iws_world* w = own.world;
  auto is_free = [w, &def](const SearchPose& p) {
    return iws_world_pose_is_free(w, &def, p.x, p.y, p.dir) == 1;
  };
  const SearchOutcome r = search_course(is_free, {def.x, def.y, def.dir}, goals, o);

  double length = 0;
  for (size_t i = 1; i < r.path.size(); ++i)
    length += std::hypot(r.path[i].x - r.path[i - 1].x, r.path[i].y - r.path[i - 1].y);
  if (const char* wpath = args.value("witness")) {
    std::FILE* f = std::fopen(wpath, "w");
    if (!f) {
      std::fprintf(stderr, "iwsim feasible: --witness %s: cannot write\n", wpath);
      return 2;
    }
    std::fprintf(f, "x,y,dir\n");
    for (const SearchPose& p : r.path) std::fprintf(f, "%.17g,%.17g,%.17g\n", p.x, p.y, p.dir);
    std::fclose(f);
  }
  if (args.has("json")) {
    Json j;
    j.begin_object().key("scenario").str(path).key("robot").integer(id);
    j.key("result").str(result_name(r.result));
    j.key("feasible");
    if (r.result == SearchResult::kUndecided) j.null();
    else j.boolean(r.result == SearchResult::kFound);
    j.key("expanded").integer((long long)r.expanded).key("cost").num(r.cost);
    j.key("length").num(length).key("resolution").num(o.resolution);
    j.key("headings").integer(o.headings);
    j.key("region").begin_array().num(o.x0).num(o.y0).num(o.x1).num(o.y1).end_array();
    j.key("path").begin_array();
    for (const SearchPose& p : r.path) j.begin_array().num(p.x).num(p.y).num(p.dir).end_array();
    j.end_array().end_object();
    std::printf("%s\n", j.text().c_str());
  } else {
    switch (r.result) {
      case SearchResult::kFound:
        std::printf("%s: feasible: a way of %.2f m through %d checkpoint(s) (%llu states)\n", path,
                    length, n, (unsigned long long)r.expanded);
        break;
      case SearchResult::kNoPath:
        std::printf("%s: infeasible: no way through at %.3g m and %d headings within the region "
                    "(%llu states)\n", path, o.resolution, o.headings,
                    (unsigned long long)r.expanded);
        break;
      case SearchResult::kStartBlocked:
        std::printf("%s: infeasible: robot %d's start pose touches something\n", path, id);
        break;
      case SearchResult::kUndecided:
        std::printf("%s: undecided: %llu states expanded without an answer (--max-expansions)\n",
                    path, (unsigned long long)r.expanded);
        break;
    }
  }
  switch (r.result) {
    case SearchResult::kFound: return 0;
    case SearchResult::kUndecided: return 3;
    default: return 1;
  }
}

}  // namespace iwcli
