// SPDX-License-Identifier: MIT
// The avoid firmware's local map and wall tracer, rule by rule (firmware_shim/examples/avoid_map.h,
// avoid_walls.h): where an echo is placed, which arcs are explained away, which unconfirmed marks
// are kept, and which traced lines count as walls.
#include <cmath>
#include <memory>

#include "support.hpp"

extern "C" {
#include "avoid_map.h"
#include "avoid_walls.h"
}

namespace {

constexpr double kCone = 1.0471975511965976;  // 60 degrees

std::unique_ptr<avm_map> empty_map() {
  auto m = std::make_unique<avm_map>();
  avm_reset(m.get(), 0, 0);  // cell edges on multiples of 5 cm
  return m;
}

int state_at(const avm_map& m, double x, double y) {
  int ix, iy;
  REQUIRE(avm_index(&m, x, y, &ix, &iy));
  return avm_state(&m, ix, iy, 300);
}

}  // namespace

TEST_CASE("avoid map: an echo is placed at its range, not at its cell's centre", "[avoid]") {
  auto m = empty_map();
  ++m->cycle;
  // A sideways sonar 0.503 m from a face: trusted, so its arc near the axis is confirmed.
  avm_reading(m.get(), AVM_MARK_TRUSTED, 0, 0, 0, kCone, 0.503, 2.0);
  int ix, iy;
  REQUIRE(avm_index(m.get(), 0.503, 0.001, &ix, &iy));
  REQUIRE(avm_state(m.get(), ix, iy, 300) == AVM_CONFIRMED);
  double px, py;
  avm_point(m.get(), ix, iy, &px, &py);
  // At the range read, to the offset's resolution; the cell's centre is 2.2 cm short of it.
  CHECK(std::fabs(std::hypot(px, py) - 0.503) < 0.5e-3);
  const double cx = m->x0 + (ix + 0.5) * AVM_CELL, cy = m->y0 + (iy + 0.5) * AVM_CELL;
  CHECK(std::fabs(std::hypot(cx, cy) - 0.503) > 0.02);
}

TEST_CASE("avoid map: the wings of an arc through a well-seen echo are explained away", "[avoid]") {
  auto m = empty_map();
  const double sx = 1.025, sy = 0.025;  // the echo's source: a cell's centre
  // Approached head on from 0.6 m to 0.35 m: the source is on every arc, and gathers marks.
  for (int k = 0; k < 10; ++k) {
    ++m->cycle;
    const double x = 0.425 + 0.025 * k;
    avm_reading(m.get(), AVM_MARK, x, sy, 0, kCone, sx - x, 2.0);
  }
  REQUIRE(state_at(*m, sx, sy) == AVM_UNCONFIRMED);
  // Then from 0.2 m aside: the arc at the source's range crosses floor no reading has marked.
  ++m->cycle;
  const double ox = 0.6, oy = 0.225, range = std::hypot(sx - ox, sy - oy);
  const double wing_x = ox + range, wing_y = oy;  // on the new arc, on its axis
  avm_reading(m.get(), AVM_MARK, ox, oy, 0, kCone, range, 2.0);
  CHECK(state_at(*m, sx, sy) == AVM_UNCONFIRMED);
  CHECK(state_at(*m, wing_x, wing_y) == AVM_FREE);

  // Without that history the same reading marks the whole arc, the wing with it.
  auto fresh = empty_map();
  ++fresh->cycle;
  avm_reading(fresh.get(), AVM_MARK, ox, oy, 0, kCone, range, 2.0);
  CHECK(state_at(*fresh, wing_x, wing_y) == AVM_UNCONFIRMED);
}

TEST_CASE("avoid map: an unconfirmed mark no cone sees is kept, one a cone passes over is not",
          "[avoid]") {
  auto kept = empty_map(), seen = empty_map();
  for (avm_map* m : {kept.get(), seen.get()}) {
    ++m->cycle;
    avm_reading(m, AVM_MARK, 0.025, 0.025, 0, kCone, 1.0, 2.0);
    REQUIRE(state_at(*m, 1.025, 0.025) == AVM_UNCONFIRMED);
  }
  for (int k = 0; k < AVM_UNCONFIRMED_MISSES + 2; ++k) {
    // The chair has turned away: its sonars look the other way.
    ++kept->cycle;
    avm_reading(kept.get(), AVM_MARK, 0.025, 0.025, 3.14159265358979, kCone, 1.0, 2.0);
    // Or a cone still covers it, its echo explained by something else (a wall it reads there).
    ++seen->cycle;
    avm_reading(seen.get(), AVM_CLEAR_ONLY, 0.025, 0.025, 0, kCone, 1.0, 2.0);
  }
  CHECK(state_at(*kept, 1.025, 0.025) == AVM_UNCONFIRMED);
  CHECK(state_at(*seen, 1.025, 0.025) == AVM_FREE);
}

TEST_CASE("avoid walls: a long straight trace is a wall segment, a box's side is not", "[avoid]") {
  avw_walls w;
  avw_reset(&w);
  for (int k = 0; k <= 40; ++k) avw_add(&w, 0, -1.0 + 0.05 * k, 1.0 + (k % 2 ? 0.004 : -0.004));
  avw_fit(&w, 0, 0, 2.0);
  double x0, y0, x1, y1;
  REQUIRE(avw_segment(&w, 0, 0.3, 0.2, 1.5, &x0, &y0, &x1, &y1));
  CHECK(std::fabs(y0 - 1.0) < 0.01);
  CHECK(std::fabs(y1 - 1.0) < 0.01);
  CHECK(std::fabs(std::fabs(x1 - x0) - 3.0) < 0.02);      // 1.5 m either way
  CHECK(std::fabs(0.5 * (x0 + x1) - 0.3) < 0.01);         // about the chair's place along it
  CHECK_FALSE(avw_segment(&w, 1, 0.3, 0.2, 1.5, &x0, &y0, &x1, &y1));  // nothing on the right
  // 0.8 m of a box's side (the largest box): straight, but too short to be drawn on as a wall.
  avw_walls box;
  avw_reset(&box);
  for (int k = 0; k <= 16; ++k) avw_add(&box, 1, -0.4 + 0.05 * k, -0.6);
  avw_fit(&box, 0, 0, 2.0);
  CHECK(box.side[1].valid);
  CHECK_FALSE(avw_segment(&box, 1, 0, 0, 1.5, &x0, &y0, &x1, &y1));
}
