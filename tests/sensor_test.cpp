// SPDX-License-Identifier: MIT
// Proximity sensors against a dense ray fan (the slow, obviously correct oracle), output models,
// noise statistics, and the navigation sensors (compass, GPS, beacon, ground).
#include <vector>

#include "support.hpp"

using namespace iwtest;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

struct Seg { double ax, ay, bx, by; };

double ray_hit(double ox, double oy, double dx, double dy, const Seg& s) {
  const double ex = s.bx - s.ax, ey = s.by - s.ay;
  const double den = dx * ey - dy * ex;
  if (den == 0) return INFINITY;
  const double aox = s.ax - ox, aoy = s.ay - oy;
  const double t = (aox * ey - aoy * ex) / den;
  const double u = (aox * dy - aoy * dx) / den;
  return (t >= 0 && u >= 0 && u <= 1) ? t : INFINITY;
}

// Every segment a sensor may see: walls of the map, its limits, other robots' bodies.
std::vector<Seg> scene(const iws_map* map, const iws_world* w, int self) {
  std::vector<Seg> segs;
  const double W = iws_map_width(map), H = iws_map_height(map);
  segs.push_back({0, 0, W, 0});
  segs.push_back({W, 0, W, H});
  segs.push_back({W, H, 0, H});
  segs.push_back({0, H, 0, 0});
  std::vector<iws_vec2> pts(64);
  for (int i = 0; i < iws_map_wall_count(map); ++i) {
    int n = iws_map_wall(map, i, nullptr, pts.data(), 64);
    for (int k = 0; k < n; ++k)
      segs.push_back({pts[k].x, pts[k].y, pts[(k + 1) % n].x, pts[(k + 1) % n].y});
  }
  int ids[64];
  int n = iws_world_robot_ids(w, ids, 64);
  for (int i = 0; i < n; ++i) {
    if (ids[i] == self) continue;
    iws_vec2 c[4];
    iws_world_robot_corners(w, ids[i], c);
    const int order[5] = {0, 1, 3, 2, 0};
    for (int k = 0; k < 4; ++k)
      segs.push_back({c[order[k]].x, c[order[k]].y, c[order[k + 1]].x, c[order[k + 1]].y});
  }
  return segs;
}

// The ray fan: `rays` rays spread evenly over the cone, both edges included.
double fan(const std::vector<Seg>& segs, double ox, double oy, double axis, double cone, int rays) {
  double best = INFINITY;
  for (int r = 0; r < rays; ++r) {
    const double a = axis - cone / 2 + cone * r / (rays - 1);
    const double dx = std::cos(a), dy = std::sin(a);
    for (const Seg& s : segs) best = std::fmin(best, ray_hit(ox, oy, dx, dy, s));
  }
  return best;
}

uint64_t lcg(uint64_t* s) {
  *s = *s * 6364136223846793005ull + 1442695040888963407ull;
  return *s >> 11;
}
double uni(uint64_t* s, double a, double b) { return a + (b - a) * (lcg(s) * 0x1p-53); }

}  // namespace

