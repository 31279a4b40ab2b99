// SPDX-License-Identifier: MIT
#include "way_backs.hpp"

#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <limits>

namespace iwsd {

WayBacks::WayBacks(const iws_map* map) {
  int corners = 0;
  for (int i = 0; i < iws_map_wall_count(map); ++i) corners += iws_map_wall(map, i, nullptr, nullptr, 0);
  if (corners > kMaxCorners) {
    enabled_ = false;
    std::fprintf(stderr, "iwsimd: the lab has %d wall corners, over %d: no way-back graph (the "
                         "score's way-back term counts 0)\n", corners, kMaxCorners);
    return;
  }
  // A graph reads the lab's size and walls only.
  iws_error err;
  map_.reset(iws_map_create(iws_map_name(map), iws_map_width(map), iws_map_height(map), &err));
  std::vector<iws_vec2> pts;
  for (int i = 0; map_ && i < iws_map_wall_count(map); ++i) {
    double h = 0;
    pts.resize((size_t)iws_map_wall(map, i, &h, nullptr, 0));
    iws_map_wall(map, i, &h, pts.data(), (int)pts.size());
    if (iws_map_add_wall(map_.get(), h, pts.data(), (int)pts.size(), &err) != IWS_OK) map_.reset();
  }
  enabled_ = map_ != nullptr;
}

WayBacks::~WayBacks() {
  for (Builder& b : builders_) b.thread.join();
}

std::shared_future<WayBacks::Graph> WayBacks::graph_for(double clearance) {
  const double c = clearance;
  auto it = cache_.find(c);
  if (it != cache_.end()) return it->second;
  // A packaged task's future does not wait in its destructor (std::async's would): dropping a
  // graph nobody needs never stalls the cycle. The thread is joined when the referee goes.
  // Finished builders are joined; with kMaxCached still building, the oldest is waited for, so a
  // flood of new sizes costs time, never unbounded threads.
  for (size_t i = 0; i < builders_.size();) {
    const bool done = builders_[i].done.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
    if (done || (i == 0 && (int)builders_.size() >= kMaxCached)) {
      builders_[i].thread.join();
      builders_.erase(builders_.begin() + (long)i);
    } else {
      ++i;
    }
  }
  std::packaged_task<Graph()> build([map = map_.get(), c] { return std::make_shared<const PathGraph>(map, c); });
  std::shared_future<Graph> f = build.get_future().share();
  // The builder takes no signals: SIGTERM must reach the server's own thread, whose poll it
  // interrupts (a thread inherits the signal mask it is created with).
  sigset_t all, old;
  sigfillset(&all);
  pthread_sigmask(SIG_BLOCK, &all, &old);
  builders_.push_back(Builder{std::thread(std::move(build)), f});
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  if ((int)cache_order_.size() >= kMaxCached) {
    cache_.erase(cache_order_.front());
    cache_order_.erase(cache_order_.begin());
  }
  cache_.emplace(c, f);
  cache_order_.push_back(c);
  return f;
}

void WayBacks::enter(int id, double clearance, Point start) {
  if (!enabled_) return;
  Robot r;
  r.graph = graph_for(clearance);
  r.start = start;
  robots_[id] = std::move(r);
}

double WayBacks::distance(int id, Point p) {
  auto it = robots_.find(id);
  if (it == robots_.end()) return std::numeric_limits<double>::infinity();
  Robot& r = it->second;
  const Graph& g = r.graph.get();  // waits only while it is still being built
  if (!r.has_field) {
    r.field = g->field_to(r.start);
    r.has_field = true;
  }
  return g->distance(r.field, p);
}

void WayBacks::forget(int id) { robots_.erase(id); }

}  // namespace iwsd
