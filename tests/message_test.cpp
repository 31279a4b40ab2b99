// SPDX-License-Identifier: MIT
// Robot-to-robot messages through the world (seed 3.3.4).
#include <string>

#include "support.hpp"

using namespace iwtest;

TEST_CASE("messages: delivered within 8 m, speaker included, in sender id order", "[messages]") {
  MapPtr map = empty_map(40, 40);
  WorldPtr w = make_world(map.get());
  int a = add(w.get(), robot(10, 10, 0));
  int b = add(w.get(), robot(17.9, 10, 0));  // 7.9 m from a
  int c = add(w.get(), robot(18.1, 10, 0));  // 8.1 m from a
  REQUIRE(iws_world_say(w.get(), c, "from c", 6) == IWS_OK);
  REQUIRE(iws_world_say(w.get(), a, "first", 5) == IWS_OK);
  REQUIRE(iws_world_say(w.get(), a, "from a", 6) == IWS_OK);  // replaces "first"
  iws_world_step(w.get());
  iws_message m[8];
  REQUIRE(iws_world_messages(w.get(), a, m, 8) == 1);
  CHECK(std::string(m[0].text, m[0].length) == "from a");
  REQUIRE(iws_world_messages(w.get(), b, m, 8) == 2);
  CHECK(m[0].from == a);
  CHECK(m[1].from == c);
  CHECK(std::string(m[1].text, m[1].length) == "from c");
  REQUIRE(iws_world_messages(w.get(), c, m, 8) == 1);
  CHECK(m[0].from == c);
  iws_world_step(w.get());  // said once: heard once
  CHECK(iws_world_messages(w.get(), b, m, 8) == 0);
}

TEST_CASE("messages: at most 100 bytes sent and 400 received per step", "[messages]") {
  MapPtr map = empty_map(40, 40);
  WorldPtr w = make_world(map.get());
  std::string big(100, 'x');
  int ids[6];
  for (int i = 0; i < 6; ++i) ids[i] = add(w.get(), robot(5 + 1.5 * i, 10, 0));
  CHECK(iws_world_say(w.get(), ids[0], std::string(101, 'y').data(), 101) == IWS_ERR_ARGUMENT);
  for (int i = 0; i < 6; ++i) REQUIRE(iws_world_say(w.get(), ids[i], big.data(), 100) == IWS_OK);
  iws_world_step(w.get());
  iws_message m[8];
  CHECK(iws_world_messages(w.get(), ids[3], m, 8) == 4);  // 4 x 100 bytes fit; 2 dropped
  CHECK(m[3].from == ids[3]);
  const iws_world_counters k = iws_world_get_counters(w.get());
  CHECK(k.messages_sent == 6);
  CHECK(k.messages_delivered == 6 * 4);
  CHECK(k.messages_dropped == 6 * 2);
}

TEST_CASE("messages: the range is configurable", "[messages]") {
  MapPtr map = empty_map(40, 40);
  iws_world_def def = iws_world_def_default();
  def.message_range = 2.0;
  iws_world* raw = nullptr;
  REQUIRE(iws_world_create(&def, map.get(), &raw, nullptr) == IWS_OK);
  WorldPtr w(raw);
  int a = add(w.get(), robot(10, 10, 0));
  int b = add(w.get(), robot(12.5, 10, 0));
  iws_world_say(w.get(), a, "hi", 2);
  iws_world_step(w.get());
  CHECK(iws_world_messages(w.get(), b, nullptr, 0) == 0);
  CHECK(iws_world_messages(w.get(), a, nullptr, 0) == 1);
}
