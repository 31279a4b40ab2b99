// SPDX-License-Identifier: MIT
// Every size, offset and coordinate that reaches the library is bounded (issue 11): refused with a
// position in files and a reason through the API, and the indexes stay sane whatever reaches them.
#include <cstdio>
#include <fstream>

#include "spatial_index.hpp"
#include "support.hpp"

using namespace iwtest;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = std::string(IWSIM_TEST_TMP) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string robot_error(const std::string& name, const std::string& xml) {
  const std::string path = write_file(name, xml);
  iws_robot_def d;
  iws_error err;
  REQUIRE(iws_robot_def_load(path.c_str(), &d, nullptr, &err) != IWS_OK);
  return err.message;
}

}  // namespace

TEST_CASE("limits: a robot file's huge body, sensor, speed or wheel is refused at its attribute",
          "[limits][robot]") {
  const std::string dir = std::string(IWSIM_TEST_TMP) + "/";
  CHECK_THAT(robot_error("w.xml", "<Robot Id=\"1\"\n  Width=\"1e308\"/>"),
             StartsWith(dir + "w.xml:2:3: ") && Contains("Width=1e308"));
  CHECK_THAT(robot_error("w2.xml", "<Robot Id=\"1\" Width=\"1e200\"/>"), Contains("Width=1e200"));
  CHECK_THAT(robot_error("h.xml", "<Robot Id=\"1\" Height=\"1001\"/>"), Contains("Height=1001"));
  CHECK_THAT(robot_error("x.xml", "<Robot Id=\"1\" X=\"2e7\"/>"), Contains("X=2e7"));
  CHECK_THAT(robot_error("v.xml", "<Robot Id=\"1\" MaxSpeed=\"1e9\"/>"), Contains("MaxSpeed=1e9"));
  CHECK_THAT(robot_error("s.xml", "<Robot Id=\"1\">\n <IRSensor Id=\"0\" X=\"1e308\"/></Robot>"),
             StartsWith(dir + "s.xml:2:") && Contains("X=1e308"));
  CHECK_THAT(robot_error("r.xml", "<Robot Id=\"1\"><IRSensor Id=\"0\" MaxRange=\"1e300\"/></Robot>"),
             Contains("MaxRange=1e300"));
  CHECK_THAT(robot_error("e.xml", "<Robot Id=\"1\"><Encoder WheelRadius=\"1e-300\"/></Robot>"),
             Contains("WheelRadius=1e-300"));
}

TEST_CASE("limits: the API refuses bodies, offsets and poses beyond the stated bounds",
          "[limits][api]") {
  iws_error err;
  iws_robot_def d = iws_robot_def_default();
  REQUIRE(iws_robot_def_check(&d, &err) == IWS_OK);
  d.width = 1e308;
  CHECK(iws_robot_def_check(&d, &err) == IWS_ERR_VALUE);
  CHECK_THAT(err.message, Contains("Width"));
  d = iws_robot_def_default();
  d.width = d.height = IWS_MAX_BODY_SIZE;  // the largest body is allowed
  CHECK(iws_robot_def_check(&d, &err) == IWS_OK);
  d = iws_robot_def_default();
  d.encoder.wheel_radius = 1e-300;
  CHECK(iws_robot_def_check(&d, &err) == IWS_ERR_VALUE);
  d = iws_robot_def_prototype(IWS_PRESET_SRF08);
  REQUIRE(d.sensor_count > 0);
  d.sensors[0].x = 1e308;
  CHECK(iws_robot_def_check(&d, &err) == IWS_ERR_VALUE);
  d = iws_robot_def_default();
  d.x = 1e300;
  CHECK(iws_robot_def_check(&d, &err) == IWS_ERR_VALUE);

  MapPtr map = empty_map(50, 50);
  WorldPtr world = make_world(map.get());
  iws_robot_def r = iws_robot_def_default();
  r.type = IWS_ROBOT_REAL;
  r.x = r.y = 25;
  int id = 0;
  REQUIRE(iws_world_add_robot(world.get(), &r, &id, &err) == IWS_OK);
  CHECK(iws_world_set_pose(world.get(), id, 1e308, 0, 0) == IWS_ERR_ARGUMENT);
  CHECK(iws_world_place(world.get(), id, 0, -1e8, 0) == IWS_ERR_ARGUMENT);
  CHECK(iws_world_pose_is_free(world.get(), &r, 1e308, 1, 0) == -1);
  REQUIRE(iws_world_set_pose(world.get(), id, 26, 25, 0) == IWS_OK);
  iws_world_step(world.get());
  CHECK(iws_world_robot_state(world.get(), id)->x == 26);
}

TEST_CASE("limits: the largest body and the longest sensor build and step a world",
          "[limits][index]") {
  MapPtr map = empty_map(1e4, 1e4);
  WorldPtr world = make_world(map.get());
  iws_robot_def d = iws_robot_def_default();
  d.width = d.height = IWS_MAX_BODY_SIZE;
  d.x = d.y = 5e3;
  iws_error err;
  REQUIRE(iws_world_add_robot(world.get(), &d, nullptr, &err) == IWS_OK);
  iws_robot_def small = iws_robot_def_prototype(IWS_PRESET_SRF08);
  small.sensors[0].model.max_range = IWS_MAX_RANGE;
  small.x = small.y = 100;
  int id = 0;
  REQUIRE(iws_world_add_robot(world.get(), &small, &id, &err) == IWS_OK);
  iws_world_set_motors(world.get(), id, 0.1, 0.1);
  for (int k = 0; k < 5; ++k) iws_world_step(world.get());
  CHECK(iws_world_robot_state(world.get(), id)->x > 100);
}