TEST_CASE("sensor: the exact cone distance agrees with a dense ray fan", "[sensor][oracle]") {
  MapPtr map = load_map(maps_dir() + "/ThesisExampleMap.xml");
  uint64_t seed = 12345;
  int compared = 0, returns = 0;
  for (int trial = 0; trial < 150; ++trial) {
    WorldPtr w = make_world(map.get());
    // Two other chairs at random free poses, then the sensing robot.
    iws_robot_def other = robot(0, 0, 0, 1.04, 0.66, 0.81);
    for (int placed = 0; placed < 2;) {
      double x = uni(&seed, 1, 27), y = uni(&seed, 1, 13), th = uni(&seed, -3.1, 3.1);
      if (iws_world_pose_is_free(w.get(), &other, x, y, th) != 1) continue;
      other.x = x, other.y = y, other.dir = th, other.id = 0;
      add(w.get(), other);
      ++placed;
    }
    iws_robot_def d = robot(0, 0, 0, 0.8, 0.6, 0.6);
    d.sensor_count = 4;
    for (int k = 0; k < 4; ++k) {
      d.sensors[k] = iws_proximity_def_preset(k, uni(&seed, -0.3, 0.4), uni(&seed, -0.3, 0.3),
                                              uni(&seed, -3.1, 3.1), IWS_PRESET_DISTANCE);
      d.sensors[k].cone = deg(uni(&seed, 2, 170));
      d.sensors[k].model.max_range = uni(&seed, 0.5, 9);
    }
    double x, y, th;
    do {
      x = uni(&seed, 1, 27), y = uni(&seed, 1, 13), th = uni(&seed, -3.1, 3.1);
    } while (iws_world_pose_is_free(w.get(), &d, x, y, th) != 1);
    d.x = x, d.y = y, d.dir = th;
    int id = add(w.get(), d);
    iws_world_step(w.get());  // sensors are read after the (here empty) move
    const iws_robot_state& s = state(w.get(), id);
    const std::vector<Seg> segs = scene(map.get(), w.get(), id);
    for (int k = 0; k < 4; ++k) {
      const iws_proximity_def& sd = d.sensors[k];
      const double ox = s.x + std::cos(s.dir) * sd.x - std::sin(s.dir) * sd.y;
      const double oy = s.y + std::sin(s.dir) * sd.x + std::cos(s.dir) * sd.y;
      const double oracle = fan(segs, ox, oy, s.dir + sd.angle, sd.cone, 4001);
      const iws_proximity_reading& r = s.proximity[k];
      const double range = sd.model.max_range;
      INFO("trial " << trial << " sensor " << k << " oracle " << oracle << " exact "
                    << r.distance << " range " << range);
      // The fan can only overestimate: the exact minimum is never farther than a ray's hit.
      if (r.status == IWS_PROX_NO_RETURN) {
        CHECK(oracle > range - 1e-9);
      } else {
        ++returns;
        CHECK(r.distance <= range);
        CHECK(r.distance <= oracle + 1e-9);
        // ... and some ray hits within one angular step of arc of the exact point (worst seen:
        // 1.6 mm at 7.5 m, with this bound near 5 mm there).
        const double step = sd.cone / 4000;
        CHECK(oracle - r.distance <= 1e-4 + r.distance * step);
      }
      ++compared;
    }
  }
  CHECK(compared == 600);
  CHECK(returns > 300);
}

TEST_CASE("sensor: output models map distance as specified", "[sensor][model]") {
  iws_proximity_model cr = iws_proximity_model_preset(IWS_PRESET_CIBERRATO_IR);
  CHECK(iws_proximity_model_output(&cr, 2.0) == 0.5);
  CHECK(iws_proximity_model_output(&cr, 0.01) == 100.0);
  CHECK(iws_proximity_model_output(&cr, 0.005) == 100.0);
  iws_proximity_model dist = iws_proximity_model_preset(IWS_PRESET_DISTANCE);
  CHECK(iws_proximity_model_output(&dist, 1.25) == 1.25);
  iws_proximity_model gp = iws_proximity_model_preset(IWS_PRESET_GP2D12);
  REQUIRE(iws_proximity_model_check(&gp, nullptr) == IWS_OK);
  // At the table's rows the curve is 52/d + 12 exactly; between rows, linear interpolation.
  for (int i = 0; i < gp.curve_points; ++i)
    CHECK_THAT(iws_proximity_model_output(&gp, gp.curve_distance[i]),
               WithinAbs(52.0 / gp.curve_distance[i] + 12.0, 1e-9));
  const double d = 0.5 * (gp.curve_distance[3] + gp.curve_distance[4]);
  CHECK_THAT(iws_proximity_model_output(&gp, d),
             WithinAbs(0.5 * (gp.curve_value[3] + gp.curve_value[4]), 1e-9));
  CHECK(iws_proximity_model_output(&gp, 0.05) == gp.curve_value[0]);  // clamped below
  CHECK(iws_proximity_model_output(&gp, 2.0) == gp.curve_value[gp.curve_points - 1]);
  // A table with distances out of order is refused.
  iws_proximity_model bad = gp;
  bad.curve_distance[5] = bad.curve_distance[4];
  iws_error err;
  CHECK(iws_proximity_model_check(&bad, &err) == IWS_ERR_VALUE);
  CHECK_THAT(err.message, Catch::Matchers::Contains("ascend"));
  for (int p = 0; p < IWS_PRESET_COUNT; ++p) {
    iws_proximity_model m = iws_proximity_model_preset((iws_sensor_preset)p);
    INFO(iws_sensor_preset_name((iws_sensor_preset)p));
    CHECK(iws_proximity_model_check(&m, nullptr) == IWS_OK);
    CHECK(iws_sensor_preset_from_name(iws_sensor_preset_name((iws_sensor_preset)p)) == p);
  }
}

