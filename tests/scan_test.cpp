// SPDX-License-Identifier: MIT
// The sensor scan's forms (one sensor at a time; four with AVX2; eight with AVX-512) give the same
// readings bit for bit, every step, in worlds that use every path of the scan: rectangles, discs,
// Ciber-Rato's geometry, its long-range two-pass scan, more than eight sensors, counts that are
// not multiples of four.
#include <cmath>
#include <cstring>
#include <vector>

#include "cases.hpp"
#include "scan_kernels.hpp"
#include "support.hpp"
#include "world_impl.hpp"

using namespace iwtest;

namespace {

// Every proximity reading of every robot, as raw bytes of (status, value, distance).
std::vector<unsigned char> readings(const iws_world* w, const std::vector<int>& ids) {
  std::vector<unsigned char> out;
  for (int id : ids) {
    const iws_robot_state* s = iws_world_robot_state(w, id);
    for (const iws_proximity_reading& p : s->proximity) {
      auto put = [&](const void* v, size_t n) {
        const unsigned char* b = static_cast<const unsigned char*>(v);
        out.insert(out.end(), b, b + n);
      };
      put(&p.status, sizeof p.status);
      put(&p.value, sizeof p.value);
      put(&p.distance, sizeof p.distance);
    }
  }
  return out;
}

// The widths this CPU can run, narrowest first.
std::vector<iws::NearSet::Width> widths() {
  std::vector<iws::NearSet::Width> out{iws::NearSet::kPlain};
  for (iws::NearSet::Width w : {iws::NearSet::kWide4, iws::NearSet::kWide8})
    if (w <= iws::NearSet::widest()) out.push_back(w);
  return out;
}

// Steps two copies of a world, one scanned plainly and one at `width`, comparing every reading
// after every step; returns how many readings saw something.
long compare_widths(iwcli::Case& plain, iwcli::Case& wide, iws::NearSet::Width width, int steps) {
  for (auto& t : plain.world->per_thread) t.near.width = iws::NearSet::kPlain;
  for (auto& t : wide.world->per_thread) t.near.width = width;
  long seen = 0;
  for (int s = 0; s < steps; ++s) {
    iwcli::wander(plain.world, plain.ids);
    iwcli::wander(wide.world, wide.ids);
    iws_world_step(plain.world);
    iws_world_step(wide.world);
    const std::vector<unsigned char> a = readings(plain.world, plain.ids);
    const std::vector<unsigned char> b = readings(wide.world, wide.ids);
    INFO("step " << s);
    REQUIRE(a.size() == b.size());
    REQUIRE(std::memcmp(a.data(), b.data(), a.size()) == 0);
    for (int id : plain.ids)
      for (const iws_proximity_reading& p : iws_world_robot_state(plain.world, id)->proximity)
        seen += p.status == IWS_PROX_OK;
  }
  CHECK(iws_world_hash(plain.world) == iws_world_hash(wide.world));
  return seen;
}

// A mixed world in the seed's IW_LIACC lab: prototype chairs (8 SRF08s), Ciber-Rato discs (4 IR
// sensors, Ciber-Rato's geometry, 20 m: the two-pass scan), and chairs with 5 or 11 distance
// sensors.
void mixed(iwcli::Case* c) {
  MapPtr map = load_map(maps_dir() + "/IW_LIACC.xml");
  iws_world_def def = iws_world_def_default();
  def.seed = 5;
  def.max_robots = 64;
  iws_error err;
  REQUIRE(iws_world_create(&def, map.get(), &c->world, &err) == IWS_OK);
  for (int n = 0; n < 24; ++n) {
    iws_robot_def d = iws_robot_def_prototype(IWS_PRESET_SRF08);
    if (n % 3 == 1) {
      d = ciber_robot(0, 0, 0);
    } else if (n % 3 == 2) {
      // 5 sensors (one group of four and one lane), or 11 (more than one block of eight).
      d = robot(0, 0, 0, 0.9, 0.6, 0.7);
      d.sensor_count = n % 6 == 5 ? 11 : 5;
      const double first = n % 6 == 5 ? -150 : -60;
      for (int k = 0; k < d.sensor_count; ++k)
        d.sensors[k] =
            iws_proximity_def_preset(k, 0.3, 0.0, deg(first + 30 * k), IWS_PRESET_DISTANCE);
    }
    d.id = 0;
    // Spots on a lattice over the lab; those that do not fit are left out.
    const double x = 2.0 + 2.5 * (n % 8), y = 2.0 + 3.0 * (n / 8), dir = deg(37.0 * n);
    if (iws_world_pose_is_free(c->world, &d, x, y, dir) != 1) continue;
    d.x = x, d.y = y, d.dir = dir;
    int id = 0;
    REQUIRE(iws_world_add_robot(c->world, &d, &id, &err) == IWS_OK);
    c->ids.push_back(id);
  }
  REQUIRE(c->ids.size() >= 12);
}

// Checks every cone sensor's distance of robots `check` (indexes) against the minimum over every
// wall edge and every other body in the world, taken exhaustively: the scan's gathering, its
// passes and its bounds may only ever skip what cannot be nearest. Returns the readings that saw
// something.
long compare_exhaustive(const iws_world* w, const std::vector<size_t>& check) {
  long seen = 0;
  for (size_t i : check) {
    const iws::RobotModel& m = w->models[i];
    const iws_robot_state& s = w->state.robots[i].pub;
    const iws::Obb& body = w->scratch[i].next;
    iws::scan::SensorColumns c;
    c.groups = (m.sensor_count + 3) / 4;
    iws::scan::place_plain(m, iws::Vec(s.x, s.y), body.u, body.v, &c);
    for (int k = 0; k < m.sensor_count; ++k) {
      if (m.lanes->geometry[k] != IWS_GEOMETRY_CONE) continue;
      const iws::Wedge wedge = c.wedge(k);
      double best2 = INFINITY;
      for (const iws::Edge& e : w->statics.edges)
        best2 = std::fmin(best2, iws::wedge_segment_distance2(wedge, e.a, e.b));
      for (size_t r = 0; r < w->views.size(); ++r) {
        if (r == i) continue;
        const iws::BodyView& o = w->views[r];
        if (o.radius > 0) {
          best2 = std::fmin(best2, iws::wedge_disc_distance2(wedge, o.centre, o.radius));
          continue;
        }
        for (int e = 0; e < 4; ++e)
          best2 = std::fmin(best2, iws::wedge_segment_distance2(wedge, o.ring[e], o.ring[(e + 1) & 3]));
      }
      const double dist = std::sqrt(best2);
      const double want = dist <= m.lanes->at(iws::SensorLanes::kRange, k) ? dist : -1;
      INFO("robot " << s.id << " sensor " << k << " exhaustive " << want << " scan "
                    << s.proximity[k].distance);
      REQUIRE(std::memcmp(&want, &s.proximity[k].distance, sizeof want) == 0);
      seen += want >= 0;
    }
  }
  return seen;
}

}  // namespace

