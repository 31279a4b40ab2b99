// SPDX-License-Identifier: MIT
// Feasibility of a course: is there a collision-free way for a differential-drive body through
// its checkpoints in order? A hybrid A* over (x, y, heading): poses are continuous, the closed set
// is a lattice of `resolution` m cells and `headings` bins, moves are short forward and backward
// arcs and straight steps and turns in place, and every pose along every move is checked with a
// caller's test (iwsim feasible passes the library's iws_world_pose_is_free, so the footprint and
// the walls are exactly the simulation's). Resolution-complete only: "no path" means none on this
// lattice within the region, not a proof for every finer motion.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

namespace iwcli {

struct SearchPose {
  double x, y, dir;  // m, m, rad (world frame; the body's centre of movement)
};

struct SearchGoal {
  double x, y, radius;  // a checkpoint: reached when the centre is within radius (m)
};

struct SearchOptions {
  double resolution = 0.05;           // m: lattice cell
  int headings = 64;                  // heading bins over a turn
  double step = 0.10;                 // m: length of one forward or backward move
  double reverse_cost = 2.0;          // cost of a metre backwards, in metres forwards
  double turn_cost = 0.3;             // cost of a radian turned in place, in metres
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the region the centre stays in (m)
  uint64_t max_expansions = 1000000;  // beyond this the answer is "undecided"
  uint64_t max_states = 4000000;      // states kept (about 130 bytes each): beyond, "undecided"
};

enum class SearchResult { kFound, kNoPath, kUndecided, kStartBlocked };

struct SearchOutcome {
  SearchResult result = SearchResult::kNoPath;
  std::vector<SearchPose> path;  // kFound: start to the last checkpoint, one pose a move
  uint64_t expanded = 0;         // states taken from the open set
  double cost = 0;               // of the path found
};

// free(pose) answers whether the body is free of everything at that pose.
SearchOutcome search_course(const std::function<bool(const SearchPose&)>& free, SearchPose start,
                            const std::vector<SearchGoal>& goals, const SearchOptions& opts);

}  // namespace iwcli
