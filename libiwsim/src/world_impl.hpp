// SPDX-License-Identifier: MIT
// The world's layout. Model (fixed once built or added) and state (what a step changes) are kept
// apart: `RobotModel` and the static index are the model; `RobotState` and `WorldState` are the
// state, which is all that the hash and snapshots cover. `RobotScratch` is recomputed every step.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "big_alloc.hpp"
#include "iwgeom/geometry.hpp"
#include "lane_pool.hpp"
#include "iwsim/world.h"
#include "rng.hpp"
#include "sensor_scan.hpp"
#include "step_pool.hpp"
#include "spatial_index.hpp"

namespace iws {

// What the step reads of a robot's definition, copied compactly (the full iws_robot_def is 12 KB
// and lives in iws_world::defs, which the step does not touch).
struct RobotModel {
  int32_t id;
  iws_robot_type type;
  int32_t sensor_count;
  double width, height, com;  // m, m, fraction
  iws_body_shape shape;
  double max_speed;           // m/s
  double curve;               // acceleration curve
  iws_encoder_def encoder;
  iws_nav_def nav;
  double sense_radius;   // m: farthest a sensor of this robot can see from its centre
  // m: the first, smaller gathering radius of the step's sensor scan (== sense_radius: one pass).
  // A sensor whose nearest segment in it lies within near_radius - |mount| has its exact answer;
  // only the others are scanned again over sense_radius.
  double near_radius;
  double union_extent;   // m: largest side of the one box indexed around both bodies of a step
  size_t cells_bound;    // most grid cells one indexed box can overlap
  // The sensors (cones and output models, as columns), shared by every robot with the same
  // layout: owned by iws_world::lane_pool, slot lane_slot.
  const SensorLanes* lanes;
  uint32_t lane_slot;
};

// A robot's body at a pose, of its shape.
inline Obb body_at(double x, double y, double dir, double width, double height, double com,
                   iws_body_shape shape) {
  return shape == IWS_BODY_DISC ? Obb::disc(x, y, dir, width) : Obb::at(x, y, dir, width, height, com);
}

struct InboxEntry {
  int32_t from;
  uint16_t offset, length;
};

struct RobotState {
  iws_robot_state pub;          // the public view (pose, motors, readings, ...)
  Rng rng;                      // this robot's noise stream
  double wheel_travel[2];       // m, cumulative, left/right (encoders count this)
  double cmd_x, cmd_y, cmd_dir; // pose set for a Real robot
  int32_t has_cmd;
  int32_t held;                 // iws_world_hold: the body keeps its pose
  uint32_t say_length;          // bytes waiting to be said in the next step
  char say[IWS_MESSAGE_MAX_SEND];
};

// Messages received in the last step. Kept apart from RobotState so the step's passes over the
// robots stay in cache (an inbox is 3.6 KB).
struct Inbox {
  uint32_t count, bytes;
  char text[IWS_MESSAGE_MAX_RECEIVE];
  InboxEntry entries[IWS_MESSAGE_MAX_RECEIVE];
};

struct WorldState {
  uint64_t steps = 0;
  iws_world_counters counters{};
  BigVector<RobotState> robots;  // ascending id, parallel to iws_world::models
  std::vector<Inbox> inboxes;      // parallel to robots
  bool any_inbox = false;          // some inbox is not empty (skips clearing them all)
};

// A committed body as the sensor scan reads it, in two cache lines: its box first (the line most
// lookups stop at), then its outline: a rectangle's corners in order around it, or a disc.
struct alignas(64) BodyView {
  Aabb box;
  Vec ring[4];    // ring[k] to ring[(k + 1) % 4] is Obb::edge(k)
  Vec centre;
  double radius;  // > 0: a disc of this radius about centre
};

// What one step thread uses while it works on its robots: what a robot whose sensors are read
// might see (sized once to every static edge plus four per robot, the most one robot can gather),
// the visit stamps of the collision and sensor tests, and its share of the counters.
struct ThreadScratch {
  NearSet near;
  Stamps edge_seen, polygon_seen, robot_seen;
  uint64_t blocked_moves = 0, real_contacts = 0;
};

struct RobotScratch {
  Obb cur, next;
  double nx, ny, ndir;   // next pose
  double wheel_v[2];     // m/s, left/right wheel speeds of a driven robot this step
  int touch;  // IWS_CONTACT_* bits of the next body; 0: free
};

}  // namespace iws

struct iws_world {
  iws_world_def def;
  double width, height;                 // m
  std::vector<iws_beacon> beacons;
  std::vector<iws_target> targets;
  std::vector<std::vector<int32_t>> beacon_occluders;  // edges tall enough to hide each beacon
  iws::StaticIndex statics;
  iws::SenseIndex sensing;              // wall edges per cell within the farthest sensor's reach
  iws::SenseIndex near_sensing;         // the same within the largest first gathering radius
  double near_reach = -1;               // m: the largest near_radius the dynamic index is sized for
  std::vector<iws_robot_def> defs;      // ascending id: the definitions as added
  iws::LanePool lane_pool;              // the models' sensor layouts
  iws::BigVector<iws::RobotModel> models;  // parallel to defs: the step's compact copy
  std::vector<int32_t> ids;  // models[i].id, compactly: index_of searches it
  iws::WorldState state;

  // Per-step scratch, sized when robots are added (never inside a step).
  iws::BigVector<iws::RobotScratch> scratch;
  iws::DynamicIndex bodies;
  size_t body_items = 0, body_items_reserved = 0;  // list entries the bodies may need; reserved
  // scratch[i].next again, compactly, as the sensor scan reads it (it looks up every nearby body).
  iws::BigVector<iws::BodyView> views;
  // scratch[i].next holds each robot's body at its current pose (the last step's result). Any
  // change outside the step (add, remove, place, restore) clears it and the step rebuilds them.
  bool bodies_valid = false;
  std::vector<iws::Rng> sense_rngs;  // iws_world_sense: the noise streams as they were
  // Each step thread's scratch (one per iws_world_def.threads; the caller's thread is 0), sized
  // at creation. The pool runs the step's per-robot passes; it is null for one thread.
  std::vector<iws::ThreadScratch> per_thread;
  std::unique_ptr<iws::StepPool> pool;
  std::vector<int32_t> speakers;
  // The order the step's passes visit robots in (a permutation of their indexes, by where they
  // stand: see order_visits in world_step.cpp), and its counting sort's cell starts (one more
  // than the dynamic index's cells). Sized outside the step.
  std::vector<int32_t> visits, visit_cells;

  // iws_world_pose_is_free's index of the robots' bodies where they stand: cells of robot ids,
  // built on the first query after a change that moves bodies (a step, a pose set, a removal,
  // a restore, an index rebuild), then kept up by iws_world_add_robot, so placing n robots with
  // a check before each costs O(n) in all, not O(n^2).
  struct Placement {
    bool valid = false;
    iws::GridShape shape;
    struct Entry {
      int32_t id;
      iws::Aabb box;  // its body's box: most candidates stop here
    };
    std::vector<std::vector<Entry>> cells;
    iws::Stamps seen;
  };
  mutable Placement placement;

  int index_of(int id) const;  // -1 when absent
};
