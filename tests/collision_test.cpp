// SPDX-License-Identifier: MIT
// Collisions: exact rectangle/polygon contact, containment, the concave L wall, bodies meeting,
// and independence from the order robots were added.
#include <vector>

#include "support.hpp"

using namespace iwtest;
using Catch::Matchers::WithinAbs;

namespace {

// Steps with the given motors until the first collision; returns its step (or -1).
int first_collision(iws_world* w, int id, double l, double r, int max_steps) {
  iws_world_set_motors(w, id, l, r);
  for (int n = 1; n <= max_steps; ++n) {
    iws_world_step(w);
    if (state(w, id).collision) return n;
  }
  return -1;
}

MapPtr map_with_box(double x0, double y0, double x1, double y1) {
  MapPtr m = empty_map(28, 14);
  iws_error err;
  REQUIRE(iws_map_add_box(m.get(), 1.0, x0, y0, x1, y1, &err) == IWS_OK);
  return m;
}

}  // namespace

TEST_CASE("collision: grazing a wall face at a hair's gap never collides", "[collision]") {
  MapPtr map = map_with_box(11.5, 2.5, 13.5, 11.5);
  WorldPtr w = make_world(map.get());
  // Heading +y, half height 0.5 to each side: right side at x = 11.5 - 1e-9.
  int id = add(w.get(), robot(11.0 - 1e-9, 1.0, deg(90)));
  CHECK(first_collision(w.get(), id, 0.15, 0.15, 230) == -1);
  CHECK(state(w.get(), id).y > 12.0);  // drove past the whole face
}

TEST_CASE("collision: overlapping a wall face by a hair collides at once", "[collision]") {
  MapPtr map = map_with_box(11.5, 2.5, 13.5, 11.5);
  WorldPtr w = make_world(map.get());
  int id = add(w.get(), robot(11.0 + 1e-9, 3.0, deg(90)));
  CHECK(first_collision(w.get(), id, 0.15, 0.15, 10) == 1);
  CHECK(state(w.get(), id).y == 3.0);  // the move was not made
  CHECK(state(w.get(), id).collisions == 1);
}

TEST_CASE("collision: a wall's corner entering the body's front edge is caught", "[collision]") {
  // A diamond whose left vertex (6.025, 7) points at the robot: no robot corner enters it, only
  // edges cross. Front edge at 5.5 + 0.05 n; the first n with front >= 6.025 is 11.
  MapPtr map = empty_map(28, 14);
  iws_error err;
  const iws_vec2 diamond[4] = {{6.025, 7}, {7, 6}, {8, 7}, {7, 8}};
  REQUIRE(iws_map_add_wall(map.get(), 1, diamond, 4, &err) == IWS_OK);
  WorldPtr w = make_world(map.get());
  int id = add(w.get(), robot(5.0, 7.0, 0));
  CHECK(first_collision(w.get(), id, 0.15, 0.15, 50) == 11);
  CHECK_THAT(state(w.get(), id).x, WithinAbs(5.5, 1e-12));
}

TEST_CASE("collision: the body's corner reaching a flat wall first is caught", "[collision]") {
  // Heading 45 deg towards the wall y >= 9; the highest corner leads.
  MapPtr map = map_with_box(0.5, 9.0, 27.5, 10.0);
  WorldPtr w = make_world(map.get());
  const double th = deg(45);
  int id = add(w.get(), robot(10.0, 5.0, th));
  // The highest corner: front-left (0.5, 0.5) rotated: y offset = 0.5 sin + 0.5 cos = 0.7071.
  const double top = 0.5 * std::sin(th) + 0.5 * std::cos(th);
  const double dy = 0.5 * std::sin(th) * 0.1;
  int expect = -1;
  double y = 5.0;
  for (int n = 1; n < 200 && expect < 0; ++n) {
    if (y + dy + top >= 9.0) expect = n;
    else y += dy;
  }
  REQUIRE(expect > 0);
  CHECK(first_collision(w.get(), id, 0.15, 0.15, 200) == expect);
  CHECK(state(w.get(), id).y + top < 9.0);
}

TEST_CASE("collision: a pillar wholly inside the next body is a contact", "[collision]") {
  MapPtr map = map_with_box(6.02, 6.98, 6.04, 7.02);
  WorldPtr w = make_world(map.get());
  int id = add(w.get(), robot(5.0, 7.0, 0, 2.0, 2.0));  // front edge at x = 6.0
  CHECK(first_collision(w.get(), id, 0.15, 0.15, 5) == 1);
  CHECK(state(w.get(), id).x == 5.0);
}

