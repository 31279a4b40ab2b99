// SPDX-License-Identifier: MIT
// Sensor layouts shared between robots (LanePool): robots with alike sensors read one copy, any
// difference the step reads makes a layout of its own, and removals free layouts, so adding and
// removing robots of ever new kinds keeps as many layouts as robots, no more.
#include <vector>

#include "support.hpp"
#include "world_impl.hpp"

using namespace iwtest;

namespace {

const iws::SensorLanes* lanes_of(const iws_world* w, int id) {
  return w->models[(size_t)w->index_of(id)].lanes;
}

}  // namespace

TEST_CASE("lanes: alike robots share one layout, any difference makes its own", "[lanes]") {
  MapPtr map = empty_map(60, 60);
  WorldPtr world = make_world(map.get());
  iws_world* w = world.get();
  auto chair = [](double x) {
    iws_robot_def d = iws_robot_def_prototype(IWS_PRESET_SRF08);
    d.x = x, d.y = 10, d.dir = 0;
    return d;
  };
  const int a = add(w, chair(5)), b = add(w, chair(10));
  CHECK(lanes_of(w, a) == lanes_of(w, b));
  CHECK(w->lane_pool.layouts() == 1);

  iws_robot_def noisier = chair(15);
  noisier.sensors[3].model.noise_sd *= 2;
  const int c = add(w, noisier);
  CHECK(lanes_of(w, c) != lanes_of(w, a));

  // Curves: the same table shares; one row changed does not.
  iws_robot_def ir = robot(20, 10, 0);
  ir.sensors[0] = iws_proximity_def_preset(0, 0.5, 0, 0, IWS_PRESET_GP2D12);
  iws_robot_def ir2 = ir, ir3 = ir;
  ir2.x = 25, ir3.x = 30;
  ir3.sensors[0].model.curve_value[4] += 1;
  const int d = add(w, ir), e = add(w, ir2), f = add(w, ir3);
  CHECK(lanes_of(w, d) == lanes_of(w, e));
  CHECK(lanes_of(w, f) != lanes_of(w, d));
  CHECK(w->lane_pool.layouts() == 4);
  // Each reads its own table through its layout: the changed row gives another value.
  CHECK(lanes_of(w, f)->model[0]->curve_value[4] == ir3.sensors[0].model.curve_value[4]);
  CHECK(lanes_of(w, d)->model[0]->curve_value[4] == ir.sensors[0].model.curve_value[4]);

  // A layout lives while a robot has it.
  REQUIRE(iws_world_remove_robot(w, a) == IWS_OK);
  CHECK(w->lane_pool.layouts() == 4);
  CHECK(lanes_of(w, b)->at(iws::SensorLanes::kRange, 0) == chair(0).sensors[0].model.max_range);
  REQUIRE(iws_world_remove_robot(w, b) == IWS_OK);
  CHECK(w->lane_pool.layouts() == 3);
  REQUIRE(iws_world_remove_robot(w, f) == IWS_OK);
  CHECK(w->lane_pool.layouts() == 2);
}

TEST_CASE("lanes: robots of ever new kinds added and removed keep no more layouts than robots",
          "[lanes]") {
  MapPtr map = empty_map(50, 60);
  WorldPtr world = make_world(map.get());
  iws_world* w = world.get();
  std::vector<int> alive;
  for (int n = 0; n < 3000; ++n) {
    iws_robot_def d = robot(5 + (n % 5) * 10, 30, 0);
    d.sensors[0].model.noise_sd = 0.001 * (n + 1);  // a kind never seen before
    alive.push_back(add(w, d));
    if (alive.size() == 5) {
      REQUIRE(iws_world_remove_robot(w, alive.front()) == IWS_OK);
      alive.erase(alive.begin());
    }
    REQUIRE(w->lane_pool.layouts() == alive.size());
  }
  // The readings still come through: each robot's one sensor looks along +x at its neighbour
  // or the lab's limit.
  iws_world_step(w);
  for (int id : alive) CHECK(state(w, id).proximity[0].status == IWS_PROX_OK);
}
