// SPDX-License-Identifier: MIT
// The referee's ways back (path_graph.hpp), built off the server's cycle and bounded. A graph
// depends only on the lab and the clearance; building one is O(corners^2) (0.9 s for the 394-wall
// generated world), so it is built on a thread of its own when a robot enters, and the cycle
// waits for it only if the robot asks for its way back before it is done (the result is the same
// either way: lockstep runs stay reproducible). Bounded against hostile registrations:
//   - robots of one size share a graph; at most kMaxCached graphs are kept for robots yet to
//     come, and a robot holds its own graph's reference, so memory follows the robots in the
//     world (bounded by the server's --max-agents) and the cache, not every size ever seen;
//   - at most kMaxCached graphs build at once: a flood of new sizes waits for the oldest;
//   - labs with more than kMaxCorners wall corners get no graph (every way back is unknown: the
//     score's way-back term counts 0), and say so once.
#pragma once
#include <future>
#include <map>
#include <memory>
#include <thread>
#include <vector>

#include "iwsim/iwsim.h"
#include "path_graph.hpp"

namespace iwsd {

class WayBacks {
 public:
  static constexpr int kMaxCorners = 4096;
  static constexpr int kMaxCached = 8;

  // The map's walls are copied here, on the caller's thread: builders read only the copy, so the
  // map may change or go while they run.
  explicit WayBacks(const iws_map* map);
  ~WayBacks();                            // waits for the builders
  WayBacks(const WayBacks&) = delete;
  WayBacks& operator=(const WayBacks&) = delete;

  // Robot `id` entered at `start` with this extent (m): its graph starts building now.
  void enter(int id, double clearance, Point start);
  // The length of robot id's way from p back to its start (m); +inf when there is none or the
  // lab has no graph. Waits for the graph if it is still being built.
  double distance(int id, Point p);
  void forget(int id);  // the robot left
  bool enabled() const { return enabled_; }
  size_t cached() const { return cache_.size(); }     // graphs kept for robots yet to come
  size_t builders() const { return builders_.size(); }  // threads not yet joined

 private:
  using Graph = std::shared_ptr<const PathGraph>;
  struct Robot {
    std::shared_future<Graph> graph;
    Point start{};
    bool has_field = false;
    PathGraph::Field field;
  };
  std::shared_future<Graph> graph_for(double clearance);

  struct MapDeleter {
    void operator()(iws_map* m) const { iws_map_destroy(m); }
  };
  std::unique_ptr<iws_map, MapDeleter> map_;  // the copy the builders read
  bool enabled_ = true;
  std::map<int, Robot> robots_;
  std::map<double, std::shared_future<Graph>> cache_;  // by clearance
  std::vector<double> cache_order_;                    // oldest first, for eviction
  struct Builder {
    std::thread thread;
    std::shared_future<Graph> done;
  };
  std::vector<Builder> builders_;  // at most kMaxCached at once; finished ones are joined
};

}  // namespace iwsd