namespace {

// A robot facing the wall x = 20 of an empty 20 x 20 lab from `gap` m away, one sensor.
struct Facing {
  MapPtr map = empty_map(20, 20);
  WorldPtr w;
  int id = 0;
  Facing(const iws_proximity_model& model, double gap, bool noise, uint64_t seed = 3) {
    w = make_world(map.get(), noise, seed);
    iws_robot_def d = robot(20 - gap, 10, 0, 0.4, 0.4);
    d.sensors[0].model = model;
    d.sensors[0].cone = deg(20);
    id = add(w.get(), d);
  }
  const iws_proximity_reading& read() {
    iws_world_step(w.get());
    return state(w.get(), id).proximity[0];
  }
};

}  // namespace

TEST_CASE("sensor: range limits give no-return and too-close readings", "[sensor][model]") {
  iws_proximity_model m = iws_proximity_model_preset(IWS_PRESET_SRF08);
  {
    Facing f(m, 7.0, false);
    const iws_proximity_reading& r = f.read();
    CHECK(r.status == IWS_PROX_NO_RETURN);
    CHECK(r.value == 0.0);  // the SRF08 reports 0 for no echo
    CHECK(r.distance == -1);
  }
  {
    Facing f(m, 0.02, false);
    const iws_proximity_reading& r = f.read();
    CHECK(r.status == IWS_PROX_TOO_CLOSE);
    CHECK_THAT(r.value, WithinAbs(0.03, 1e-12));
    CHECK_THAT(r.distance, WithinAbs(0.02, 1e-12));
  }
  {
    Facing f(m, 2.346, false);
    const iws_proximity_reading& r = f.read();
    CHECK(r.status == IWS_PROX_OK);
    CHECK_THAT(r.value, WithinAbs(2.35, 1e-12));  // 1 cm steps
  }
  {
    iws_proximity_model cr = iws_proximity_model_preset(IWS_PRESET_CIBERRATO_IR);
    Facing f(cr, 4.5, false);
    CHECK_THAT(f.read().value, WithinAbs(0.2, 1e-12));  // round(1/4.5, 0.1)
  }
}

TEST_CASE("sensor: Gaussian noise has the stated mean and deviation", "[sensor][noise]") {
  iws_proximity_model m = iws_proximity_model_preset(IWS_PRESET_DISTANCE);
  m.noise_sd = 0.05;
  Facing f(m, 2.0, true);
  const int n = 20000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double v = f.read().value;
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  // Sampling error: mean 0.05/sqrt(n) = 0.00035 (bound ~5 sigma); deviation ~0.5% (bound 6 sigma).
  CHECK_THAT(mean, WithinAbs(2.0, 0.0018));
  CHECK_THAT(sd, WithinRel(0.05, 0.03));
  // With noise off the same sensor reads the exact distance every time.
  Facing quiet(m, 2.0, false);
  for (int i = 0; i < 10; ++i) CHECK(quiet.read().value == 2.0);
}

TEST_CASE("sensor: dropout loses the stated fraction of readings", "[sensor][noise]") {
  iws_proximity_model m = iws_proximity_model_preset(IWS_PRESET_HCSR04);
  m.dropout = 0.3;
  Facing f(m, 1.0, true);
  const int n = 20000;
  int lost = 0;
  for (int i = 0; i < n; ++i) {
    const iws_proximity_reading& r = f.read();
    if (r.status == IWS_PROX_DROPOUT) {
      ++lost;
      REQUIRE(r.value == m.no_return);
    }
  }
  CHECK_THAT((double)lost / n, WithinAbs(0.3, 0.02));  // sigma 0.0032
}

TEST_CASE("sensor: quantisation rounds to the model's step", "[sensor][noise]") {
  iws_proximity_model m = iws_proximity_model_preset(IWS_PRESET_CIBERRATO_IR);
  Facing f(m, 1.7, true);
  for (int i = 0; i < 200; ++i) {
    const double v = f.read().value;
    CHECK_THAT(v * 10 - std::round(v * 10), WithinAbs(0, 1e-9));
  }
}

TEST_CASE("sensor: other robots are seen, the robot's own body is not", "[sensor]") {
  MapPtr map = empty_map(40, 40);
  WorldPtr w = make_world(map.get());
  iws_robot_def d = robot(10, 20, 0);
  d.sensors[0] = iws_proximity_def_preset(0, -0.2, 0, 0, IWS_PRESET_DISTANCE);  // inside its body
  int id = add(w.get(), d);
  add(w.get(), robot(14, 20, deg(90)));  // its near face at x = 13.5
  iws_world_step(w.get());
  CHECK_THAT(state(w.get(), id).proximity[0].distance, WithinAbs(13.5 - 9.8, 1e-12));
}

