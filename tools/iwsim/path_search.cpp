// SPDX-License-Identifier: MIT
// Hybrid A* over (x, y, heading, checkpoints reached): see path_search.hpp.
#include "path_search.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

namespace iwcli {
namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap(double a) {
  a = std::fmod(a, 2 * kPi);
  if (a > kPi) a -= 2 * kPi;
  if (a <= -kPi) a += 2 * kPi;
  return a;
}

struct Node {
  SearchPose pose;
  int leg;        // checkpoints reached so far
  double g;       // cost from the start
  int64_t parent; // index into the node store, -1 for the start
};

struct Open {
  double f, g;
  int64_t node;
  bool operator<(const Open& o) const {  // a max-heap: the smallest f first, then the larger g
    return f != o.f ? f > o.f : g < o.g;
  }
};

// A move from a pose: a signed arc length (m, negative backwards) and a heading change (rad);
// arc == 0 is a turn in place.
struct Move {
  double arc, turn;
};

SearchPose along(const SearchPose& p, const Move& m, double t) {
  const double u = m.arc * t, dth = m.turn * t;
  if (m.arc == 0) return {p.x, p.y, wrap(p.dir + dth)};
  if (m.turn == 0) return {p.x + u * std::cos(p.dir), p.y + u * std::sin(p.dir), p.dir};
  const double k = m.turn / m.arc;  // curvature, 1/m
  return {p.x + (std::sin(p.dir + dth) - std::sin(p.dir)) / k,
          p.y - (std::cos(p.dir + dth) - std::cos(p.dir)) / k, wrap(p.dir + dth)};
}

}  // namespace

SearchOutcome search_course(const std::function<bool(const SearchPose&)>& free, SearchPose start,
                            const std::vector<SearchGoal>& goals, const SearchOptions& o) {
  SearchOutcome out;
  const double bin = 2 * kPi / o.headings;
  const int64_t nx = (int64_t)std::ceil((o.x1 - o.x0) / o.resolution) + 1;
  const int64_t ny = (int64_t)std::ceil((o.y1 - o.y0) / o.resolution) + 1;
  const int legs = (int)goals.size();
  auto inside = [&](const SearchPose& p) {
    return p.x >= o.x0 && p.x <= o.x1 && p.y >= o.y0 && p.y <= o.y1;
  };
  auto advance = [&](const SearchPose& p, int leg) {
    while (leg < legs && std::hypot(p.x - goals[leg].x, p.y - goals[leg].y) <= goals[leg].radius)
      ++leg;
    return leg;
  };
  // rest[l]: a lower bound of the cost from checkpoint l's disc through the ones after it.
  std::vector<double> rest((size_t)legs + 1, 0.0);
  for (int l = legs - 2; l >= 0; --l) {
    const SearchGoal &a = goals[(size_t)l], &b = goals[(size_t)l + 1];
    rest[(size_t)l] = rest[(size_t)l + 1] + std::fmax(0.0, std::hypot(a.x - b.x, a.y - b.y) -
                                                               a.radius - b.radius);
  }
  auto heuristic = [&](const SearchPose& p, int leg) {
    if (leg >= legs) return 0.0;
    const SearchGoal& c = goals[(size_t)leg];
    return std::fmax(0.0, std::hypot(p.x - c.x, p.y - c.y) - c.radius) + rest[(size_t)leg];
  };
  auto key = [&](const SearchPose& p, int leg) {
    const int64_t ix = (int64_t)std::floor((p.x - o.x0) / o.resolution);
    const int64_t iy = (int64_t)std::floor((p.y - o.y0) / o.resolution);
    int64_t ih = (int64_t)std::llround(p.dir / bin) % o.headings;
    if (ih < 0) ih += o.headings;
    return (uint64_t)((((int64_t)leg * o.headings + ih) * ny + iy) * nx + ix);
  };

  if (!inside(start) || !free(start)) {
    out.result = SearchResult::kStartBlocked;
    return out;
  }
  std::vector<Node> nodes;
  std::unordered_map<uint64_t, double> best;  // lowest g seen per lattice state
  std::priority_queue<Open> open;
  const int leg0 = advance(start, 0);
  nodes.push_back({start, leg0, 0.0, -1});
  best[key(start, leg0)] = 0.0;
  open.push({heuristic(start, leg0), 0.0, 0});

  std::vector<Move> moves;
  for (double s : {1.0, -1.0})
    for (int k = -1; k <= 1; ++k) moves.push_back({s * o.step, k * bin});
  const double sample_m = std::fmin(0.02, o.resolution * 0.5);
  const double sample_rad = 2.0 * kPi / 180.0;

  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    const Node cur = nodes[(size_t)top.node];
    if (top.g > best[key(cur.pose, cur.leg)]) continue;  // a better way here was found since
    if (cur.leg >= legs) {
      out.result = SearchResult::kFound;
      out.cost = cur.g;
      for (int64_t i = top.node; i >= 0; i = nodes[(size_t)i].parent)
        out.path.push_back(nodes[(size_t)i].pose);
      std::reverse(out.path.begin(), out.path.end());
      return out;
    }
    if (++out.expanded > o.max_expansions) {
      out.result = SearchResult::kUndecided;
      return out;
    }
    // The moves of a state: arcs and straight steps, and turns to the neighbouring heading bins
    // (so that a state's heading falls on a bin centre after one turn).
    std::vector<Move> here = moves;
    const double centre = std::llround(cur.pose.dir / bin) * bin;
    for (int k : {-1, 1}) {
      const double turn = wrap(centre + k * bin - cur.pose.dir);
      if (std::fabs(turn) > 1e-12) here.push_back({0.0, turn});
    }
    for (const Move& m : here) {
      const int n = (int)std::fmax(std::ceil(std::fabs(m.arc) / sample_m),
                                   std::ceil(std::fabs(m.turn) / sample_rad));
      SearchPose q = cur.pose;
      bool ok = true;
      for (int i = 1; i <= n && ok; ++i) {
        q = along(cur.pose, m, (double)i / n);
        ok = inside(q) && free(q);
      }
      if (!ok) continue;
      const int leg = advance(q, cur.leg);
      const double cost = m.arc > 0    ? m.arc
                          : m.arc < 0 ? -m.arc * o.reverse_cost
                                      : std::fabs(m.turn) * o.turn_cost;
      const double g = cur.g + cost;
      const uint64_t k = key(q, leg);
      auto it = best.find(k);
      if (it != best.end() && it->second <= g) continue;
      if (nodes.size() >= o.max_states) {  // memory bounded, whatever the region
        out.result = SearchResult::kUndecided;
        return out;
      }
      best[k] = g;
      nodes.push_back({q, leg, g, top.node});
      open.push({g + heuristic(q, leg), g, (int64_t)nodes.size() - 1});
    }
  }
  out.result = SearchResult::kNoPath;
  return out;
}

}  // namespace iwcli