TEST_CASE("collision: a body wholly inside a wall polygon is a contact", "[collision]") {
  MapPtr map = map_with_box(2.0, 2.0, 12.0, 12.0);
  WorldPtr w = make_world(map.get());
  int id = add(w.get(), robot(7.0, 7.0, 0, 0.5, 0.5));
  CHECK(iws_world_pose_is_free(w.get(), iws_world_robot_def(w.get(), id), 7, 7, 0) == 0);
  CHECK(first_collision(w.get(), id, 0.15, 0.15, 5) == 1);
}

TEST_CASE("collision: the concave L wall of ThesisExampleMap", "[collision][map]") {
  MapPtr map = load_map(maps_dir() + "/ThesisExampleMap.xml");
  WorldPtr w = make_world(map.get());
  iws_robot_def small = robot(0, 0, 0, 0.5, 0.5);
  // Inside the L's bounding box but in its notch: free. In its vertical arm: contained.
  CHECK(iws_world_pose_is_free(w.get(), &small, 19.0, 8.0, 0) == 1);
  CHECK(iws_world_pose_is_free(w.get(), &small, 19.0, 8.0, deg(37)) == 1);
  iws_robot_def tiny = robot(0, 0, 0, 0.3, 0.3);
  CHECK(iws_world_pose_is_free(w.get(), &tiny, 17.0, 8.0, 0) == 0);
  CHECK(iws_world_pose_is_free(w.get(), &tiny, 17.0, 8.0, deg(45)) == 0);
  // Driving down out of the notch hits the inner face y = 6.5 when the rear-facing front
  // reaches it: heading -90, front at y - 0.25.
  int id = add(w.get(), robot(19.0, 8.0, deg(-90), 0.5, 0.5));
  int expect = -1;
  double y = 8.0;
  for (int n = 1; n < 100 && expect < 0; ++n) {
    if (y - 0.05 - 0.25 <= 6.5) expect = n;
    else y -= 0.05;
  }
  CHECK(first_collision(w.get(), id, 0.15, 0.15, 100) == expect);
  CHECK_THAT(state(w.get(), id).y, WithinAbs(y, 1e-9));
}

TEST_CASE("collision: the lab's outer limits stop a robot", "[collision]") {
  MapPtr map = empty_map(10, 10);
  WorldPtr w = make_world(map.get());
  int id = add(w.get(), robot(5, 5, 0));
  CHECK(first_collision(w.get(), id, 0.15, 0.15, 200) > 0);
  CHECK(state(w.get(), id).x + 0.5 < 10.0);
  CHECK(state(w.get(), id).x + 0.5 > 10.0 - 0.05);
}

TEST_CASE("collision: two chairs meeting head on both stop apart", "[collision]") {
  MapPtr map = empty_map(28, 14);
  WorldPtr w = make_world(map.get());
  int a = add(w.get(), robot(5.0, 7.0, 0, 1.04, 0.66, 0.81));
  int b = add(w.get(), robot(12.0, 7.0, deg(180), 1.04, 0.66, 0.81));
  iws_world_set_motors(w.get(), a, 0.15, 0.15);
  iws_world_set_motors(w.get(), b, 0.15, 0.15);
  int first = -1;
  for (int n = 1; n <= 200; ++n) {
    iws_world_step(w.get());
    const double front_a = state(w.get(), a).x + 0.81 * 1.04;
    const double front_b = state(w.get(), b).x - 0.81 * 1.04;
    REQUIRE(front_a < front_b);  // never overlap
    if (first < 0 && state(w.get(), a).collision) first = n;
  }
  REQUIRE(first > 0);
  CHECK(state(w.get(), a).collision == 1);
  CHECK(state(w.get(), b).collision == 1);
  CHECK(state(w.get(), a).collisions == 1);  // one contact, however long they push
  CHECK(state(w.get(), b).collisions == 1);
  // Symmetric: both stopped at the same distance from the middle.
  CHECK_THAT(state(w.get(), a).x - 5.0, WithinAbs(12.0 - state(w.get(), b).x, 1e-12));
}