TEST_CASE("limits: a grid over a bad cell size is one cell, never a hang or a wrapped count",
          "[limits][index]") {
  for (double cell : {1.0 / 0.0, -1.0, 0.0, 0.0 / 0.0, 1e300}) {
    INFO(cell);
    const iws::GridShape g = iws::GridShape::over(28, 14, cell);
    CHECK(g.nx >= 1);
    CHECK(g.ny >= 1);
    CHECK(g.nx <= 3);
    CHECK(g.ny <= 3);
    CHECK(g.cell > 0);
  }
  const iws::GridShape fine = iws::GridShape::over(28, 14, 1e-300);  // many cells, capped
  CHECK(fine.nx == 1 << 24);
}

namespace {

std::string lab_error(const std::string& text) {
  iws_map* m = nullptr;
  iws_error err;
  const iws_status st = iws_map_load_lab_buffer(text.data(), text.size(), "lab.xml", &m, &err);
  iws_map_destroy(m);
  REQUIRE(st != IWS_OK);
  return err.message;
}

}  // namespace

TEST_CASE("limits: labs are bounded: far walls, huge rows, too many corners", "[limits][map]") {
  CHECK_THAT(lab_error("<Lab Width=\"28\" Height=\"14\">\n<Wall><Corner X=\"2.8e6\" Y=\"1\"/>"
                       "<Corner X=\"2.8e6\" Y=\"2\"/><Corner X=\"2.9e6\" Y=\"2\"/></Wall></Lab>"),
             StartsWith("lab.xml:2:7: ") && Contains("farther from the lab"));
  CHECK_THAT(lab_error("<Lab Width=\"28\" Height=\"14\"><Wall><Corner X=\"1e300\" Y=\"1\"/>"
                       "<Corner X=\"1\" Y=\"2\"/><Corner X=\"2\" Y=\"2\"/></Wall></Lab>"),
             Contains("farther from the lab"));
  CHECK_THAT(lab_error("<Lab Width=\"28\" Height=\"14\"><Row Pos=\"2147483647\" Pattern=\"|\"/></Lab>"),
             Contains("Pos=2147483647 is outside"));
  // One row of a 4 MiB file: refused at once, not 475 MB of walls.
  const std::string wide = "<Lab Width=\"28\" Height=\"14\"><Row Pos=\"0\" Pattern=\"" +
                           std::string(4000000, '|') + "\"/></Lab>";
  CHECK_THAT(lab_error(wide), Contains("Pattern has 4000000 columns"));
  // As wide as a lab may be, its rows still stop at the map's corner budget.
  std::string rows = "<Lab Width=\"1000000\" Height=\"14\">";
  for (int k = 0; k < 4; ++k) rows += "<Row Pos=\"" + std::to_string(2 * k) + "\" Pattern=\"" + std::string(30000, '|') + "\"/>";
  CHECK_THAT(lab_error(rows + "</Lab>"), Contains("more than 262144 corners"));
  // The API keeps the same budget.
  iws_error err;
  MapPtr map = empty_map(100, 100);
  int added = 0;
  while (iws_map_add_box(map.get(), 1, 1, 1, 2, 2, &err) == IWS_OK) ++added;
  CHECK(added == IWS_MAX_MAP_CORNERS / 4);
  CHECK_THAT(err.message, Contains("more than 262144 corners"));
  iws_vec2 far[3] = {{0, 0}, {1e7, 0}, {0, 1}};
  MapPtr small = empty_map(10, 10);
  CHECK(iws_map_add_wall(small.get(), 1, far, 3, &err) == IWS_ERR_VALUE);
}

TEST_CASE("limits: a Real robot teleported back and forth saturates its encoders, never overflows",
          "[limits][encoder]") {
  MapPtr map = empty_map(IWS_MAX_LAB_SIZE, 10);
  WorldPtr world = make_world(map.get());
  iws_robot_def r = iws_robot_def_default();
  r.type = IWS_ROBOT_REAL;
  r.x = 5, r.y = 5;
  r.encoder.wheel_radius = IWS_MIN_WHEEL_RADIUS;
  r.encoder.ticks_per_rev = 1000000000;
  int id = 0;
  iws_error err;
  REQUIRE(iws_world_add_robot(world.get(), &r, &id, &err) == IWS_OK);
  // Forward along its heading every step, turned about at each end: 1e6 m, 1.6e17 ticks a step.
  for (int k = 0; k < 100; ++k) {
    const bool out = k % 2 == 0;
    REQUIRE(iws_world_set_pose(world.get(), id, out ? IWS_MAX_LAB_SIZE - 5 : 5, 5, out ? kPi : 0) == IWS_OK);
    iws_world_step(world.get());
    if (k == 0) CHECK(iws_world_robot_state(world.get(), id)->encoder_ticks[0] > 1e17);
  }
  const iws_robot_state* s = iws_world_robot_state(world.get(), id);
  CHECK(s->encoder_ticks[0] == INT64_MAX);  // saturated; the old conversion gave INT64_MIN
}