TEST_CASE("sensor: compass and GPS carry the seed's Table 3.1 noise", "[sensor][nav]") {
  MapPtr map = empty_map(40, 40);
  WorldPtr w = make_world(map.get(), true, 5);
  int id = add(w.get(), robot(10, 20, deg(30)));
  const int n = 20000;
  double c = 0, c2 = 0, g = 0, g2 = 0;
  for (int i = 0; i < n; ++i) {
    iws_world_step(w.get());
    const double dc = state(w.get(), id).compass - deg(30);
    const double dg = state(w.get(), id).gps_x - 10;
    c += dc, c2 += dc * dc, g += dg, g2 += dg * dg;
  }
  CHECK_THAT(std::sqrt(c2 / n - (c / n) * (c / n)), WithinRel(deg(2.0), 0.03));
  CHECK_THAT(std::sqrt(g2 / n - (g / n) * (g / n)), WithinRel(0.5, 0.03));
  CHECK_THAT(c / n, WithinAbs(0, 5 * deg(2.0) / std::sqrt(n)));
}

TEST_CASE("sensor: a beacon is hidden behind a wall at least as tall as it", "[sensor][beacon]") {
  iws_error err;
  MapPtr map = empty_map(30, 14);
  REQUIRE(iws_map_add_beacon(map.get(), iws_beacon{25, 7, 2.0}, &err) == IWS_OK);
  REQUIRE(iws_map_add_box(map.get(), 3.0, 15, 6, 16, 8, &err) == IWS_OK);   // taller: hides
  REQUIRE(iws_map_add_box(map.get(), 1.0, 15, 9, 16, 11, &err) == IWS_OK);  // lower: not
  WorldPtr w = make_world(map.get());
  int behind = add(w.get(), robot(5, 7, 0));
  int over_low = add(w.get(), robot(5, 13, 0));  // its line of sight crosses the low box
  int clear = add(w.get(), robot(5, 2, deg(90)));
  iws_world_step(w.get());
  CHECK(state(w.get(), behind).beacon_count == 1);
  CHECK(state(w.get(), behind).beacon_visible[0] == 0);
  CHECK(state(w.get(), over_low).beacon_visible[0] == 1);
  REQUIRE(state(w.get(), clear).beacon_visible[0] == 1);
  // Relative to the heading: from (5, 2) facing +y, the beacon at (25, 7) is to the right.
  CHECK_THAT(state(w.get(), clear).beacon_angle[0],
             WithinAbs(std::atan2(5.0, 20.0) - deg(90), 1e-12));
}

TEST_CASE("sensor: ground reports the target whose disc holds the centre", "[sensor][ground]") {
  iws_error err;
  MapPtr map = empty_map(30, 14);
  REQUIRE(iws_map_add_target(map.get(), iws_target{5, 7, 1.0}, &err) == IWS_OK);
  REQUIRE(iws_map_add_target(map.get(), iws_target{20, 7, 2.0}, &err) == IWS_OK);
  WorldPtr w = make_world(map.get());
  int a = add(w.get(), robot(5.5, 7, 0, 0.4, 0.4));
  int b = add(w.get(), robot(21.9, 7, 0, 0.4, 0.4));
  int c = add(w.get(), robot(12, 7, 0, 0.4, 0.4));
  iws_world_step(w.get());
  CHECK(state(w.get(), a).ground == 0);
  CHECK(state(w.get(), b).ground == 1);
  CHECK(state(w.get(), c).ground == -1);
}

