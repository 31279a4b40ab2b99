// SPDX-License-Identifier: MIT
// The sensor scan's forms (one sensor at a time; four with AVX2; eight with AVX-512) give the same
// readings bit for bit, every step, in worlds that use every path of the scan: rectangles, discs,
// Ciber-Rato's geometry, its long-range two-pass scan, more than eight sensors, counts that are
// not multiples of four.
#include <cstring>
#include <vector>

#include "cases.hpp"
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

}  // namespace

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
