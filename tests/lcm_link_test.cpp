// SPDX-License-Identifier: MIT
// The world link (bridge/src/world_link.*) over real LCM multicast. This executable runs only
// inside a private network namespace (tests/in_netns.sh): DESIGN.md's network rule.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <string>

#include <vector>

#include "iwsim_register_t.h"
#include "iwsim_world_report_t.h"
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

namespace {

// A good message's bytes with the big-endian int32 at `at` replaced.
std::vector<uint8_t> with_int32(std::vector<uint8_t> b, size_t at, int32_t v) {
  for (int k = 0; k < 4; ++k) b[at + (size_t)k] = (uint8_t)((uint32_t)v >> (24 - 8 * k));
  return b;
}

}  // namespace

TEST_CASE("a REGISTER whose string length is -1 is dropped and counted; the server goes on",
          "[lcm][hostile]") {
  Bus server(0), agent(3);
  std::vector<std::string> registered;
  iwb::WorldHost host;
  REQUIRE(host.open(&server.out, [&](int, int64_t, const std::string& xml) { registered.push_back(xml); },
                    [](const iwb::Drive&) {}));
  char xml[] = "<Robot Id=\"3\"/>";
  const iwsim_register_t reg{0, 3, 42, xml};
  const auto good = iwb::encode(reg, iwsim_register_t_encoded_size, iwsim_register_t_encode);
  agent.out.emit("IWSIM/3/REGISTER", 0, with_int32(good, 28, -1));  // crashed iwsimd --lcm
  agent.out.emit("IWSIM/3/REGISTER", 0, with_int32(good, 28, 1 << 30));
  agent.out.emit("IWSIM/3/DRIVE", 0, std::vector<uint8_t>(good.begin(), good.begin() + 12));
  agent.out.emit("IWSIM/3/REGISTER", 0, good);
  handle_until(server.out, [&] { return !registered.empty(); });
  REQUIRE(registered.size() == 1);
  CHECK(registered[0] == xml);
  CHECK(host.bad_messages() == 3);
  host.close();
}

TEST_CASE("a WORLD whose count is -1 is dropped and counted; the bridge keeps its last report",
          "[lcm][hostile]") {
  Bus server(0), bridge(5);
  iwb::WorldHost host;
  REQUIRE(host.open(&server.out, [](int, int64_t, const std::string&) {}, [](const iwb::Drive&) {}));
  iwb::WorldClient client;
  std::string err;
  REQUIRE(client.open(&bridge.out, 5, &err));
  iwb::WorldReport r;
  r.robot = 5, r.cycle = 1, r.utime = 100000, r.x = 2.5, r.count = 1;
  host.report(r);
  for (int k = 0; k < 500 && !client.has_report(); ++k) client.poll(10);
  REQUIRE(client.report().cycle == 1);
  int8_t kind[] = {0}, status[] = {0};
  int32_t value[] = {5};
  const iwsim_world_report_t m{200000, 5, 2, 9.0, 0, 0, {0, 0}, 0, 0, 1, kind, status, value};
  const auto good = iwb::encode(m, iwsim_world_report_t_encoded_size, iwsim_world_report_t_encode);
  server.out.emit("IWSIM/5/WORLD", 200000, with_int32(good, 65, -1));  // killed a running bridge
  for (int k = 0; k < 500 && client.bad_messages() < 1; ++k) client.poll(10);
  CHECK(client.bad_messages() == 1);
  CHECK(client.report().cycle == 1);
  CHECK(client.report().x == 2.5);
  client.close();
  host.close();
}
