// SPDX-License-Identifier: MIT
// iwsimd's Measures text (bridge/server/messages.cpp), whole: Ciber-Rato's layout and numbers.
#include <catch2/catch.hpp>
#include <cstring>
#include <string>
#include <vector>

#include "messages.hpp"

namespace {

iws_robot_state ciber_state() {
  iws_robot_state s;
  std::memset(&s, 0, sizeof s);
  s.id = 3;
  s.compass = 0.5;  // rad: 28.6 degrees, sent whole
  s.ground = 1;
  s.gps_x = 12.345, s.gps_y = 7.06;
  s.proximity_count = 3;
  s.proximity[0] = iws_proximity_reading{0, IWS_PROX_OK, 7 * 0.1, 1.43};
  s.proximity[1] = iws_proximity_reading{1, IWS_PROX_TOO_CLOSE, 100.0, 0.005};
  s.proximity[2] = iws_proximity_reading{2, IWS_PROX_NO_RETURN, 0.0, -1};
  s.beacon_count = 1;
  s.beacon_visible[0] = 1, s.beacon_angle[0] = -0.25;
  return s;
}

}  // namespace

TEST_CASE("Measures: a Ciber-Rato robot with GPS, beacon, score and a message heard", "[measures]") {
  const iws_robot_state s = ciber_state();
  iws_params p{};
  p.compass_sensor = p.beacon_sensor = p.gps = p.score_sensor = 1;
  iwsd::Standing st;
  st.score = 290, st.arrival_time = 41, st.returning_time = 0, st.collisions = 2, st.visited = "10";
  iwsd::MeasureInput m{41, &s, nullptr, true, true, iwsd::kVisitingLed, {}};
  m.params = &p;
  m.standing = &st;
  m.heard.emplace_back(2, "hello");
  iwsd::TextOut out;
  iwsd::measures(m, &out);
  CHECK(out.str() ==
        "<Measures Time=\"41\">\n"
        "\t<Sensors Collision=\"No\" Compass=\"29\" Ground=\"1\">\n"
        "\t\t<IRSensor Id=\"0\" Value=\"0.7\"/>\n"
        "\t\t<IRSensor Id=\"1\" Value=\"100\" Status=\"TooClose\"/>\n"
        "\t\t<IRSensor Id=\"2\" Value=\"0\" Status=\"NoEcho\"/>\n"
        "\t\t<BeaconSensor Id=\"0\" Value=\"-14\"/>\n"
        "\t\t<GPS X=\"12.3\" Y=\"7.1\" />\n"
        "\t\t<Score Score=\"290\" ArrivalTime=\"41\" ReturningTime=\"0\" Collisions=\"2\" "
        "Collision=\"False\" VisitedMask=\"10\" />\n"
        "\t\t<Message From=\"2\"><![CDATA[hello]]></Message>\n"
        "\t</Sensors>\n"
        "\t<Leds EndLed=\"Off\" ReturningLed=\"Off\" VisitingLed=\"On\"/>\n"
        "\t<Buttons Start=\"On\" Stop=\"Off\"/>\n"
        "</Measures>\n");
  // The same writer again: the text is replaced, not appended to.
  m.time = 42;
  iwsd::measures(m, &out);
  CHECK(out.str().rfind("<Measures Time=\"42\">\n", 0) == 0);
  CHECK(out.str() == iwsd::measures(m));
}

TEST_CASE("Measures: requestable sensors go out only when requested", "[measures]") {
  const iws_robot_state s = ciber_state();
  iws_params p{};
  p.obstacle_requestable = p.compass_requestable = p.collision_requestable = 1;
  p.compass_sensor = 1;
  const std::vector<std::string> asked = {"IRSensor1", "Compass"};
  iwsd::MeasureInput m{5, &s, nullptr, true, false, 0, {}};
  m.params = &p;
  m.requested = &asked;
  const std::string text = iwsd::measures(m);
  CHECK(text.find("Collision=") == std::string::npos);  // not asked for
  CHECK(text.find(" Compass=\"29\"") != std::string::npos);
  CHECK(text.find("<IRSensor Id=\"1\" Value=\"100\" Status=\"TooClose\"/>") != std::string::npos);
  CHECK(text.find("<IRSensor Id=\"0\"") == std::string::npos);
  CHECK(text.find("<IRSensor Id=\"2\"") == std::string::npos);
  CHECK(text.find("<Buttons Start=\"Off\" Stop=\"On\"/>") != std::string::npos);
  m.requested = nullptr;  // nothing asked: no requestable class goes out
  CHECK(iwsd::measures(m).find("IRSensor") == std::string::npos);
}

TEST_CASE("Measures: an Intellwheels robot carries encoders and GPS with heading", "[measures]") {
  iws_robot_state s = ciber_state();
  s.encoder_ticks[0] = -120, s.encoder_ticks[1] = 3456;
  s.gps_dir = 3.14159265358979323846 / 2;
  iwsd::MeasureInput m{0, &s, nullptr, false, false, 0, {}};
  const std::string text = iwsd::measures(m);
  CHECK(text.find("\t\t<Encoders Left=\"-120\" Right=\"3456\"/>\n") != std::string::npos);
  CHECK(text.find("\t\t<GPS X=\"12.345\" Y=\"7.06\" Dir=\"90\" />\n") != std::string::npos);
  CHECK(text.find("<BeaconSensor Id=\"0\" Value=\"-14\"/>") != std::string::npos);
}
