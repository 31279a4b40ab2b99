// SPDX-License-Identifier: MIT
// Disc bodies (Ciber-Rato's robots) and Ciber-Rato's IR geometry: contact decided by the circle,
// not the square around it; cone sensors seeing a disc exactly (against a ray fan); Ciber-Rato's
// three rays and corners, with the worked values of CIBERRATO-PROTOCOL.md.
#include <vector>

#include "support.hpp"

using namespace iwtest;
using Catch::Matchers::WithinAbs;

namespace {

// The nearest hit of a ray on a circle; +inf when it misses.
double ray_circle(double ox, double oy, double dx, double dy, double cx, double cy, double r) {
  const double fx = cx - ox, fy = cy - oy;
  const double along = fx * dx + fy * dy, off2 = fx * fx + fy * fy - along * along;
  if (off2 > r * r) return INFINITY;
  const double t = along - std::sqrt(r * r - off2);
  return t >= 0 ? t : (fx * fx + fy * fy <= r * r ? 0 : INFINITY);
}

uint64_t lcg(uint64_t* s) {
  *s = *s * 6364136223846793005ull + 1442695040888963407ull;
  return *s >> 11;
}
double uni(uint64_t* s, double a, double b) { return a + (b - a) * (lcg(s) * 0x1p-53); }

}  // namespace

TEST_CASE("disc: contact is decided by the circle, not by the square around it", "[disc][collision]") {
  MapPtr map = empty_map(20, 20);
  WorldPtr w = make_world(map.get());
  add(w.get(), robot(5, 5, 0, 1, 1, 0.5));  // a 1 x 1 square over [4.5, 5.5]^2
  const iws_robot_def d = disc(0, 0, 0);
  // Diagonally off the square's corner: the disc's own square overlaps it, the disc does not.
  const double clear = 0.5 / std::sqrt(2.0) + 1e-6, touch = 0.5 / std::sqrt(2.0) - 1e-6;
  CHECK(iws_world_pose_is_free(w.get(), &d, 5.5 + clear, 5.5 + clear, 0.7) == 1);
  CHECK(iws_world_pose_is_free(w.get(), &d, 5.5 + touch, 5.5 + touch, 0.7) == 0);
  // Face to face with the square: at exactly the radius it touches (contacts are closed).
  CHECK(iws_world_pose_is_free(w.get(), &d, 6.0 + 1e-9, 5.2, 0) == 1);
  CHECK(iws_world_pose_is_free(w.get(), &d, 6.0, 5.2, 0) == 0);
  // Another disc: touching at a distance of the two radii.
  add(w.get(), disc(12, 12, 0, 2.0));
  CHECK(iws_world_pose_is_free(w.get(), &d, 12 + 1.5 + 1e-9, 12, 0) == 1);
  CHECK(iws_world_pose_is_free(w.get(), &d, 12 + 1.5 / std::sqrt(2.0) + 1e-6, 12 + 1.5 / std::sqrt(2.0) + 1e-6, 0) == 1);
  CHECK(iws_world_pose_is_free(w.get(), &d, 12 + 1.5, 12, 0) == 0);
  // The lab's limits.
  CHECK(iws_world_pose_is_free(w.get(), &d, 0.5 + 1e-9, 10, 0) == 1);
  CHECK(iws_world_pose_is_free(w.get(), &d, 0.5, 10, 0) == 0);
}

TEST_CASE("disc: a disc stops at a wall a radius away and at another disc", "[disc][collision]") {
  MapPtr map = empty_map(30, 10);
  const iws_vec2 wall[4] = {{20, 1}, {21, 1}, {21, 9}, {20, 9}};
  iws_error err;
  REQUIRE(iws_map_add_wall(map.get(), 2.0, wall, 4, &err) == IWS_OK);
  WorldPtr w = make_world(map.get());
  const int a = add(w.get(), disc(15, 5, 0));
  const int b = add(w.get(), disc(5, 5, 0));
  const int c = add(w.get(), disc(9, 5, kPi));
  for (int k = 0; k < 400; ++k) {
    iws_world_set_motors(w.get(), a, 0.15, 0.15);
    iws_world_set_motors(w.get(), b, 0.15, 0.15);
    iws_world_set_motors(w.get(), c, 0.15, 0.15);
    iws_world_step(w.get());
  }
  const iws_robot_state& sa = state(w.get(), a);
  const iws_robot_state& sb = state(w.get(), b);
  const iws_robot_state& sc = state(w.get(), c);
  // At most one step (MaxSpeed 0.5 m/s x dt) short of the wall, never into it.
  const double step = 0.5 * iws_world_get_def(w.get())->dt;
  CHECK(sa.collision == 1);
  CHECK(sa.x < 19.5);
  CHECK(sa.x > 19.5 - step - 1e-9);
  CHECK(sa.y == 5);
  // Head on: both stop with their centres more than a diameter apart, within a step each.
  CHECK(sb.collision == 1);
  CHECK(sc.collision == 1);
  CHECK(sc.x - sb.x > 1.0);
  CHECK(sc.x - sb.x <= 1.0 + 2 * step + 1e-9);
}

