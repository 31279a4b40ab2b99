// SPDX-License-Identifier: MIT
// Determinism: golden hashes, seeds, snapshot and restore.
#include <cstdio>
#include <vector>

#include "cases.hpp"
#include "support.hpp"

using namespace iwtest;

namespace {

// The golden values: change them only on purpose, with the reason in the commit.
constexpr uint64_t kGoldenLiacc = 0xb342c90b521dacc8ull;
constexpr uint64_t kGoldenCrowd = 0x1c58c6a896c7f404ull;

uint64_t run_case(const char* name, uint64_t seed, int steps) {
  iwcli::Case c;
  std::string err;
  INFO(err);
  REQUIRE(iwcli::build_case(name, maps_dir(), seed, &c, &err));
  for (int s = 0; s < steps; ++s) {
    iwcli::wander(c.world, c.ids);
    iws_world_step(c.world);
  }
  return iws_world_hash(c.world);
}

// On a mismatch the new value is printed, so an intended model change updates it on purpose.
void check_golden(const char* what, uint64_t got, uint64_t golden) {
  if (got != golden)
    std::printf("golden hash of %s changed: now 0x%016llxull\n", what, (unsigned long long)got);
  CHECK(got == golden);
}

}  // namespace

TEST_CASE("determinism: golden state hashes of the bench cases", "[determinism][golden]") {
  check_golden("liacc-1, seed 1, 3000 steps", run_case("liacc-1", 1, 3000), kGoldenLiacc);
  check_golden("crowd-100, seed 7, 300 steps", run_case("crowd-100", 7, 300), kGoldenCrowd);
}

TEST_CASE("determinism: the same seed gives the same hash, another seed another", "[determinism]") {
  const uint64_t a = run_case("liacc-1", 11, 500);
  CHECK(run_case("liacc-1", 11, 500) == a);
  CHECK(run_case("liacc-1", 12, 500) != a);
}

TEST_CASE("determinism: a restored snapshot continues bit-identically", "[determinism][snapshot]") {
  iwcli::Case c;
  std::string err;
  REQUIRE(iwcli::build_case("crowd-100", maps_dir(), 3, &c, &err));
  auto run = [&](int n) {
    for (int s = 0; s < n; ++s) {
      iwcli::wander(c.world, c.ids);
      if (s % 7 == 0) iws_world_say(c.world, c.ids[(size_t)s % c.ids.size()], "hello", 5);
      iws_world_step(c.world);
    }
  };
  run(120);
  const size_t size = iws_world_snapshot(c.world, nullptr, 0);
  REQUIRE(size > 0);
  std::vector<unsigned char> snap(size);
  REQUIRE(iws_world_snapshot(c.world, snap.data(), snap.size()) == size);
  const uint64_t at_snapshot = iws_world_hash(c.world);
  run(150);
  const uint64_t later = iws_world_hash(c.world);
  REQUIRE(later != at_snapshot);
  iws_error e;
  REQUIRE(iws_world_restore(c.world, snap.data(), snap.size(), &e) == IWS_OK);
  CHECK(iws_world_hash(c.world) == at_snapshot);
  run(150);
  CHECK(iws_world_hash(c.world) == later);

  // Into a fresh world with the same robots: the same continuation.
  iwcli::Case fresh;
  REQUIRE(iwcli::build_case("crowd-100", maps_dir(), 3, &fresh, &err));
  REQUIRE(iws_world_restore(fresh.world, snap.data(), snap.size(), &e) == IWS_OK);
  for (int s = 0; s < 150; ++s) {
    iwcli::wander(fresh.world, fresh.ids);
    if (s % 7 == 0) iws_world_say(fresh.world, fresh.ids[(size_t)s % fresh.ids.size()], "hello", 5);
    iws_world_step(fresh.world);
  }
  CHECK(iws_world_hash(fresh.world) == later);
}