TEST_CASE("collision: the contact says whether a wall or a body was hit", "[collision]") {
  MapPtr map = map_with_box(11.5, 2.5, 13.5, 11.5);
  WorldPtr w = make_world(map.get());
  const int wall = add(w.get(), robot(9.0, 4.0, 0));
  const int a = add(w.get(), robot(5.0, 9.5, 0, 1.04, 0.66, 0.81));
  const int b = add(w.get(), robot(9.0, 9.5, deg(180), 1.04, 0.66, 0.81));
  CHECK(state(w.get(), wall).contact == 0);
  REQUIRE(first_collision(w.get(), wall, 0.15, 0.15, 100) > 0);
  CHECK(state(w.get(), wall).contact == IWS_CONTACT_WALL);
  iws_world_set_motors(w.get(), a, 0.15, 0.15);
  iws_world_set_motors(w.get(), b, 0.15, 0.15);
  for (int n = 0; n < 100 && !state(w.get(), a).collision; ++n) iws_world_step(w.get());
  REQUIRE(state(w.get(), a).collision == 1);
  CHECK(state(w.get(), a).contact == IWS_CONTACT_BODY);
  CHECK(state(w.get(), b).contact == IWS_CONTACT_BODY);
  // Backing off clears it.
  iws_world_set_motors(w.get(), wall, -0.15, -0.15);
  for (int n = 0; n < 10; ++n) iws_world_step(w.get());
  CHECK(state(w.get(), wall).collision == 0);
  CHECK(state(w.get(), wall).contact == 0);
}

TEST_CASE("collision: a body pushed against a wall and a robot at once has both bits", "[collision]") {
  MapPtr map = map_with_box(11.5, 2.5, 13.5, 11.5);
  WorldPtr w = make_world(map.get());
  // A Real robot placed overlapping both the box's face and a parked chair.
  const int parked = add(w.get(), robot(10.6, 7.0, 0));
  iws_robot_def d = robot(5, 5, 0);
  d.type = IWS_ROBOT_REAL;
  const int real = add(w.get(), d);
  iws_world_set_pose(w.get(), real, 11.2, 7.4, 0);
  iws_world_step(w.get());
  CHECK(state(w.get(), real).contact == (IWS_CONTACT_WALL | IWS_CONTACT_BODY));
  (void)parked;
}

TEST_CASE("collision: counting contacts counts rising edges", "[collision]") {
  MapPtr map = empty_map(10, 10);
  WorldPtr w = make_world(map.get());
  int id = add(w.get(), robot(5, 5, 0));
  for (int bump = 1; bump <= 3; ++bump) {
    iws_world_set_motors(w.get(), id, 0.15, 0.15);
    for (int n = 0; n < 200 && !state(w.get(), id).collision; ++n) iws_world_step(w.get());
    REQUIRE(state(w.get(), id).collision == 1);
    for (int n = 0; n < 5; ++n) iws_world_step(w.get());  // still pushing: the same contact
    CHECK(state(w.get(), id).collisions == (uint32_t)bump);
    iws_world_set_motors(w.get(), id, -0.15, -0.15);
    for (int n = 0; n < 20; ++n) iws_world_step(w.get());
    CHECK(state(w.get(), id).collision == 0);
  }
}

TEST_CASE("collision: a Real robot takes its pose and reports the contact", "[collision]") {
  MapPtr map = map_with_box(11.5, 2.5, 13.5, 11.5);
  WorldPtr w = make_world(map.get());
  iws_robot_def d = robot(5, 5, 0);
  d.type = IWS_ROBOT_REAL;
  int id = add(w.get(), d);
  iws_world_set_pose(w.get(), id, 12.0, 7.0, deg(10));  // inside the box
  iws_world_step(w.get());
  CHECK(state(w.get(), id).x == 12.0);
  CHECK(state(w.get(), id).y == 7.0);
  CHECK_THAT(state(w.get(), id).dir, WithinAbs(deg(10), 1e-15));
  CHECK(state(w.get(), id).collision == 1);
  CHECK(iws_world_get_counters(w.get()).real_contacts == 1);
  // A Simulated robot may not drive into the Real one's body.
  int sim = add(w.get(), robot(9.0, 7.0, 0));
  // The Real body spans x in [10.1, 11.1]; the chair's front (9.5 + 0.05 n) reaches it at n = 12.
  iws_world_set_pose(w.get(), id, 10.6, 7.0, 0);
  CHECK(first_collision(w.get(), sim, 0.15, 0.15, 20) == 12);
  CHECK(state(w.get(), id).x == 10.6);
}

