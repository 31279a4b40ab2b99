// SPDX-License-Identifier: MIT
// The avoid firmware's navigation field (firmware_shim/examples/avoid_nav.h): Dijkstra in buckets
// must give the least cost over paths exactly, as a heap's Dijkstra does. A field is that least
// cost when every reachable cell's cost is its seed or the best of its neighbours' costs plus the
// step (the Bellman equation: with steps of at least a cell's length it has one solution), so
// the tests check that equation in float, bit for bit, on maps with obstacles strewn at random.
#include <cmath>
#include <cstdint>
#include <memory>

#include "support.hpp"

extern "C" {
#include "avoid_map.h"
#include "avoid_nav.h"
}

namespace {

constexpr double kGrow = 0.26, kSoft = 0.2, kPenalty = 2.0;
constexpr int kMaxAge = 300;

// A small deterministic generator of the test's own (no global random state).
struct Lcg {
  uint64_t s;
  double next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(s >> 11) / 9007199254740992.0;
  }
};

float cost_at(const avn_field& f, int ix, int iy) { return f.cost[iy + 1][ix + 1]; }

// The seed the field starts from at a map cell: 0 at the goal's cell, the crow's flight from the
// goal at an edge cell when the goal is beyond the map; none (infinity) elsewhere.
float seed_at(const avm_map& m, double gx, double gy, int ix, int iy) {
  int gix, giy;
  if (avm_index(&m, gx, gy, &gix, &giy)) return ix == gix && iy == giy ? 0.0f : INFINITY;
  if (ix != 0 && iy != 0 && ix != AVM_CELLS - 1 && iy != AVM_CELLS - 1) return INFINITY;
  const double x = m.x0 + (ix + 0.5) * AVM_CELL, y = m.y0 + (iy + 0.5) * AVM_CELL;
  return (float)std::hypot(gx - x, gy - y);
}

// Checks the Bellman equation at every cell; returns how many cells were reachable.
int check_least_costs(const avn_field& f, const avm_map& m, double gx, double gy) {
  static const int nx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, ny[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  static const float len[8] = {1, 1, 1, 1, 1.41421356f, 1.41421356f, 1.41421356f, 1.41421356f};
  int reachable = 0, wrong = 0;
  for (int iy = 0; iy < AVM_CELLS; ++iy)
    for (int ix = 0; ix < AVM_CELLS; ++ix) {
      const float factor = avn_step_factor(ix, iy), c = cost_at(f, ix, iy);
      if (factor <= 0) {
        if (c != (float)AVN_BLOCKED) ++wrong;  // a blocked cell has no cost
        continue;
      }
      float best = seed_at(m, gx, gy, ix, iy);
      for (int k = 0; k < 8; ++k) {
        const int x = ix + nx[k], y = iy + ny[k];
        if (x < 0 || y < 0 || x >= AVM_CELLS || y >= AVM_CELLS) continue;
        const float from = cost_at(f, x, y);
        if (avn_step_factor(x, y) <= 0 || from >= (float)AVN_BLOCKED) continue;
        const float v = from + (float)AVM_CELL * len[k] * factor;
        if (v < best) best = v;
      }
      if (best < (float)AVN_BLOCKED) {
        ++reachable;
        if (c != best) ++wrong;
      } else if (c != (float)AVN_BLOCKED) {
        ++wrong;
      }
    }
  CHECK(wrong == 0);
  return reachable;
}

std::unique_ptr<avm_map> strewn_map(Lcg& rng, int obstacles) {
  auto m = std::make_unique<avm_map>();
  avm_reset(m.get(), 0, 0);
  m->cycle = 10;
  for (int i = 0; i < obstacles; ++i) {  // short walls in random directions
    const double x = -4 + 8 * rng.next(), y = -4 + 8 * rng.next(), a = 6.283185307 * rng.next();
    for (double s = 0; s < 0.6; s += 0.04) avm_mark(m.get(), x + s * std::cos(a), y + s * std::sin(a));
  }
  return m;
}

}  // namespace

TEST_CASE("avoid field: the least cost to the goal, on and off the map, bit for bit", "[avoid]") {
  Lcg rng{2026};
  auto field = std::make_unique<avn_field>();
  int open_goals = 0;
  for (int trial = 0; trial < 12; ++trial) {
    auto m = strewn_map(rng, 10 + 5 * trial);
    // Half the goals on the map, half beyond its edge, some far beyond.
    const double far = trial % 2 ? 1.0 : 5.0 + 20 * rng.next();
    const double a = 6.283185307 * rng.next();
    const double gx = far * 3.5 * std::cos(a), gy = far * 3.5 * std::sin(a);
    avn_compute(field.get(), m.get(), gx, gy, kGrow, kSoft, kPenalty, kMaxAge);
    const int reachable = check_least_costs(*field, *m, gx, gy);
    int gix, giy;
    if (avm_index(m.get(), gx, gy, &gix, &giy) && avn_step_factor(gix, giy) <= 0) {
      CHECK(reachable == 0);  // a goal inside an obstacle: nothing can reach it
    } else {
      CHECK(reachable > AVM_CELLS * AVM_CELLS / 4);  // the walls leave most of the floor open
      ++open_goals;
    }
  }
  CHECK(open_goals >= 9);
}

TEST_CASE("avoid field: obstacles grown by the chair's half width block, and the way goes round",
          "[avoid]") {
  auto m = std::make_unique<avm_map>();
  avm_reset(m.get(), 0, 0);
  m->cycle = 10;
  // A wall from (1, -2) to (1, 2) between the chair's place (0, 0) and a goal at (2, 0).
  for (double y = -2; y <= 2; y += 0.025) avm_mark(m.get(), 1.0, y);
  auto field = std::make_unique<avn_field>();
  avn_compute(field.get(), m.get(), 2.0, 0.0, kGrow, kSoft, kPenalty, kMaxAge);
  check_least_costs(*field, *m, 2.0, 0.0);
  CHECK(avn_cost(field.get(), 2.0, 0.0, 1.0, 0.0) == AVN_BLOCKED);   // the wall itself
  CHECK(avn_cost(field.get(), 2.0, 0.0, 1.2, 0.0) == AVN_BLOCKED);   // within kGrow of it
  CHECK(avn_cost(field.get(), 2.0, 0.0, 1.4, 0.0) < AVN_BLOCKED);    // beyond
  // Round an end of the wall: at least the way to (1, 2.3) and on, far more than the 2 m straight.
  const double go = avn_cost(field.get(), 2.0, 0.0, 0.0, 0.0);
  CHECK(go > 2 * std::hypot(1.0, 2.3) - 0.1);
  CHECK(go < 8.0);
  // Beyond the map, the crow's flight.
  CHECK(avn_cost(field.get(), 2.0, 0.0, 30.0, 0.0) == 28.0);
}