TEST_CASE("determinism: a snapshot that does not fit is refused and changes nothing",
          "[determinism][snapshot]") {
  iwcli::Case c, other;
  std::string err;
  REQUIRE(iwcli::build_case("crowd-100", maps_dir(), 3, &c, &err));
  REQUIRE(iwcli::build_case("liacc-1", maps_dir(), 3, &other, &err));
  std::vector<unsigned char> snap(iws_world_snapshot(c.world, nullptr, 0));
  iws_world_snapshot(c.world, snap.data(), snap.size());
  for (int s = 0; s < 10; ++s) iws_world_step(c.world);
  const uint64_t before = iws_world_hash(c.world);
  iws_error e;
  CHECK(iws_world_restore(c.world, snap.data(), snap.size() - 1, &e) == IWS_ERR_STATE);
  CHECK(iws_world_hash(c.world) == before);
  std::vector<unsigned char> corrupt = snap;
  corrupt[0] ^= 0xFF;
  CHECK(iws_world_restore(c.world, corrupt.data(), corrupt.size(), &e) == IWS_ERR_STATE);
  CHECK_THAT(e.message, Catch::Matchers::Contains("not an iwsim snapshot"));
  CHECK(iws_world_restore(other.world, snap.data(), snap.size(), &e) == IWS_ERR_STATE);
  CHECK_THAT(e.message, Catch::Matchers::Contains("robots"));
  CHECK(iws_world_hash(c.world) == before);
}

TEST_CASE("determinism: a snapshot needs the same encoders and navigation sensors",
          "[determinism][snapshot]") {
  // Each of these changes what a step does with the same state, so each must refuse the image.
  auto variant = [](int which) {
    iws_robot_def d = robot(5, 5, 0);
    if (which == 1) d.nav.compass_noise *= 2;
    if (which == 2) d.encoder.slip_sd = 0.01;
    if (which == 3) d.encoder.ticks_per_rev = 2048;
    if (which == 4) d.nav.sensors &= ~IWS_SENSE_GPS;
    if (which == 5) d.nav.ground_rule = IWS_GROUND_WHOLE_BODY;
    return d;
  };
  MapPtr map = empty_map(10, 10);
  WorldPtr source = make_world(map.get());
  add(source.get(), variant(0));
  iws_world_set_motors(source.get(), 1, 0.1, 0.05);
  for (int s = 0; s < 5; ++s) iws_world_step(source.get());
  std::vector<unsigned char> snap(iws_world_snapshot(source.get(), nullptr, 0));
  iws_world_snapshot(source.get(), snap.data(), snap.size());
  iws_error e;
  for (int which = 0; which <= 5; ++which) {
    WorldPtr w = make_world(map.get());
    add(w.get(), variant(which));
    const iws_status st = iws_world_restore(w.get(), snap.data(), snap.size(), &e);
    INFO("variant " << which);
    if (which == 0) {
      CHECK(st == IWS_OK);
      CHECK(iws_world_hash(w.get()) == iws_world_hash(source.get()));
    } else {
      CHECK(st == IWS_ERR_STATE);
      CHECK(std::string(e.message) == "robot 1 differs from the snapshot's");
    }
  }
}

