// SPDX-License-Identifier: MIT
// Ciber-Rato's competitive referee (referee.hpp): states, score, times, visited targets.
#include "referee.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace iwsd {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kVisitReward = 100, kReturnReward = 100, kWayBackScale = 100;
constexpr int kWrongVisitPenalty = 5, kNotFinishedPenalty = 15;

// The robot's extent around its pose: a disc's radius, or the farthest corner of a rectangle
// (the centre of movement lies com * width behind the front edge).
double extent(const iws_robot_def& d) {
  if (d.shape == IWS_BODY_DISC) return d.width / 2;
  const double along = std::max(d.com, 1 - d.com) * d.width;
  return std::hypot(along, d.height / 2);
}

int visited_count(const Standing& s) { return (int)std::count(s.visited.begin(), s.visited.end(), '1'); }

// Whether another robot within touching reach of robot s lies the way s is moving (ciber_view).
bool moving_towards_a_body(const iws_world* world, const iws_robot_state& s) {
  if (s.v == 0) return false;
  const double dt = iws_world_get_def(world)->dt;
  const iws_robot_def& d = *iws_world_robot_def(world, s.id);
  int ids[IWS_MAX_GRID_POSITIONS];
  const int k = iws_world_robot_ids(world, ids, IWS_MAX_GRID_POSITIONS);
  for (int i = 0; i < k; ++i) {
    if (ids[i] == s.id) continue;
    const iws_robot_state& o = *iws_world_robot_state(world, ids[i]);
    const iws_robot_def& od = *iws_world_robot_def(world, ids[i]);
    const double reach = extent(d) + extent(od) + (d.max_speed + od.max_speed) * dt + 1e-6;
    const double dx = o.x - s.x, dy = o.y - s.y;
    if (dx * dx + dy * dy > reach * reach) continue;
    const double off = std::fabs(std::remainder(std::atan2(dy, dx) - s.dir, 2 * kPi));  // [0, pi]
    if (s.v > 0 ? off < kPi / 2 : off > kPi / 2) return true;
  }
  return false;
}

}  // namespace

CiberContact ciber_contact(const iws_robot_state& s) {
  CiberContact c;
  c.wall = (s.contact & IWS_CONTACT_WALL) != 0;
  c.body = (s.contact & IWS_CONTACT_BODY) != 0 && s.v != 0;
  return c;
}

namespace {

const iws_robot_state* excused(const iws_robot_state& s, iws_robot_state* scratch) {
  *scratch = s;
  scratch->contact &= ~IWS_CONTACT_BODY;
  scratch->collision = scratch->contact != 0;
  return scratch;
}

}  // namespace

const iws_robot_state* ciber_view(const iws_world* world, int id, iws_robot_state* scratch) {
  const iws_robot_state* s = iws_world_robot_state(world, id);
  if (!(s->contact & IWS_CONTACT_BODY) || moving_towards_a_body(world, *s)) return s;  // as it is
  return excused(*s, scratch);
}

