// SPDX-License-Identifier: MIT
// iwsimd's reading of an agent's Actions: the quick path for the plain form and the full XML
// parse give the same result wherever the quick one takes the datagram, and it declines the rest.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>

#include "messages.hpp"

namespace {

bool same(const iwsd::Actions& a, const iwsd::Actions& b) {
  return a.has_motors == b.has_motors && a.left == b.left && a.right == b.right &&
         a.has_pose == b.has_pose && a.x == b.x && a.y == b.y && a.dir == b.dir &&
         a.has_say == b.has_say && a.say == b.say && a.leds == b.leds && a.led_mask == b.led_mask &&
         a.requests == b.requests;
}

}  // namespace

TEST_CASE("Actions: the plain form is read quickly, and as the full parse reads it", "[actions]") {
  const std::string taken[] = {
      "<Actions LeftMotor=\"0.05\" RightMotor=\"0.04\"/>",
      std::string("<Actions LeftMotor=\"0.1\" RightMotor=\"-0.1\"/>\0\0", 44),
      "<Actions  LeftMotor=\"0.1\"\tRightMotor=\"2\" EndLed=\"On\" ReturningLed=\"on\"/>\n",
      "<Actions X=\"1.5\" Y=\"-2\" DIR=\"90\" Unknown=\"whatever >\"/>",
      "<Actions LeftMotor=\"0.1\"/>",  // one motor only: no motors
      "<Actions/>"};
  for (const std::string& t : taken) {
    INFO(t);
    iwsd::Actions quick, full;
    REQUIRE(iwsd::parse_simple_actions(t.data(), t.size(), &quick));
    REQUIRE(iwsd::parse_actions_document(t.data(), t.size(), &full));
    CHECK(same(quick, full));
  }
  iwsd::Actions a;
  const std::string leds = taken[2];
  REQUIRE(iwsd::parse_actions(leds.data(), leds.size(), &a));
  CHECK(a.has_motors);
  CHECK(a.right == 2);
  CHECK(a.leds == 1);  // "on" is not "On": off, but named
  CHECK(a.led_mask == 3);
}

TEST_CASE("Actions: anything else is left to the full parse, which decides", "[actions]") {
  struct Case { std::string text; bool valid; };
  const Case declined[] = {
      {"<Actions LeftMotor=\"0.1\" RightMotor=\"0.1\"><Say>hi</Say></Actions>", true},
      {"<Actions LeftMotor=\"0.1\" RightMotor=\"0.1\"></Actions>", true},
      {"<Actions LeftMotor=\"1&#46;5\" RightMotor=\"0\"/>", true},      // an entity
      {"<Actions LeftMotor=\"0.1\tx\" RightMotor=\"0\"/>", false},      // a tab XML rewrites
      {"<Actions LeftMotor=\"0.1\" LeftMotor=\"0.2\" RightMotor=\"0\"/>", false},  // twice
      {" <Actions LeftMotor=\"0.1\" RightMotor=\"0\"/>", true},         // leading space
      {"<Actions LeftMotor = \"0.1\" RightMotor=\"0\"/>", true},        // spaces around =
      {"<Actions LeftMotor=\"nan\" RightMotor=\"0\"/>", false},
      {"<Actions LeftMotor=\"1e400\" RightMotor=\"0\"/>", false},
      {"<Actions X=\"2e7\" Y=\"0\" DIR=\"0\"/>", false},                // beyond IWS_MAX_COORD
      {"<Actions LeftMotor=\"0.1\"RightMotor=\"0\"/>", false},          // no space between
      {"<Actions LeftMotor=\"0.1\" RightMotor=\"0\"/><x/>", true},      // more after the root
      {"<ActionsX LeftMotor=\"0.1\"/>", false},
      {"<Actions LeftMotor=\"0.1\" RightMotor=\"0.1\"", false}};        // cut short
  for (const Case& c : declined) {
    INFO(c.text);
    iwsd::Actions quick, full, either;
    CHECK_FALSE(iwsd::parse_simple_actions(c.text.data(), c.text.size(), &quick));
    CHECK(iwsd::parse_actions_document(c.text.data(), c.text.size(), &full) == c.valid);
    CHECK(iwsd::parse_actions(c.text.data(), c.text.size(), &either) == c.valid);
  }
}
