// SPDX-License-Identifier: MIT
// Ciber-Rato's legacy binary robot (MicroRato, CIBERRATO-PROTOCOL.md 4.6). Every field is a
// big-endian u16.
//   registration  22 bytes: comm 10, name[20]
//   reply         22 bytes: comm 25 (26: refused), cycle time (ms), zeros
//   actions        6 bytes: left, right as (power + 2) * 1000 (so 2100 is 0.1), end LED
//   sense         22 bytes: time, left = IR0 x 10, right = IR2 x 10, center = IR1 x 10,
//                 light = beacon 0 + 360, compass + 360, ground (-1 as 65535), collision, start,
//                 stop, end LED
// The robot is Ciber-Rato's (a disc with its four IR sensors), registered at the first free grid
// position. A beacon that is not visible (or a lab without one) reads 65535.
#include <arpa/inet.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "server.hpp"
#include "wall_clock.hpp"

namespace iwsd {
namespace {

constexpr uint16_t kNewRobot = 10, kAccepted = 25, kRefused = 26;
constexpr size_t kRegistrationBytes = 22, kActionsBytes = 6;

uint16_t u16(const char* p) { return (uint16_t)(((unsigned char)p[0] << 8) | (unsigned char)p[1]); }

void put(std::string* out, long v) {
  const uint16_t x = (uint16_t)(v < 0 ? 0 : (v > 65535 ? 65535 : v));
  out->push_back((char)(x >> 8));
  out->push_back((char)(x & 0xff));
}

}  // namespace

bool is_legacy_registration(const char* data, size_t n) {
  return n == kRegistrationBytes && u16(data) == kNewRobot;
}

void Server::send_raw(int fd, const sockaddr_in& to, const std::string& bytes) {
  sendto(fd, bytes.data(), bytes.size(), 0, (const sockaddr*)&to, sizeof to);
}

void Server::register_legacy(const char* data, const sockaddr_in& from) {
  char name[21] = {0};
  std::memcpy(name, data + 2, 20);
  std::string clean;
  for (const char* p = name; *p; ++p) clean += std::isalnum((unsigned char)*p) ? *p : '_';
  const std::string xml = "<Robot Name=\"" + clean + "\"/>";
  bool ciber = false;
  std::string why;
  const int id = (int)agents.size() < max_agents ? add_robot(xml.data(), xml.size(), 0, &ciber, &why, true) : 0;
  std::string reply;
  if (!id) {
    ++c.refused;
    std::fprintf(stderr, "iwsimd: legacy robot \"%s\" refused: %s\n", clean.c_str(),
                 why.empty() ? "too many agents" : why.c_str());
    put(&reply, kRefused);
    reply.resize(kRegistrationBytes, '\0');
    const int fd = new_socket();
    if (fd >= 0) send_raw(fd, from, reply), close(fd);
    return;
  }
  Agent a;
  a.fd = new_agent_socket(from);
  if (a.fd < 0) {
    iws_world_remove_robot(world, id);
    return;
  }
  a.addr = from;
  a.robot = id;
  a.ciber = true;
  a.legacy = true;
  a.last_heard_us = iwb::now_us();
  a.answered = true;
  a.budget = max_per_cycle;
  ++c.registrations;
  put(&reply, kAccepted);
  put(&reply, cycle_ms);
  reply.resize(kRegistrationBytes, '\0');
  send_raw(a.fd, from, reply);
  agents.push_back(a);
}

void Server::on_legacy_actions(Agent& a, const char* data, size_t n) {
  if (n != kActionsBytes) {
    ++c.malformed;
    return;
  }
  ++c.actions;
  a.answered = true;
  const double left = u16(data) / 1000.0 - 2.0, right = u16(data + 2) / 1000.0 - 2.0;
  if (iws_world_robot_def(world, a.robot)) iws_world_set_motors(world, a.robot, left, right);
  a.leds = (a.leds & ~1) | (u16(data + 4) ? 1 : 0);
}

std::string Server::legacy_sense(const Agent& a, const iws_robot_state& s) const {
  auto ir = [&](int id) -> long {
    for (int k = 0; k < s.proximity_count; ++k)
      if (s.proximity[k].id == id) return std::lround(s.proximity[k].value * 10);
    return 0;
  };
  std::string out;
  put(&out, time);
  put(&out, ir(0));
  put(&out, ir(2));
  put(&out, ir(1));
  put(&out, s.beacon_count > 0 && s.beacon_visible[0] ? std::lround(s.beacon_angle[0] * 180 / kPi) + 360 : 65535);
  put(&out, std::lround(s.compass * 180 / kPi) + 360);
  put(&out, s.ground < 0 ? 65535 : s.ground);
  put(&out, s.collision ? 1 : 0);
  put(&out, running ? 1 : 0);
  put(&out, running ? 0 : 1);
  put(&out, a.leds & 1);
  return out;
}

}  // namespace iwsd