const iws_robot_state* CiberViews::view(const iws_world* world, int id, iws_robot_state* scratch) {
  const iws_robot_state* s = iws_world_robot_state(world, id);
  if (!(s->contact & IWS_CONTACT_BODY)) return s;
  const uint64_t steps = iws_world_get_counters(world).steps;
  const int n = iws_world_robot_count(world);
  // The robots and their poses change only with a step, or when robots come or go: then every
  // robot's pose and reach are copied once, side by side.
  if (steps != steps_ || (size_t)n != bodies_.size()) {
    ids_.resize((size_t)n);
    iws_world_robot_ids(world, ids_.data(), n);
    bodies_.resize((size_t)n);
    for (int i = 0; i < n; ++i) {
      const iws_robot_state& o = *iws_world_robot_state(world, ids_[(size_t)i]);
      const iws_robot_def& od = *iws_world_robot_def(world, ids_[(size_t)i]);
      bodies_[(size_t)i] = Body{o.x, o.y, extent(od), od.max_speed, -1};
    }
    steps_ = steps;
  }
  auto at = std::lower_bound(ids_.begin(), ids_.end(), id);
  if (at == ids_.end() || *at != id) return ciber_view(world, id, scratch);  // robots were swapped
  const size_t me = (size_t)(at - ids_.begin());
  Body& b = bodies_[me];
  if (b.toward < 0) {
    // moving_towards_a_body, over the copies (the same expressions, so the same answers).
    b.toward = 0;
    const double dt = iws_world_get_def(world)->dt;
    for (size_t j = 0; j < bodies_.size() && s->v != 0; ++j) {
      if (j == me) continue;
      const Body& o = bodies_[j];
      const double reach = b.extent + o.extent + (b.max_speed + o.max_speed) * dt + 1e-6;
      const double dx = o.x - s->x, dy = o.y - s->y;
      if (dx * dx + dy * dy > reach * reach) continue;
      const double off = std::fabs(std::remainder(std::atan2(dy, dx) - s->dir, 2 * kPi));  // [0, pi]
      if (s->v > 0 ? off < kPi / 2 : off > kPi / 2) {
        b.toward = 1;
        break;
      }
    }
  }
  return b.toward ? s : excused(*s, scratch);
}

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::Stopped: return "Stopped";
    case Phase::Running: return "Running";
    case Phase::Returning: return "Returning";
    case Phase::Finished: return "Finished";
  }
  return "Stopped";
}

void Referee::sync(const iws_world* world) {
  int ids[IWS_MAX_GRID_POSITIONS];
  const int k = iws_world_robot_ids(world, ids, IWS_MAX_GRID_POSITIONS);  // ascending
  if ((size_t)k == ids_.size() && std::equal(ids, ids + k, ids_.begin())) return;  // the usual cycle
  std::vector<int> next_ids(ids, ids + k);
  std::vector<Standing> next;
  next.reserve((size_t)k);
  const int targets = iws_map_target_count(map_);
  for (int i = 0; i < k; ++i) {
    if (Standing* kept = find(ids[i])) {
      next.push_back(std::move(*kept));
      continue;
    }
    const iws_robot_state* st = iws_world_robot_state(world, ids[i]);
    Standing s;
    s.start = {st->x, st->y};
    s.radius = extent(*iws_world_robot_def(world, ids[i]));
    s.visited.assign((size_t)targets, '0');
    s.penalties = kVisitReward * targets + kReturnReward;
    s.score = 0;  // Ciber-Rato's, until the first step scores it
    s.collided = st->collision != 0;
    // The way back's graph starts building now, off the cycle (way_backs.hpp): on a large map it
    // takes a while (0.9 s for the 394-wall generated world).
    if (targets > 0) ways_.enter(ids[i], s.radius, s.start);
    next.push_back(std::move(s));
  }
  for (int id : ids_)
    if (!std::binary_search(ids, ids + k, id)) ways_.forget(id);  // a robot that left is forgotten
  ids_ = std::move(next_ids);
  standings_ = std::move(next);
}

const Standing* Referee::standing(int id) const {
  auto it = std::lower_bound(ids_.begin(), ids_.end(), id);
  return it != ids_.end() && *it == id ? &standings_[(size_t)(it - ids_.begin())] : nullptr;
}

Standing* Referee::find(int id) { return const_cast<Standing*>(standing(id)); }

int Referee::target_at(const Standing& s, double x, double y) const {
  for (int t = 0; t < iws_map_target_count(map_); ++t) {
    const iws_target g = iws_map_target(map_, t);
    if (std::hypot(x - g.x, y - g.y) <= g.radius - s.radius) return t;
  }
  return -1;
}

bool Referee::all_visited(const Standing& s) const {
  return visited_count(s) == (int)s.visited.size();
}

double Referee::way_back(int id, double x, double y) { return ways_.distance(id, {x, y}); }