TEST_CASE("sensor: the whole-body ground rule wants the body inside the target", "[sensor][ground]") {
  iws_error err;
  MapPtr map = empty_map(30, 14);
  REQUIRE(iws_map_add_target(map.get(), iws_target{5, 7, 1.0}, &err) == IWS_OK);
  REQUIRE(iws_map_add_target(map.get(), iws_target{20, 7, 2.0}, &err) == IWS_OK);
  WorldPtr w = make_world(map.get());
  auto whole = [](iws_robot_def d) {
    d.nav.ground_rule = IWS_GROUND_WHOLE_BODY;
    return d;
  };
  // A disc of radius 0.5 (Ciber-Rato's robot): inside while its centre is within 1 - 0.5 = 0.5.
  const int disc_in = add(w.get(), whole(disc(5.49, 7, 0)));
  const int disc_out = add(w.get(), whole(disc(5, 7.51, 0)));       // the centre is in, the rim out
  const int disc_centre = add(w.get(), disc(5.2, 6.51, 0));  // 0.529 off: in by the seed's rule only
  // A 1.0 x 0.6 rectangle 1.45 m from the 2 m target's centre: turned 45 degrees, a corner is out.
  const int rect_in = add(w.get(), whole(robot(21.45, 7, 0, 1.0, 0.6)));  // farthest corner 1.973
  const int rect_out = add(w.get(), whole(robot(21.45, 7, deg(45), 1.0, 0.6)));  // 2.021: out
  iws_world_step(w.get());
  CHECK(state(w.get(), disc_in).ground == 0);
  CHECK(state(w.get(), disc_out).ground == -1);
  CHECK(state(w.get(), disc_centre).ground == 0);
  CHECK(state(w.get(), rect_in).ground == 1);
  CHECK(state(w.get(), rect_out).ground == -1);
  // The rule is part of the robot's definition: checked, and parsed from a registration.
  iws_robot_def d = disc(1, 1, 0);
  d.nav.ground_rule = (iws_ground_rule)7;
  CHECK(iws_robot_def_check(&d, &err) == IWS_ERR_VALUE);
  CHECK(std::string(err.message) == "ground rule 7 is neither centre nor whole body");
  const std::string xml = "<Robot Name=\"c\" Ground=\"WholeBody\"/>";
  REQUIRE(iws_robot_def_parse(xml.data(), xml.size(), "g.xml", &d, nullptr, &err) == IWS_OK);
  CHECK(d.nav.ground_rule == IWS_GROUND_WHOLE_BODY);
  const std::string bad = "<Robot Name=\"c\"\n  Ground=\"Inside\"/>";
  CHECK(iws_robot_def_parse(bad.data(), bad.size(), "g.xml", &d, nullptr, &err) == IWS_ERR_VALUE);
  CHECK(std::string(err.message) == "g.xml:2:3: Ground=\"Inside\" is neither Centre nor WholeBody");
}

TEST_CASE("sense: readings at the current pose without a step, and nothing after it changes",
          "[sensor][sense]") {
  MapPtr map = empty_map(20, 10);
  // With noise: a world sensed three times before it runs ends where an unsensed one does.
  WorldPtr a = make_world(map.get(), true, 5), b = make_world(map.get(), true, 5);
  for (iws_world* w : {a.get(), b.get()}) {
    add(w, ciber_robot(5, 5, 0));
    add(w, ciber_robot(7, 5, 3.1));
  }
  REQUIRE(state(a.get(), 1).proximity[0].status == IWS_PROX_NO_RETURN);  // nothing read yet
  for (int k = 0; k < 3; ++k) iws_world_sense(a.get());
  const iws_robot_state sensed = state(a.get(), 1);
  CHECK(sensed.proximity[0].status == IWS_PROX_OK);  // it sees robot 2 ahead
  CHECK(sensed.x == 5.0);
  CHECK(iws_world_time(a.get()) == 0.0);  // no step
  iws_world_sense(a.get());
  CHECK(state(a.get(), 1).proximity[0].value == sensed.proximity[0].value);  // the same draw
  for (iws_world* w : {a.get(), b.get()}) {
    iws_world_set_motors(w, 1, 0.1, 0.12);
    for (int k = 0; k < 20; ++k) iws_world_step(w);
  }
  CHECK(iws_world_hash(a.get()) == iws_world_hash(b.get()));
  // Without noise, what it reads is what a step that moves nothing reads.
  WorldPtr c = make_world(map.get()), d = make_world(map.get());
  for (iws_world* w : {c.get(), d.get()}) {
    add(w, ciber_robot(5, 5, 0.3));
    add(w, robot(8, 5.5, 1.0, 1.2, 0.7));
  }
  iws_world_sense(c.get());
  iws_world_step(d.get());  // no motors: nothing moves
  for (int id : {1, 2})
    for (int k = 0; k < state(c.get(), id).proximity_count; ++k) {
      CHECK(state(c.get(), id).proximity[k].value == state(d.get(), id).proximity[k].value);
      CHECK(state(c.get(), id).proximity[k].distance == state(d.get(), id).proximity[k].distance);
    }
}
