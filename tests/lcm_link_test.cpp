// SPDX-License-Identifier: MIT
// The world link (bridge/src/world_link.*) over real LCM multicast. This executable runs only
// inside a private network namespace (tests/in_netns.sh): DESIGN.md's network rule.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <string>

#include "world_link.hpp"

namespace {

const char* kBus = "udpm://239.255.76.67:7667?ttl=0";

// A process's LCM end on the namespace's bus.
struct Bus {
  iwb::LcmOut out;
  explicit Bus(int robot) {
    std::string err;
    REQUIRE(out.open(kBus, "", robot, &err));
  }
  ~Bus() { out.close(); }
};

// Long enough for LCM's receive thread to read everything sent so far off the socket while the
// handling thread is away, as on a busy machine.
void away() { usleep(300 * 1000); }

// Handles what comes in until done() or 5 s pass (a loaded machine's receive thread may still be
// reading). A message LCM dropped never comes: the wait cannot hide a loss.
template <class Done>
void handle_until(iwb::LcmOut& bus, Done done) {
  for (int k = 0; k < 500 && !done(); ++k) lcm_handle_timeout(bus.lcm(), 10);
}

}  // namespace

TEST_CASE("a server busy while 40 bridges drive loses none of their drives", "[lcm]") {
  Bus server(0), bridges(0);
  int drives = 0;
  int64_t robots = 0;  // the sum of their ids
  iwb::WorldHost host;
  REQUIRE(host.open(&server.out, [](int, int64_t, const std::string&) {},
                    [&](const iwb::Drive& d) { ++drives, robots += d.robot; }));
  REQUIRE(host.fd() >= 0);  // the receive side is up before anything is sent
  for (int id = 1; id <= 40; ++id) {
    iwb::WorldClient c;
    std::string err;
    REQUIRE(c.open(&bridges.out, id, &err));
    iwb::Drive d = c.answer();
    d.cycle = 0, d.left = 0.5, d.right = 0.5;
    c.drive(d);
    c.close();
  }
  away();
  host.handle(1000);
  handle_until(server.out, [&] { return drives >= 40; });
  CHECK(drives == 40);  // LCM's default queue of 30 per subscription would keep the first 30
  CHECK(robots == 40 * 41 / 2);
  host.close();
}

TEST_CASE("a bridge that falls 40 cycles behind gets the newest report", "[lcm]") {
  Bus server(0), bridge(7);
  iwb::WorldHost host;
  REQUIRE(host.open(&server.out, [](int, int64_t, const std::string&) {}, [](const iwb::Drive&) {}));
  iwb::WorldClient client;
  std::string err;
  REQUIRE(client.open(&bridge.out, 7, &err));
  REQUIRE(client.fd() >= 0);
  for (int64_t cycle = 1; cycle <= 40; ++cycle) {
    iwb::WorldReport r;
    r.robot = 7, r.cycle = cycle, r.utime = cycle * 100000, r.x = 0.1 * (double)cycle;
    host.report(r);
  }
  away();
  int polls = 0;
  for (int k = 0; k < 500 && client.report().cycle < 40; ++k) polls += client.poll(10);
  REQUIRE(client.has_report());
  CHECK(client.report().cycle == 40);
  CHECK(client.report().utime == 4000000);
  CHECK(client.report().x == 0.1 * 40.0);
  CHECK(polls >= 1);
  client.close();
  host.close();
}