void Referee::score(const iws_world* world, int id, int leds, bool returning_heard, int time, int sim_time) {
  Standing* found = find(id);
  const iws_robot_state* st = iws_world_robot_state(world, id);
  if (!found || !st) return;
  Standing& s = *found;
  // The simulation runs again: Ciber-Rato resumes its robots before the step.
  if (s.phase == Phase::Stopped) s.phase = s.resume;
  if (s.phase != Phase::Running && s.phase != Phase::Returning) return;
  iws_robot_state scratch;
  const CiberContact hit = ciber_contact(*views_.view(world, id, &scratch));
  const bool wall = hit.wall, body = hit.body;
  if ((wall || body) && !s.collided) {
    s.penalties += (wall ? params_.collision_wall_penalty : 0) + (body ? params_.collision_robot_penalty : 0);
    ++s.collisions;
  }
  s.collided = wall || body;
  const int t = target_at(s, st->x, st->y);
  auto visit = [&] {
    if (t < 0) {
      s.penalties += kWrongVisitPenalty;
    } else if (s.visited[(size_t)t] == '0') {
      s.visited[(size_t)t] = '1';
      s.penalties -= kVisitReward;
    }
  };
  // 100 * (the way back now) / (the way back when the return began), in whole points. A way
  // back that cannot be measured (no path, or the return began at the start) counts 0.
  auto way_back_term = [&]() -> int {
    const double w = s.way_back_at_start;
    if (!(w > 0) || !std::isfinite(w)) return 0;
    const double now = way_back(id, st->x, st->y);
    return std::isfinite(now) ? (int)(kWayBackScale * now / w) : kWayBackScale;
  };
  auto begin_return = [&] {
    s.way_back_at_start = way_back(id, st->x, st->y);
    s.return_start = time;
    s.returning_time = 0;
  };
  if (s.phase == Phase::Running) {
    s.score = s.penalties;
    if ((leds & kEndLed) && t >= 0 && all_visited(s)) {  // finishing at the target
      begin_return();
      s.arrival_time = time;
      s.score = s.penalties + way_back_term();
    } else if ((leds & kReturningLed) && t >= 0 && all_visited(s)) {  // the return begins
      begin_return();
      s.penalties -= kReturnReward;
      s.score = s.penalties + way_back_term();
    } else if (leds & kVisitingLed) {
      visit();
      s.score = kVisitReward + s.penalties;
    }
    if (visited_count(s) == 0) s.arrival_time = time;
    return;
  }
  // Returning.
  if (sim_time > 0 && time == sim_time && !(leds & kEndLed)) s.penalties += kNotFinishedPenalty;
  s.returning_time = time - s.return_start;
  if ((leds & kReturningLed) && returning_heard && t >= 0 && all_visited(s)) begin_return();  // again
  else if (leds & kVisitingLed) visit();
  s.score = s.penalties + way_back_term();
}

void Referee::update_phase(iws_world* world, int id, int leds, bool sim_running) {
  Standing* found = find(id);
  const iws_robot_state* st = iws_world_robot_state(world, id);
  if (!found || !st) return;
  Standing& s = *found;
  if (!sim_running) {
    if (s.phase == Phase::Running || s.phase == Phase::Returning) s.resume = s.phase, s.phase = Phase::Stopped;
    return;
  }
  if (s.phase == Phase::Stopped) {
    s.phase = s.resume;
    return;
  }
  const Phase was = s.phase;
  if (s.phase == Phase::Running) {
    if (leds & kEndLed) s.phase = Phase::Finished;
    else if (leds & kReturningLed)
      s.phase = target_at(s, st->x, st->y) >= 0 && all_visited(s) ? Phase::Returning : Phase::Finished;
  } else if (s.phase == Phase::Returning && (leds & kEndLed)) {
    s.phase = Phase::Finished;
  }
  if (s.phase == Phase::Finished && was != Phase::Finished) iws_world_hold(world, id, 1);
}

}  // namespace iwsd
