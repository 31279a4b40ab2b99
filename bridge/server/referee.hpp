// SPDX-License-Identifier: MIT
// Ciber-Rato's competitive referee: each robot's state (Stopped, Running, Returning, Finished),
// its score, arrival and returning times, collision count and visited targets, as the
// Ciber-Rato server computes them for its Score sensor and its viewers (CIBERRATO-PROTOCOL.md
// sections 4.4 and 6.5, and the score rules below, read from the simulator's competitive scorer).
//
// The score counts down; lower is better:
//   - it starts at 100 * (1 + targets): 100 per target to visit, 100 for coming back;
//   - each new collision (a rising edge of the collision flag) adds CollisionWallPenalty for a
//     wall and CollisionRobotPenalty for a robot (both, if both were hit); a robot that was not
//     trying to move is not to blame for a robot's running into it;
//   - the visiting LED on inside an unvisited target (the whole robot within its radius) marks it
//     visited and takes 100 off; on outside every target it adds 5;
//   - the returning LED on inside a target with every target visited takes 100 off and starts the
//     return: from then the score is the penalties plus 100 * (the way back to the start now) /
//     (the way back when the return began), down to 0 at the start (PathGraph's distance);
//   - the end LED finishes the robot: inside a target with every target visited, the way-back term
//     is frozen at 100; returning, at what it is then. A robot still returning when the time runs
//     out gets 15 more.
// The score, the times and the visited targets change only while the simulation runs; a finished
// robot's stay as they were. A robot that leaves the world is forgotten.
//
// State: Running until the end LED (Finished) or the returning LED (Returning when inside a
// target with every target visited, otherwise Finished); Returning until the end LED. Every robot
// is Stopped while the simulation is stopped and resumes its state when it runs again. A finished
// robot is held where it is (iws_world_hold), as Ciber-Rato's are.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "iwsim/iwsim.h"
#include "path_graph.hpp"
#include "way_backs.hpp"

namespace iwsd {

enum class Phase { Stopped, Running, Returning, Finished };
const char* phase_name(Phase p);  // as Ciber-Rato spells it in the viewer's <Robot State="...">

// LED bits, as Actions carry them (messages.hpp).
constexpr int kEndLed = 1, kReturningLed = 2, kVisitingLed = 4;

// Ciber-Rato's collision flags of a robot's last step (CIBERRATO-PROTOCOL.md 6.3): a wall
// contact, and a robot contact only while it was moving (v != 0).
struct CiberContact {
  bool wall = false, body = false;
  bool any() const { return wall || body; }
};
CiberContact ciber_contact(const iws_robot_state& s);

// Robot `id`'s state as Ciber-Rato would flag its collision (`id` must be in the world): the
// world's own when the two agree, else a copy in *scratch. The world flags both bodies of a
// contact. Ciber-Rato flags a robot only when it is moving towards the other: the other's centre
// lies ahead of it (within 90 degrees of its heading) when it goes forward, behind it when it
// backs, and never when it stands or turns in place. Here the body contact stays only if some
// robot within touching reach (both extents and a step of each at full speed) lies that way;
// `collision` follows.
const iws_robot_state* ciber_view(const iws_world* world, int id, iws_robot_state* scratch);

// ciber_view over a cycle: each robot in a body contact is tested against the others once per
// world step, however many readers (its Measures, every viewer's status, the referee) ask.
class CiberViews {
 public:
  // As ciber_view(world, id, scratch).
  const iws_robot_state* view(const iws_world* world, int id, iws_robot_state* scratch);

 private:
  struct Body {
    double x, y, extent, max_speed;  // m, m, m, m/s
    int toward;                      // 1 moving towards a body, 0 not, -1 not asked yet
  };
  uint64_t steps_ = UINT64_MAX;  // the world's step counter when the copies were made
  std::vector<int> ids_;         // the world's robots then, ascending
  std::vector<Body> bodies_;     // theirs, in the same order
};

struct Standing {
  Phase phase = Phase::Stopped;
  Phase resume = Phase::Running;  // the phase a stopped robot takes again
  int score = 0;
  int penalties = 0;
  int arrival_time = 0;    // the last cycle with no target visited yet
  int returning_time = 0;  // cycles since the return began
  int return_start = 0;
  uint32_t collisions = 0;
  bool collided = false;   // the collision flag of the last scored cycle
  std::string visited;     // '0' or '1' per lab target (the VisitedMask)
  double way_back_at_start = 0;  // m: the way back to the start when the return began
  Point start{};
  double radius = 0;       // m: the robot's extent around its pose (for "inside a target")
};

class Referee {
 public:
  Referee(const iws_map* map, const iws_params& params) : map_(map), params_(params), ways_(map) {}

  // Robots that appeared in the world enter (their start: where they are now; score 100 * (1 +
  // targets)); robots that left are forgotten. Call before each cycle's step.
  void sync(const iws_world* world);

  // A cycle the world has just stepped (simulation running). leds: the robot's LEDs now;
  // returning_heard: its Actions of this cycle named the returning LED. time: the cycle number;
  // sim_time: the parameters' SimTime (0: untimed).
  void score(const iws_world* world, int id, int leds, bool returning_heard, int time, int sim_time);

  // After the cycle's Measures and status went out: the phase transitions, from the LEDs and
  // whether the simulation runs. Holds a robot that has just finished.
  void update_phase(iws_world* world, int id, int leds, bool sim_running);

  // The robot's standing, or null; valid until the next sync.
  const Standing* standing(int id) const;

  // ciber_view, kept for the cycle (CiberViews): what the referee scores by, and what the server
  // tells the robot and the viewers.
  const iws_robot_state* ciber_view(const iws_world* world, int id, iws_robot_state* scratch) {
    return views_.view(world, id, scratch);
  }

 private:
  int target_at(const Standing& s, double x, double y) const;  // first target holding it, or -1
  bool all_visited(const Standing& s) const;
  double way_back(int id, double x, double y);

  Standing* find(int id);

  const iws_map* map_;
  iws_params params_;
  // The robots in ascending id order, and their standings in the same order: flat, since every
  // robot's is looked up several times a cycle.
  std::vector<int> ids_;
  std::vector<Standing> standings_;
  WayBacks ways_;  // per robot: the way back to its start, built off the cycle
  CiberViews views_;
};

}  // namespace iwsd
