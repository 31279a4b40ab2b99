// SPDX-License-Identifier: MIT
// The body of seed Table 4.1: corners relative to the centre of movement, rotated by the heading.
#include "support.hpp"

using namespace iwtest;
using Catch::Matchers::WithinAbs;

TEST_CASE("body: corners follow Table 4.1 for COM 0.5, 0.8, 0.81 at several headings", "[body]") {
  MapPtr map = empty_map(100, 100);
  const double coms[] = {0.5, 0.8, 0.81};
  const double headings[] = {0, 30, 90, -135, 180, 271};
  for (double com : coms)
    for (double hd : headings) {
      WorldPtr w = make_world(map.get());
      const double W = 1.04, H = 0.66, x = 40, y = 30, th = deg(hd);
      int id = add(w.get(), robot(x, y, th, W, H, com));
      iws_vec2 c[4];
      REQUIRE(iws_world_robot_corners(w.get(), id, c) == IWS_OK);
      const double rel[4][2] = {
          {com * W, H / 2}, {com * W, -H / 2}, {-(1 - com) * W, H / 2}, {-(1 - com) * W, -H / 2}};
      for (int k = 0; k < 4; ++k) {
        INFO("COM " << com << " heading " << hd << " corner " << k);
        const double ex = x + std::cos(th) * rel[k][0] - std::sin(th) * rel[k][1];
        const double ey = y + std::sin(th) * rel[k][0] + std::cos(th) * rel[k][1];
        CHECK_THAT(c[k].x, WithinAbs(ex, 1e-12));
        CHECK_THAT(c[k].y, WithinAbs(ey, 1e-12));
      }
      // Front corners are com*W ahead of the centre of movement along the heading.
      const double ahead = (c[0].x - x) * std::cos(th) + (c[0].y - y) * std::sin(th);
      CHECK_THAT(ahead, WithinAbs(com * W, 1e-12));
    }
}

TEST_CASE("body: the definition checks refuse out-of-range values with the reason", "[body][def]") {
  iws_error err;
  iws_robot_def d = iws_robot_def_default();
  REQUIRE(iws_robot_def_check(&d, &err) == IWS_OK);
  struct Bad { const char* what; void (*set)(iws_robot_def&); const char* message; };
  const Bad bad[] = {
      {"COM 1", [](iws_robot_def& r) { r.com = 1.0; }, "COM 1 is outside ]0, 1["},
      {"COM 0", [](iws_robot_def& r) { r.com = 0.0; }, "COM 0 is outside ]0, 1["},
      {"curve 1", [](iws_robot_def& r) { r.acceleration_curve = 1.0; }, "would never move"},
      {"width 0", [](iws_robot_def& r) { r.width = 0; }, "Width 0 is outside ]0, 1000] m"},
      {"speed", [](iws_robot_def& r) { r.max_speed = -1; }, "MaxSpeed -1 is outside ]0, 100] m/s"},
      {"cone 180",
       [](iws_robot_def& r) {
         r.sensor_count = 1;
         r.sensors[0] = iws_proximity_def_preset(0, 0, 0, 0, IWS_PRESET_SRF08);
         r.sensors[0].cone = 3.14159265358979323846;
       },
       "Cone 180 deg is outside ]0, 180["},
      {"duplicate ids",
       [](iws_robot_def& r) {
         r.sensor_count = 2;
         r.sensors[0] = iws_proximity_def_preset(3, 0, 0, 0, IWS_PRESET_SRF08);
         r.sensors[1] = iws_proximity_def_preset(3, 0, 0, 1, IWS_PRESET_SRF08);
       },
       "sensor Id 3 is used twice"},
      {"33 sensors", [](iws_robot_def& r) { r.sensor_count = 33; }, "at most 32"},
      {"ticks", [](iws_robot_def& r) { r.encoder.ticks_per_rev = 0; }, "ticks per revolution"},
  };
  for (const Bad& b : bad) {
    INFO(b.what);
    iws_robot_def r = iws_robot_def_default();
    b.set(r);
    REQUIRE(iws_robot_def_check(&r, &err) == (b.what[0] == '3' ? IWS_ERR_LIMIT : IWS_ERR_VALUE));
    CHECK_THAT(err.message, Catch::Matchers::Contains(b.message));
  }
}

TEST_CASE("body: Table 4.5 default sensors are placed when none are registered", "[body][def]") {
  MapPtr map = empty_map(100, 100);
  WorldPtr w = make_world(map.get());
  iws_robot_def d = iws_robot_def_default();
  d.x = 50;
  d.y = 50;
  d.width = 2.0;
  d.height = 1.0;
  d.com = 0.8;
  int id = add(w.get(), d);
  const iws_robot_def* got = iws_world_robot_def(w.get(), id);
  REQUIRE(got->sensor_count == 4);
  const double expect[4][3] = {{1.6, 0, 0}, {0, 0.5, 90}, {0, -0.5, -90}, {-0.4, 0, 180}};
  for (int k = 0; k < 4; ++k) {
    CHECK(got->sensors[k].id == k);
    CHECK_THAT(got->sensors[k].x, WithinAbs(expect[k][0], 1e-15));
    CHECK_THAT(got->sensors[k].y, WithinAbs(expect[k][1], 1e-15));
    CHECK_THAT(got->sensors[k].angle, WithinAbs(deg(expect[k][2]), 1e-15));
    CHECK_THAT(got->sensors[k].cone, WithinAbs(deg(60), 1e-15));
    CHECK(got->sensors[k].model.kind == IWS_OUTPUT_CIBERRATO);
  }
}
