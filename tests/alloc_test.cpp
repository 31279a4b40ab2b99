// SPDX-License-Identifier: MIT
// No heap allocation inside a step: malloc and friends are counted over 10,000 steps of worlds
// that use every part of the step (sensors, collisions, Real robots, messages, noise).
#include <cstdlib>
#include <cstring>

#include "cases.hpp"
#include "support.hpp"

extern "C" void* __libc_malloc(size_t);
extern "C" void* __libc_calloc(size_t, size_t);
extern "C" void* __libc_realloc(void*, size_t);
extern "C" void __libc_free(void*);

static volatile bool g_counting = false;
static volatile long g_allocs = 0;

extern "C" void* malloc(size_t n) {
  if (g_counting) ++g_allocs;
  return __libc_malloc(n);
}
extern "C" void* calloc(size_t n, size_t k) {
  if (g_counting) ++g_allocs;
  return __libc_calloc(n, k);
}
extern "C" void* realloc(void* p, size_t n) {
  if (g_counting) ++g_allocs;
  return __libc_realloc(p, n);
}
extern "C" void free(void* p) { __libc_free(p); }

using namespace iwtest;

TEST_CASE("alloc: the counter sees allocations", "[alloc]") {
  g_allocs = 0;
  g_counting = true;
  void* volatile p = std::malloc(64);  // volatile: the compiler may not elide the pair
  char* volatile q = new char[32];
  g_counting = false;
  std::free(p);
  delete[] q;
  CHECK(g_allocs == 2);
}

TEST_CASE("alloc: 10,000 steps allocate nothing", "[alloc]") {
  iwcli::Case crowd;
  std::string err;
  REQUIRE(iwcli::build_case("crowd-100", maps_dir(), 5, &crowd, &err));
  MapPtr map = load_map(maps_dir() + "/ThesisExampleMap.xml");
  WorldPtr w = make_world(map.get(), true, 9);
  iws_robot_def real = iws_robot_def_prototype(IWS_PRESET_GP2D12);
  real.type = IWS_ROBOT_REAL;
  real.x = 5, real.y = 7;
  int rid = add(w.get(), real);
  iws_robot_def chair = iws_robot_def_prototype(IWS_PRESET_SRF08);
  chair.x = 3, chair.y = 3;
  chair.encoder.slip_sd = 0.02;
  chair.nav.motor_noise = 0.015;
  int cid = add(w.get(), chair);
  g_allocs = 0;
  g_counting = true;
  for (int s = 0; s < 10000; ++s) {
    iwcli::wander(crowd.world, crowd.ids);
    if (s % 3 == 0) iws_world_say(crowd.world, crowd.ids[(size_t)s % crowd.ids.size()], "x", 1);
    iws_world_step(crowd.world);
    iws_world_set_pose(w.get(), rid, 5 + 0.001 * (s % 1000), 7, 0.01 * s);
    iws_world_set_motors(w.get(), cid, 0.15, 0.1);
    iws_world_say(w.get(), cid, "hello", 5);
    iws_world_step(w.get());
    (void)iws_world_robot_state(w.get(), cid);
  }
  g_counting = false;
  CHECK(g_allocs == 0);
  CHECK(iws_world_get_counters(crowd.world).messages_delivered > 0);
}

TEST_CASE("alloc: steps on four threads allocate nothing", "[alloc][threads]") {
  iwcli::Case crowd;
  std::string err;
  REQUIRE(iwcli::build_case("crowd-10k", maps_dir(), 5, &crowd, &err, 4));
  iws_world_step(crowd.world);  // the first step after building
  g_allocs = 0;
  g_counting = true;
  for (int s = 0; s < 10; ++s) {
    iwcli::wander(crowd.world, crowd.ids);
    iws_world_step(crowd.world);
  }
  g_counting = false;
  CHECK(g_allocs == 0);
}