TEST_CASE("disc: cone sensors see a disc exactly (against a dense ray fan)", "[disc][sensor][oracle]") {
  MapPtr map = empty_map(20, 20);
  uint64_t seed = 777;
  int returns = 0;
  for (int trial = 0; trial < 150; ++trial) {
    WorldPtr w = make_world(map.get());
    const double r = uni(&seed, 0.2, 0.8);
    const double cx = uni(&seed, 6, 14), cy = uni(&seed, 6, 14);
    add(w.get(), disc(cx, cy, 0, 2 * r));
    iws_robot_def d = robot(0, 0, 0, 0.4, 0.4, 0.5);
    d.sensor_count = 1;
    d.sensors[0] = iws_proximity_def_preset(0, 0.1, 0, uni(&seed, -0.5, 0.5), IWS_PRESET_DISTANCE);
    d.sensors[0].cone = deg(uni(&seed, 5, 120));
    d.sensors[0].model.max_range = 30;
    // Aimed roughly at the disc from a few metres, so its edge often cuts the cone.
    const double bearing = uni(&seed, -3.1, 3.1), dist = uni(&seed, 1.5, 5);
    const double x = cx + dist * std::cos(bearing), y = cy + dist * std::sin(bearing);
    const double dir = bearing + kPi + uni(&seed, -0.8, 0.8);
    d.x = x, d.y = y, d.dir = dir;
    const int id = add(w.get(), d);
    iws_world_step(w.get());
    const iws_robot_state& s = state(w.get(), id);
    const iws_proximity_def& sd = d.sensors[0];
    const double ox = s.x + std::cos(s.dir) * sd.x, oy = s.y + std::sin(s.dir) * sd.x;
    double oracle = INFINITY;
    for (int k = 0; k < 4001; ++k) {
      const double a = s.dir + sd.angle - sd.cone / 2 + sd.cone * k / 4000;
      oracle = std::fmin(oracle, ray_circle(ox, oy, std::cos(a), std::sin(a), cx, cy, r));
    }
    if (!(oracle < 10)) continue;  // the limits, 20 m away, are not what this checks
    ++returns;
    const double exact = s.proximity[0].distance;
    INFO("trial " << trial << " oracle " << oracle << " exact " << exact);
    CHECK(exact <= oracle + 1e-9);  // never farther than a ray's hit
    CHECK(oracle - exact <= 1e-6 + exact * sd.cone / 4000);  // and no nearer than the fan allows
  }
  CHECK(returns > 100);
}

TEST_CASE("disc: Ciber-Rato's geometry and values (CIBERRATO-PROTOCOL.md's worked cases)", "[disc][sensor][ciberrato]") {
  // The lab is 10 m wide: the front sensor of a robot at (5, 7) heading 0 sees its limit at
  // x = 10 from the rim, 4.5 m away: 1/4.5 -> "0.2". A robot at (5, 3) is only partly in the
  // right (-60 degree) sensor's cone: D cos(psi) - sqrt(R^2 - (D sin psi)^2) = 3.134 -> "0.3".
  MapPtr map = empty_map(10, 14);
  WorldPtr w = make_world(map.get());
  const int a = add(w.get(), ciber_robot(5, 7, 0));
  add(w.get(), ciber_robot(5, 3, 0));
  iws_world_step(w.get());
  const iws_robot_state& s = state(w.get(), a);
  CHECK_THAT(s.proximity[0].distance, WithinAbs(4.5, 1e-12));
  CHECK(s.proximity[0].value == 0.2);
  const double mx = 5 + 0.5 * std::cos(deg(-60)), my = 7 + 0.5 * std::sin(deg(-60));
  const double D = std::hypot(5 - mx, 3 - my);
  const double delta = std::fabs(std::atan2(3 - my, 5 - mx) - deg(-60));
  const double psi = delta - deg(30);
  const double expected = D * std::cos(psi) - std::sqrt(0.25 - std::pow(D * std::sin(psi), 2));
  CHECK_THAT(expected, WithinAbs(3.134, 5e-4));
  CHECK_THAT(s.proximity[2].distance, WithinAbs(expected, 1e-9));
  CHECK(s.proximity[2].value == 0.3);
}