TEST_CASE("scan: every cone reading is the exhaustive nearest of all walls and bodies",
          "[scan][oracle]") {
  SECTION("mixed: discs, more than eight sensors, odd counts") {
    iwcli::Case c;
    mixed(&c);
    std::vector<size_t> all(c.ids.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = i;
    long seen = 0;
    for (int s = 0; s < 200; ++s) {
      iwcli::wander(c.world, c.ids);
      iws_world_step(c.world);
      seen += compare_exhaustive(c.world, all);
    }
    CHECK(seen > 2000);
  }
  SECTION("crowd-10k: a dense crowd, where the first pass cuts each sensor's reach") {
    iwcli::Case c;
    std::string err;
    REQUIRE(iwcli::build_case("crowd-10k", maps_dir(), 3, &c, &err));
    // Every 97th robot: spread over the hall, a hundred of them.
    std::vector<size_t> some;
    for (size_t i = 0; i < c.ids.size(); i += 97) some.push_back(i);
    long seen = 0;
    for (int s = 0; s < 24; ++s) {
      iwcli::wander(c.world, c.ids);
      iws_world_step(c.world);
      if (s % 3 == 2) seen += compare_exhaustive(c.world, some);
    }
    CHECK(seen > 2000);
  }
}

TEST_CASE("scan: the wide and the plain scans read the crowd alike, bit for bit", "[scan]") {
  if (iws::NearSet::widest() == iws::NearSet::kPlain)
    WARN("this CPU has no AVX2: only the plain scan runs, compared with itself");
  for (iws::NearSet::Width width : widths()) {
    INFO("width " << (int)width);
    iwcli::Case plain, wide;
    std::string err;
    REQUIRE(iwcli::build_case("crowd-100", maps_dir(), 7, &plain, &err));
    REQUIRE(iwcli::build_case("crowd-100", maps_dir(), 7, &wide, &err));
    CHECK(compare_widths(plain, wide, width, 300) > 10000);  // the sonars saw plenty
  }
}

TEST_CASE("scan: the wide and the plain scans agree on discs, Ciber-Rato's rays, odd counts",
          "[scan][disc]") {
  for (iws::NearSet::Width width : widths()) {
    INFO("width " << (int)width);
    iwcli::Case plain, wide;
    mixed(&plain);
    mixed(&wide);
    CHECK(compare_widths(plain, wide, width, 400) > 1000);
  }
}