TEST_CASE("collision: results do not depend on the order robots were added", "[collision][order]") {
  MapPtr map = load_map(maps_dir() + "/ThesisExampleMap.xml");
  struct Spec { int id; double x, y, dir, l, r; };
  // Chairs converging on each other and on the walls.
  const Spec specs[] = {{1, 8, 7, 0, 0.15, 0.15},     {2, 10.5, 7, deg(180), 0.15, 0.14},
                        {3, 9.2, 9.2, deg(-90), 0.12, 0.15}, {4, 9.3, 4.8, deg(90), 0.15, 0.15},
                        {5, 15, 4, deg(45), 0.1, 0.15}};
  const int orders[3][5] = {{0, 1, 2, 3, 4}, {4, 3, 2, 1, 0}, {2, 0, 4, 1, 3}};
  std::vector<uint64_t> hashes;
  std::vector<std::vector<double>> traces;
  for (const auto& order : orders) {
    WorldPtr w = make_world(map.get(), true, 99);
    for (int k : order) {
      iws_robot_def d = robot(specs[k].x, specs[k].y, specs[k].dir, 1.04, 0.66, 0.81);
      d.id = specs[k].id;
      d.sensors[0] = iws_proximity_def_preset(0, 0.7, 0, 0, IWS_PRESET_SRF08);
      add(w.get(), d);
    }
    std::vector<double> trace;
    for (int n = 0; n < 150; ++n) {
      for (const Spec& s : specs) iws_world_set_motors(w.get(), s.id, s.l, s.r);
      iws_world_step(w.get());
      for (const Spec& s : specs) {
        trace.push_back(state(w.get(), s.id).x);
        trace.push_back(state(w.get(), s.id).proximity[0].value);
      }
    }
    int contacts = 0;
    for (const Spec& s : specs) contacts += (int)state(w.get(), s.id).collisions;
    CHECK(contacts >= 2);  // the scenario really has robots meeting
    hashes.push_back(iws_world_hash(w.get()));
    traces.push_back(trace);
  }
  CHECK(hashes[0] == hashes[1]);
  CHECK(hashes[0] == hashes[2]);
  CHECK(traces[0] == traces[1]);
  CHECK(traces[0] == traces[2]);
}

TEST_CASE("collision: pose_is_free_for does not count the robot's own body", "[collision]") {
  MapPtr map = map_with_box(2.0, 2.0, 4.0, 4.0);
  WorldPtr w = make_world(map.get());
  const int a = add(w.get(), robot(8.0, 7.0, 0, 0.6, 0.6));
  const int b = add(w.get(), robot(10.0, 7.0, 0, 0.6, 0.6));
  // A small move of a overlaps where a stands: free for a, not for a copy of it.
  CHECK(iws_world_pose_is_free(w.get(), iws_world_robot_def(w.get(), a), 8.2, 7.0, 0) == 0);
  CHECK(iws_world_pose_is_free_for(w.get(), a, 8.2, 7.0, 0) == 1);
  CHECK(iws_world_pose_is_free_for(w.get(), a, 8.2, 7.0, deg(45)) == 1);
  // Other robots, walls and the limits still count.
  CHECK(iws_world_pose_is_free_for(w.get(), a, 9.6, 7.0, 0) == 0);     // onto b
  CHECK(iws_world_pose_is_free_for(w.get(), a, 3.0, 3.0, 0) == 0);     // into the box wall
  CHECK(iws_world_pose_is_free_for(w.get(), a, 0.1, 7.0, 0) == 0);     // across the lab's limit
  CHECK(iws_world_pose_is_free_for(w.get(), b, 10.0, 7.0, 0) == 1);    // where it stands
  // Bad arguments.
  CHECK(iws_world_pose_is_free_for(w.get(), 99, 8.0, 7.0, 0) == -1);
  CHECK(iws_world_pose_is_free_for(w.get(), a, 1e9, 7.0, 0) == -1);
  CHECK(iws_world_pose_is_free_for(w.get(), a, NAN, 7.0, 0) == -1);
  CHECK(iws_world_pose_is_free_for(nullptr, a, 8.0, 7.0, 0) == -1);
  // Moved there with iws_world_place, the world agrees.
  REQUIRE(iws_world_place(w.get(), a, 8.2, 7.0, 0) == IWS_OK);
  CHECK(iws_world_pose_is_free(w.get(), iws_world_robot_def(w.get(), b), 8.2, 7.0, 0) == 0);
}
