// SPDX-License-Identifier: MIT
// Registrations: robots (the seed's and Ciber-Rato's forms, robot beacons), viewers, panels, refusals.
#include <arpa/inet.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "iwproto/world_report.h"
#include "server.hpp"
#include "wall_clock.hpp"

namespace iwsd {

using iwb::now_us;

// U+201C and U+201D (UTF-8) as '"'.
std::string straight_quotes(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (i + 2 < s.size() && (unsigned char)s[i] == 0xE2 && (unsigned char)s[i + 1] == 0x80 &&
        ((unsigned char)s[i + 2] == 0x9C || (unsigned char)s[i + 2] == 0x9D)) {
      out += '"';
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}


Server::~Server() {
  referee.reset();
  host.close();
  out.close();
  for (const Agent& a : agents)
    if (a.fd >= 0) close(a.fd);
  if (reception >= 0) close(reception);
  if (log) std::fclose(log);
  if (sim) iwh_sim_destroy(sim);  // and its world
  else if (world) iws_world_destroy(world);
  if (sc) iws_scenario_destroy(sc);
  iws_map_destroy(own_map);
}

bool Server::send_to(int fd, const sockaddr_in& to, const std::string& xml) {
  // Every server datagram ends with a NUL (libRobSock relies on it).
  return sendto(fd, xml.c_str(), xml.size() + 1, 0, (const sockaddr*)&to, sizeof to) >= 0;
}

bool Server::send_connected(int fd, TextOut& xml) {
  return send(fd, xml.c_str(), xml.size() + 1, 0) >= 0;
}

int Server::new_socket() {
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  sockaddr_in a = bind_addr;
  a.sin_port = 0;
  if (fd >= 0 && bind(fd, (const sockaddr*)&a, sizeof a) == 0) return fd;
  if (fd >= 0) close(fd);
  return -1;
}

int Server::new_agent_socket(const sockaddr_in& agent) {
  const int fd = new_socket();
  if (fd >= 0 && connect(fd, (const sockaddr*)&agent, sizeof agent) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

void Server::refuse(const sockaddr_in& from, const std::string& why) {
  ++c.refused;
  std::fprintf(stderr, "iwsimd: registration refused: %s\n", why.c_str());
  const int fd = new_socket();  // from a throw-away socket, as Ciber-Rato does
  if (fd < 0) return;
  send_to(fd, from, iwsd::reply_refused(why));
  close(fd);
}

void Server::accept_agent(const sockaddr_in& from, int robot, bool ciber, bool panel, bool detail) {
  Agent a;
  a.panel = panel;
  a.detail = detail;
  a.fd = new_agent_socket(from);
  if (a.fd < 0) {
    if (robot) iws_world_remove_robot(world, robot);
    refuse(from, std::string("no socket: ") + std::strerror(errno));
    return;
  }
  a.addr = from;
  a.robot = robot;
  a.ciber = ciber;
  a.last_heard_us = now_us();
  a.answered = true;  // ready for its first Measures
  a.budget = max_per_cycle;
  ++c.registrations;
  send_to(a.fd, from, iwsd::reply_ok(params, iws_map_beacon_count(map), lab_path, grid_path, robot));
  agents.push_back(a);
}

bool Server::ciber_robot(iws_robot_def* out, bool legacy, std::string* why) const {
  iws_robot_def& d = *out;
  // A disc of diameter 1 moving as Ciber-Rato's does: a wheel at power p moves p units a cycle
  // (so full power, 0.15, is 0.15 / dt m/s), the filter is out = 0.5 in + 0.5 out_prev, the turn
  // (r - l) / 1 rad a cycle, and motor noise is the parameters' MotorsNoise percent.
  d.shape = IWS_BODY_DISC;
  d.width = d.height = 1.0;
  d.com = 0.5;
  d.max_speed = IWS_MOTOR_MAX_POWER / iws_world_get_def(world)->dt;
  d.acceleration_curve = 0.5;
  d.nav.ground_rule = IWS_GROUND_WHOLE_BODY;  // Ground: the target that holds the whole robot
  // Every noise figure is the parameters' (given in degrees where it is an angle).
  d.nav.motor_noise = params.motors_noise / 100.0;
  d.nav.compass_noise = params.compass_noise * M_PI / 180.0;
  d.nav.beacon_noise = params.beacon_noise * M_PI / 180.0;
  d.nav.gps_noise = params.gps_lin_noise;
  d.nav.gps_dir_noise = params.gps_dir_noise * M_PI / 180.0;
  d.nav.beacon_aperture = params.beacon_aperture;
  // Only the sensors its Measures carry are read (a beacon's sight line is tested against every
  // wall). The legacy robot's sense packet always has the compass and beacon 0.
  d.nav.sensors = IWS_SENSE_GROUND | (legacy || params.compass_sensor ? IWS_SENSE_COMPASS : 0u) |
                  (legacy || params.beacon_sensor ? IWS_SENSE_BEACON : 0u) | (params.gps ? IWS_SENSE_GPS : 0u);
  // Its four IR sensors at 0, +60, -60 and 180 degrees on the rim; an <IRSensor Id="i"
  // Angle="a"/> of the registration turns sensor i to a. (Ciber-Rato writes an Id past 3 out
  // of its array; here a sensor with another Id is one more, up to IWS_MAX_SENSORS.)
  iws_proximity_def given[IWS_MAX_SENSORS];
  const int n_given = d.sensor_count;
  std::copy(d.sensors, d.sensors + n_given, given);
  const double kDefault[4] = {0.0, 60.0, -60.0, 180.0};
  d.sensor_count = 4;
  for (int k = 0; k < 4; ++k) {
    d.sensors[k] = iws_proximity_def_preset(k, 0, 0, kDefault[k] * M_PI / 180.0, IWS_PRESET_CIBERRATO_IR);
    d.sensors[k].cone = M_PI / 3;
  }
  for (int g = 0; g < n_given; ++g) {
    int k = 0;
    while (k < d.sensor_count && d.sensors[k].id != given[g].id) ++k;
    if (k == d.sensor_count) {
      if (k >= IWS_MAX_SENSORS)
        return *why = "more than " + std::to_string(IWS_MAX_SENSORS) + " IR sensors", false;
      d.sensors[k] = iws_proximity_def_preset(given[g].id, 0, 0, 0, IWS_PRESET_CIBERRATO_IR);
      d.sensors[k].cone = M_PI / 3;
      ++d.sensor_count;
    }
    d.sensors[k].angle = given[g].angle;
  }
  for (int k = 0; k < d.sensor_count; ++k) {
    iws_proximity_def& s = d.sensors[k];
    s.x = 0.5 * std::cos(s.angle);
    s.y = 0.5 * std::sin(s.angle);
    s.geometry = IWS_GEOMETRY_CIBERRATO;
    s.model.noise_sd = params.obstacle_noise;
  }
  return true;
}

int Server::add_robot(const char* data, size_t n, int forced_id, bool* ciber_form, std::string* why,
                      bool legacy) {
  iws_robot_def d;
  int has_pose = 0;
  iws_error err;
  if (iws_robot_def_parse(data, n, "registration", &d, &has_pose, &err) != IWS_OK)
    return *why = err.message, 0;
  if (forced_id) d.id = forced_id;
  // Ciber-Rato's form names no body: it gets Ciber-Rato's robot (ciber_robot).
  const bool ciber = std::strstr(std::string(data, n).c_str(), "Width=") == nullptr;
  if (ciber && !ciber_robot(&d, legacy, why)) return 0;
  // No Id: the first free one (a grid position's, unless the robot brings its own pose).
  if (d.id == 0)
    for (int id = 1; id <= (has_pose ? IWS_MAX_GRID_POSITIONS : grid.count) && d.id == 0; ++id)
      if (!iws_world_robot_state(world, id)) d.id = id;
  if (d.id < 1 || (!has_pose && d.id > grid.count))
    return *why = "Id " + std::to_string(d.id) + " is outside the grid (" +
                  std::to_string(grid.count) + " positions)", 0;
  if (iws_world_robot_state(world, d.id))
    return *why = "Id " + std::to_string(d.id) + " is taken", 0;
  if (!has_pose) {
    const iws_grid_position& p = grid.positions[d.id - 1];
    d.x = p.x, d.y = p.y, d.dir = p.dir;
  }
  int id = 0;
  if (iws_world_add_robot(world, &d, &id, &err) != IWS_OK) return *why = err.message, 0;
  std::fprintf(stderr, "iwsimd: robot %d \"%s\" registered%s\n", id, d.name,
               ciber ? " (Ciber-Rato form)" : forced_id ? " (over LCM)" : "");
  *ciber_form = ciber;
  return id;
}

void Server::register_robot(const char* data, size_t n, const sockaddr_in& from) {
  bool ciber = false;
  std::string why;
  const int id = add_robot(data, n, 0, &ciber, &why);
  if (!id) return refuse(from, why);
  accept_agent(from, id, ciber);
}

void Server::register_robot_beacon(const char* data, size_t n, const sockaddr_in& from) {
  if (iws_map_beacon_count(map) > 0) return refuse(from, "the lab has beacons: no RobotBeacon");
  std::string xml(data, iwsd::datagram_length(data, n));
  const size_t at = xml.find("RobotBeacon");
  xml.replace(at, 11, "Robot");
  const size_t close = xml.rfind("</RobotBeacon>");
  if (close != std::string::npos) xml.replace(close, 14, "</Robot>");
  register_robot(xml.data(), xml.size(), from);
}

void Server::on_reception(const char* data, size_t n, const sockaddr_in& from) {
  if (is_legacy_registration(data, n)) return register_legacy(data, from);
  std::string root;
  std::string straight;
  if (!iwsd::parse_root(data, n, &root)) {
    // The seed's Fig 4.15 prints its registration with typographic quotes (Cone=”60”), as a
    // word processor leaves them. Forgiving, as with the seed's spelling slips: straight
    // quotes instead, and one more try.
    straight = straight_quotes(std::string(data, n));
    if (straight.size() == n || !iwsd::parse_root(straight.data(), straight.size(), &root)) {
      ++c.malformed;
      return;
    }
    data = straight.data();
    n = straight.size();
  }
  const bool registration = root == "Robot" || root == "RobotBeacon" || root == "View" || root == "Panel";
  if (registration && (int)agents.size() >= max_agents)
    return refuse(from, "too many agents (" + std::to_string(max_agents) + ")");
  if (root == "Robot") register_robot(data, iwsd::datagram_length(data, n), from);
  else if (root == "RobotBeacon") register_robot_beacon(data, n, from);
  else if (root == "View") accept_agent(from, 0, false, false, iwsd::parse_view_detail(data, n));
  else if (root == "Panel") accept_agent(from, 0, false, true);
  else ++c.unknown_root;  // Ciber-Rato drops these without a reply
}

}  // namespace iwsd