TEST_CASE("determinism: the spatial index's cell size and refits never change results",
          "[determinism][index]") {
  // A 100 m hall: the limits are far, and pillars stand 12 to 19 m from the robot with the 20 m
  // Ciber-Rato IRs, so only an index that really covers its reach lets it see them. Chairs with
  // short sonars drive around it; the long-range robot's arrival rebuilds the sensing index.
  MapPtr map = empty_map(100, 100);
  iws_error err;
  for (int k = 0; k < 8; ++k) {
    const double a = deg(45 * k), r = 12 + k;
    const double x = 50 + r * std::cos(a), y = 50 + r * std::sin(a);
    REQUIRE(iws_map_add_box(map.get(), 1, x - 0.3, y - 0.3, x + 0.3, y + 0.3, &err) == IWS_OK);
  }
  auto run = [&](double cell, bool long_range_first, std::vector<double>* far_readings) {
    iws_world_def def = iws_world_def_default();
    def.cell_size = cell;
    def.seed = 21;
    iws_world* raw = nullptr;
    REQUIRE(iws_world_create(&def, map.get(), &raw, nullptr) == IWS_OK);
    WorldPtr w(raw);
    iws_robot_def far = iws_robot_def_prototype(IWS_PRESET_CIBERRATO_IR);
    far.id = 9, far.x = 50, far.y = 50, far.dir = deg(10);
    if (long_range_first) add(w.get(), far);
    for (int k = 0; k < 6; ++k) {
      iws_robot_def d = iws_robot_def_prototype(IWS_PRESET_HCSR04);
      d.id = k + 1;
      d.x = 44 + 2 * k, d.y = 45 + 0.5 * k, d.dir = deg(37 * k);
      add(w.get(), d);
    }
    if (!long_range_first) add(w.get(), far);
    for (int s = 0; s < 200; ++s) {
      for (int id = 1; id <= 6; ++id) iws_world_set_motors(w.get(), id, 0.15, 0.12 - 0.01 * id);
      iws_world_set_motors(w.get(), 9, -0.05, 0.05);  // spins in place, sweeping its cones
      iws_world_step(w.get());
      if (far_readings)
        for (int k = 0; k < 8; ++k)
          far_readings->push_back(state(w.get(), 9).proximity[k].distance);
    }
    return iws_world_hash(w.get());
  };
  std::vector<double> far_readings;
  const uint64_t ref = run(2.0, false, &far_readings);
  int pillars_seen = 0;
  for (double d : far_readings) pillars_seen += d > 11;
  CHECK(pillars_seen > 100);  // the far robot does see the distant pillars
  CHECK(run(0.7, false, nullptr) == ref);
  CHECK(run(5.0, false, nullptr) == ref);
  CHECK(run(2.0, true, nullptr) == ref);
  CHECK(run(11.0, true, nullptr) == ref);
}

TEST_CASE("determinism: a step on 1, 2, 3 or 8 threads gives the same world, hash for hash",
          "[determinism][threads]") {
  // crowd-10k: enough robots that every count here really splits them (a pass runs on the pool
  // from 512 robots a thread). Messages too, and a snapshot's bytes.
  std::vector<uint64_t> hashes, sizes;
  std::vector<std::vector<unsigned char>> snaps;
  for (int threads : {1, 2, 3, 8}) {
    iwcli::Case c;
    std::string err;
    INFO(err);
    REQUIRE(iwcli::build_case("crowd-10k", maps_dir(), 5, &c, &err, threads));
    for (int s = 0; s < 15; ++s) {
      iwcli::wander(c.world, c.ids);
      iws_world_say(c.world, c.ids[(size_t)(s * 37) % c.ids.size()], "hi", 2);
      iws_world_step(c.world);
    }
    hashes.push_back(iws_world_hash(c.world));
    const iws_world_counters k = iws_world_get_counters(c.world);
    sizes.push_back(k.blocked_moves * 1000003ull + k.messages_sent);
    std::vector<unsigned char> snap(iws_world_snapshot(c.world, nullptr, 0));
    REQUIRE(iws_world_snapshot(c.world, snap.data(), snap.size()) == snap.size());
    snaps.push_back(snap);
  }
  for (size_t k = 1; k < hashes.size(); ++k) {
    CHECK(hashes[k] == hashes[0]);
    CHECK(sizes[k] == sizes[0]);
    CHECK(snaps[k] == snaps[0]);
  }
}

TEST_CASE("determinism: the thread count is checked", "[determinism][threads]") {
  MapPtr map = empty_map(10, 10);
  iws_world_def def = iws_world_def_default();
  iws_world* w = nullptr;
  iws_error err;
  def.threads = 0;
  CHECK(iws_world_create(&def, map.get(), &w, &err) == IWS_ERR_VALUE);
  def.threads = IWS_MAX_THREADS + 1;
  CHECK(iws_world_create(&def, map.get(), &w, &err) == IWS_ERR_VALUE);
  def.threads = IWS_MAX_THREADS;
  REQUIRE(iws_world_create(&def, map.get(), &w, &err) == IWS_OK);
  iws_world_step(w);
  iws_world_destroy(w);
}