TEST_CASE("disc: Ciber-Rato's three rays miss a wall's nearest point between them", "[disc][sensor][ciberrato]") {
  // A long wall square to the direction 15 degrees off the sensor's axis, D = 3 m away: the cone's
  // exact nearest point is the foot, 3 m; Ciber-Rato's rays (at -30, 0 and 30 degrees) reach it
  // at best D / cos 15 (the axis and the +30 ray), and its corners are far outside the cone.
  const double D = 3.0, a = deg(15);
  const double fx = 5 + D * std::cos(a), fy = 10 + D * std::sin(a);
  const double tx = -std::sin(a), ty = std::cos(a);  // along the wall
  MapPtr map = empty_map(40, 40);
  const iws_vec2 wall[4] = {{fx - 15 * tx, fy - 15 * ty}, {fx + 15 * tx, fy + 15 * ty},
                            {fx + 15 * tx + 0.2 * std::cos(a), fy + 15 * ty + 0.2 * std::sin(a)},
                            {fx - 15 * tx + 0.2 * std::cos(a), fy - 15 * ty + 0.2 * std::sin(a)}};
  iws_error err;
  REQUIRE(iws_map_add_wall(map.get(), 2.0, wall, 4, &err) == IWS_OK);
  for (int geometry : {IWS_GEOMETRY_CONE, IWS_GEOMETRY_CIBERRATO}) {
    WorldPtr w = make_world(map.get());
    iws_robot_def d = robot(5, 10, 0, 0.2, 0.2, 0.5);
    d.sensors[0].cone = deg(60);
    d.sensors[0].model.max_range = 20;
    d.sensors[0].geometry = (iws_sensor_geometry)geometry;
    const int id = add(w.get(), d);
    iws_world_step(w.get());
    const double got = state(w.get(), id).proximity[0].distance;
    if (geometry == IWS_GEOMETRY_CONE) CHECK_THAT(got, WithinAbs(D, 1e-9));
    else CHECK_THAT(got, WithinAbs(D / std::cos(a), 1e-9));
  }
}

TEST_CASE("disc: a bad shape or geometry is refused with the reason", "[disc]") {
  iws_robot_def d = disc(1, 1, 0);
  d.shape = (iws_body_shape)7;
  iws_error err;
  CHECK(iws_robot_def_check(&d, &err) == IWS_ERR_VALUE);
  CHECK(std::string(err.message).find("neither a rectangle nor a disc") != std::string::npos);
  d = disc(1, 1, 0);
  d.sensors[0].geometry = (iws_sensor_geometry)3;
  CHECK(iws_robot_def_check(&d, &err) == IWS_ERR_VALUE);
  CHECK(std::string(err.message).find("neither the cone nor Ciber-Rato's") != std::string::npos);
}

TEST_CASE("disc: Shape and Geometry in a registration, and their errors with positions", "[disc][xml]") {
  const std::string good =
      "<Robot Name=\"c\" Shape=\"Disc\" Width=\"1\" Height=\"1\">\n"
      "  <IRSensor Id=\"0\" X=\"0.5\" Angle=\"0\" Geometry=\"ciberrato\"/>\n"
      "  <IRSensor Id=\"1\" X=\"0.5\" Angle=\"60\"/>\n</Robot>";
  iws_robot_def d;
  iws_error err;
  REQUIRE(iws_robot_def_parse(good.data(), good.size(), "good.xml", &d, nullptr, &err) == IWS_OK);
  CHECK(d.shape == IWS_BODY_DISC);
  CHECK(d.sensors[0].geometry == IWS_GEOMETRY_CIBERRATO);
  CHECK(d.sensors[1].geometry == IWS_GEOMETRY_CONE);
  const std::string bad_shape = "<Robot Name=\"c\"\n Shape=\"Round\"/>";
  CHECK(iws_robot_def_parse(bad_shape.data(), bad_shape.size(), "r.xml", &d, nullptr, &err) == IWS_ERR_VALUE);
  CHECK(std::string(err.message) == "r.xml:2:2: Shape=\"Round\" is neither Rectangle nor Disc");
  const std::string bad_geo = "<Robot Name=\"c\">\n<IRSensor Id=\"0\" Geometry=\"rays\"/></Robot>";
  CHECK(iws_robot_def_parse(bad_geo.data(), bad_geo.size(), "g.xml", &d, nullptr, &err) == IWS_ERR_VALUE);
  CHECK(std::string(err.message) == "g.xml:2:18: <IRSensor> Geometry=\"rays\" is neither cone nor ciberrato");
}

TEST_CASE("disc: a blocked disc keeps turning in place (Ciber-Rato's rule)", "[disc][collision]") {
  MapPtr map = empty_map(10, 10);
  WorldPtr w = make_world(map.get());
  const int a = add(w.get(), disc(9.5 - 0.02, 5, 0));  // 2 cm from the right limit
  iws_world_set_motors(w.get(), a, 0.15, 0.15);
  for (int k = 0; k < 5; ++k) iws_world_step(w.get());  // pressed against the limit: blocked
  const iws_robot_state before = state(w.get(), a);
  REQUIRE(before.collision == 1);
  for (int k = 0; k < 10; ++k) {
    iws_world_set_motors(w.get(), a, 0.05, 0.15);  // forward and turning left: still into the limit
    iws_world_step(w.get());
  }
  const iws_robot_state& s = state(w.get(), a);
  CHECK(s.x == before.x);  // no translation
  CHECK(s.y == before.y);
  CHECK(s.dir > before.dir + 0.05);  // but the heading turned
  CHECK(s.encoder_ticks[1] > before.encoder_ticks[1]);  // the right wheel's ticks follow the turn
  CHECK(s.encoder_ticks[0] < before.encoder_ticks[0]);  // the left one back: a turn on the spot
}
