// SPDX-License-Identifier: MIT
// iwsimd: the world server. Agents register over UDP with the Ciber-Rato / Intellwheels XML
// protocol (../../shared/CIBERRATO-PROTOCOL.md) and drive robots in one iwsim world.
//
//   iwsimd (--lab LAB | --scenario FILE) --grid GRID [--param PARAMS] [--port 6000] [--bind 127.0.0.1]
//          [--cycle-ms N] [--lockstep] [--autostart] [--cycles N] [--seed N] [--no-noise]
//          [--agents N] [--agent-timeout-ms 1000] [--max-per-cycle 16]
//          [--vanish-ms N [--keep-vanished]] [--lcm URL] [--json] [--realtime | --speed K]
//          [--status-every N] [--log FILE]
//
// The core so far (issue 5 is open): registration of robots (the seed's <Robot> with its body and
// sensors, or Ciber-Rato's Name/Id/IRSensor angles) and viewers (<View/>); the reply from a new
// per-agent socket; Actions (motors, a Real robot's pose, Say, LEDs); Measures every cycle; the
// viewer's LabReq, GridReq, Start, Stop and robot removal, and a <Robot> status per robot per cycle.
// With --lcm, every body's pose every cycle on IWSIM/<id>/POSE (pose_t, simulation time), and robots
// may join over LCM too (iwbridge --server: ../src/world_link.hpp). --scenario serves a firmware-shim
// scenario's world (its map, obstacles and firmware robots) instead of a lab.
// Only the registered source may drive a robot (others are dropped and counted); an agent may
// send --max-per-cycle datagrams a cycle (a flood beyond is dropped and counted). An agent silent
// for --vanish-ms is dropped and counted; its robot is removed (or kept, stopped, as an obstacle
// with --keep-vanished). The port is
// refused when taken (no SO_REUSEADDR).
//
// Time: real time steps every cycle; --lockstep steps as soon as every robot agent has answered
// the last Measures (or, counted, after --agent-timeout-ms), so a run does not depend on wall time;
// it starts once --agents N robot agents have registered (until then cycles go by, not stepping).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "iwhal/scenario.h"
#include "iwproto/world_report.h"
#include "iwsim/iwsim.h"
#include "lcm_out.hpp"
#include "messages.hpp"
#include "registry.h"
#include "wall_clock.hpp"
#include "world_link.hpp"

namespace {

constexpr size_t kMaxDatagram = 1023;  // what Ciber-Rato reads; longer ones are counted and dropped
constexpr double kPi = 3.14159265358979323846;

volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

using iwb::now_us;
using iwb::sleep_until_us;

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

// The p-th percentile (0..100) of v (sorted here); 0 when empty.
int64_t percentile(std::vector<int64_t>& v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[(size_t)std::llround(p / 100.0 * (double)(v.size() - 1))];
}

struct Agent {
  bool lcm = false;     // joined over LCM (iwbridge --server): reports and drives, no datagrams
  int64_t session = 0;  // LCM agents: the only session that may drive it
  int fd = -1;          // its own server socket (UDP agents)
  sockaddr_in addr{};   // the only source that may drive it
  int robot = 0;        // 0: a viewer
  bool ciber = false;   // registered the Ciber-Rato way: Measures without the Intellwheels fields
  bool panel = false;   // a <Panel/>: accepted, its commands ignored, sent nothing (as Ciber-Rato)
  bool answered = false;
  int budget = 0;       // datagrams it may still send this cycle (a flood beyond is dropped)
  int leds = 0;
  int64_t last_heard_us = 0;
  int64_t asked_us = 0;  // when the first Measures it has not answered went out
  // Ciber-Rato's latencies: the robot's states of the last cycles (a ring, newest at
  // recorded - 1), and the sensor requests the next Measures answers.
  std::vector<iws_robot_state> history;
  uint64_t recorded = 0;
  std::vector<std::string> requests;
};

struct Counters {
  uint64_t registrations = 0, refused = 0, malformed = 0, unknown_root = 0, oversize = 0,
           spoofed = 0, flooded = 0, actions = 0, lockstep_timeouts = 0, vanished = 0,
           bodies_added = 0, requests_refused = 0, lcm_registrations = 0, lcm_drives = 0, lcm_resends = 0, stray_drives = 0;
};

struct Server {
  const iws_map* map = nullptr;
  iws_map* own_map = nullptr;     // --lab
  iwh_scenario* sc = nullptr;     // --scenario: its map, obstacles and firmware robots (doors)
  iwh_sim* sim = nullptr;
  iws_grid grid{};
  iws_params params{};
  iws_world* world = nullptr;
  std::string lab_path, grid_path;
  sockaddr_in bind_addr{};
  int reception = -1;
  std::vector<Agent> agents;
  Counters c;
  bool running = false;
  int time = 0;  // cycles stepped
  int max_per_cycle = 16;  // datagrams one agent may send per cycle
  int max_agents = 256;    // robots and viewers over UDP and LCM; more are refused
  int64_t vanish_us = 0;   // an agent silent this long is dropped (0: never)
  bool keep_vanished = false;  // its robot stays, stopped, as an obstacle
  iwb::LcmOut out;  // every body's pose each cycle, stamped with simulation time
  iwb::WorldHost host;  // robots that joined over LCM (iwbridge --server)
  FILE* log = nullptr;  // --log: the status lines and the summary at exit
  int status_every = 0;  // --status-every N: a status line every N cycles
  // Load figures (wall clock; they never feed the world): robots served per cycle summed, and
  // how far each real-time cycle's start was from its due time.
  uint64_t robot_cycles = 0;
  std::vector<int64_t> period_error_us;
  std::vector<pollfd> pollfds;
  // recvmmsg's buffers, set up once.
  struct Batch {
    static constexpr int kSize = 16;
    mmsghdr msgs[kSize];
    iovec iov[kSize];
    char buf[kSize][kMaxDatagram + 2];  // one byte more than is read: a longer one shows
    sockaddr_in from[kSize];
  } batch;
  bool lockstep = false;
  int cycle_ms = 0;

  void send_to(int fd, const sockaddr_in& to, const std::string& xml) {
    // Every server datagram ends with a NUL (libRobSock relies on it).
    sendto(fd, xml.c_str(), xml.size() + 1, 0, (const sockaddr*)&to, sizeof to);
  }

  int new_socket() {
    const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    sockaddr_in a = bind_addr;
    a.sin_port = 0;
    if (fd >= 0 && bind(fd, (const sockaddr*)&a, sizeof a) == 0) return fd;
    if (fd >= 0) close(fd);
    return -1;
  }

  void refuse(const sockaddr_in& from, const std::string& why) {
    ++c.refused;
    std::fprintf(stderr, "iwsimd: registration refused: %s\n", why.c_str());
    const int fd = new_socket();  // from a throw-away socket, as Ciber-Rato does
    if (fd < 0) return;
    send_to(fd, from, iwsd::reply_refused(why));
    close(fd);
  }

  // robot 0: a viewer, or with `panel` a panel.
  void accept_agent(const sockaddr_in& from, int robot, bool ciber, bool panel = false) {
    Agent a;
    a.panel = panel;
    a.fd = new_socket();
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
    send_to(a.fd, from, iwsd::reply_ok(params, lab_path, grid_path, robot));
    agents.push_back(a);
  }

  // A <Robot> registration (the seed's body and sensors, or Ciber-Rato's name, id and IR angles)
  // put into the world: its id, or 0 with *why. forced_id (LCM agents) overrides the XML's Id.
  int add_robot(const char* data, size_t n, int forced_id, bool* ciber_form, std::string* why) {
    iws_robot_def d;
    int has_pose = 0;
    iws_error err;
    if (iws_robot_def_parse(data, n, "registration", &d, &has_pose, &err) != IWS_OK)
      return *why = err.message, 0;
    if (forced_id) d.id = forced_id;
    // Ciber-Rato's form names no body: it gets Ciber-Rato's robot, a disc of diameter 1 moving as
    // Ciber-Rato's does, whose IR sensors sit on its rim at their angle, see by Ciber-Rato's three
    // rays and carry the parameters' ObstacleNoise; its Measures keep Ciber-Rato's fields only.
    const bool ciber = std::strstr(std::string(data, n).c_str(), "Width=") == nullptr;
    if (ciber) {
      d.shape = IWS_BODY_DISC;
      d.width = d.height = 1.0;
      d.com = 0.5;
      // Ciber-Rato's kinematics: a wheel at power p moves p units a cycle (so full power, 0.15,
      // is 0.15 / dt m/s), the filter is out = 0.5 in + 0.5 out_prev, the turn (r - l) / 1 rad a
      // cycle, and motor noise is the parameters' MotorsNoise percent.
      d.max_speed = IWS_MOTOR_MAX_POWER / iws_world_get_def(world)->dt;
      d.acceleration_curve = 0.5;
      d.nav.motor_noise = params.motors_noise / 100.0;
      for (int k = 0; k < d.sensor_count; ++k) {
        iws_proximity_def& s = d.sensors[k];
        s.x = 0.5 * std::cos(s.angle);
        s.y = 0.5 * std::sin(s.angle);
        s.geometry = IWS_GEOMETRY_CIBERRATO;
        s.model.noise_sd = params.obstacle_noise;
      }
    }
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

  void register_robot(const char* data, size_t n, const sockaddr_in& from) {
    bool ciber = false;
    std::string why;
    const int id = add_robot(data, n, 0, &ciber, &why);
    if (!id) return refuse(from, why);
    accept_agent(from, id, ciber);
  }

  // Ciber-Rato's <RobotBeacon Name Id Height/>: a robot meant to be a beacon, refused when the lab
  // has beacons. It is registered as a Ciber-Rato robot; other robots' beacon sensors do not see
  // it (the real server places such a beacon at (0, 0), which is broken there too).
  void register_robot_beacon(const char* data, size_t n, const sockaddr_in& from) {
    if (iws_map_beacon_count(map) > 0) return refuse(from, "the lab has beacons: no RobotBeacon");
    std::string xml(data, iwsd::datagram_length(data, n));
    const size_t at = xml.find("RobotBeacon");
    xml.replace(at, 11, "Robot");
    const size_t close = xml.rfind("</RobotBeacon>");
    if (close != std::string::npos) xml.replace(close, 14, "</Robot>");
    register_robot(xml.data(), xml.size(), from);
  }

  Agent* lcm_agent(int robot) {
    for (Agent& a : agents)
      if (a.lcm && a.robot == robot) return &a;
    return nullptr;
  }

  // A robot joining over LCM. A repeat (the answer was lost) gets the same answer again; another
  // session asking for the same robot is refused.
  void on_lcm_register(int robot, int64_t session, const std::string& xml) {
    iwb::Registered r;
    r.robot = robot;
    r.session = session;
    r.cycle_ms = cycle_ms;
    const int64_t utime = std::llround(iws_world_time(world) * 1e6);
    const Agent* known = lcm_agent(robot);
    if (!known && (int)agents.size() >= max_agents) {
      ++c.refused;
      r.reason = "too many agents (" + std::to_string(max_agents) + ")";
      return host.registered(r, utime);
    }
    if (known && known->session != session) {
      ++c.refused;
      r.reason = "Id " + std::to_string(robot) + " is taken";
      return host.registered(r, utime);
    }
    if (!known) {
      bool ciber = false;
      if (!add_robot(xml.data(), xml.size(), robot, &ciber, &r.reason)) {
        ++c.refused;
        std::fprintf(stderr, "iwsimd: registration over LCM refused: %s\n", r.reason.c_str());
        return host.registered(r, utime);
      }
      Agent a;
      a.lcm = true;
      a.robot = robot;
      a.session = session;
      a.last_heard_us = now_us();
      a.answered = true;
      a.budget = max_per_cycle;
      agents.push_back(a);
      ++c.lcm_registrations;
    }
    const iws_robot_state* s = iws_world_robot_state(world, robot);
    r.ok = s != nullptr;
    if (!s) r.reason = "robot " + std::to_string(robot) + " was removed";
    else r.x = s->x, r.y = s->y, r.dir = s->dir;
    host.registered(r, utime);
  }

  // A drive from a robot that joined over LCM: motors (Simulated) or its pose (Real). In lockstep
  // a drive for an older cycle is a resend after a lost report: the report goes again, nothing
  // else changes.
  void on_lcm_drive(const iwb::Drive& d) {
    Agent* a = lcm_agent(d.robot);
    const iws_robot_def* def = iws_world_robot_def(world, d.robot);
    if (!a || !def) {
      ++c.stray_drives;
      return;
    }
    if (d.session != a->session) {  // the LCM form of a spoofed datagram
      ++c.spoofed;
      return;
    }
    a->last_heard_us = now_us();
    if (d.stop) {
      iws_world_set_motors(world, d.robot, 0, 0);
      return;
    }
    if (lockstep && d.cycle >= 0 && d.cycle < time) {
      ++c.lcm_resends;
      return report_to(*a);
    }
    if (a->budget <= 0) {
      ++c.flooded;
      return;
    }
    --a->budget;
    ++c.lcm_drives;
    if (!d.pose && def->type != IWS_ROBOT_REAL)
      iws_world_set_motors(world, d.robot, d.left * IWS_MOTOR_MAX_POWER, d.right * IWS_MOTOR_MAX_POWER);
    if (d.pose && def->type == IWS_ROBOT_REAL) iws_world_set_pose(world, d.robot, d.x, d.y, d.dir);
    if (!lockstep || d.cycle == time) a->answered = true;
  }

  // Ciber-Rato's latencies: the state is recorded every cycle (stepped or not, as Ciber-Rato's
  // FIFOs advance while stopped) and each class reads the one `latency` cycles old.
  void delay(Agent& a, const iws_robot_state& s, iwsd::MeasureInput* m) {
    const int lat[5] = {params.obstacle_latency, params.beacon_latency, params.ground_latency,
                        params.compass_latency, params.collision_latency};
    const int deepest = *std::max_element(lat, lat + 5);
    if (deepest <= 0) return;
    if (a.history.size() != (size_t)deepest + 1) a.history.assign((size_t)deepest + 1, iws_robot_state{});
    a.history[a.recorded % a.history.size()] = s;
    ++a.recorded;
    auto ago = [&](int l) -> const iws_robot_state* {
      if (a.recorded <= (uint64_t)l) return nullptr;
      return &a.history[(a.recorded - 1 - (uint64_t)l) % a.history.size()];
    };
    m->delayed = true;
    m->obstacle = ago(lat[0]), m->beacon = ago(lat[1]), m->ground = ago(lat[2]);
    m->compass = ago(lat[3]), m->collision = ago(lat[4]);
  }

  // What an LCM robot's boards would report this cycle.
  void report_to(const Agent& a) {
    const iws_robot_state* s = iws_world_robot_state(world, a.robot);
    if (!s) return;
    iwb::WorldReport r;
    r.utime = std::llround(iws_world_time(world) * 1e6);
    r.cycle = time;
    r.robot = a.robot;
    r.x = s->x, r.y = s->y, r.dir = s->dir;
    r.encoders[0] = (int32_t)s->encoder_ticks[0], r.encoders[1] = (int32_t)s->encoder_ticks[1];
    r.collision = s->collision != 0;
    r.collisions = s->collisions;
    r.count = iwp_world_channels(world, a.robot, r.ch, IWP_MAX_CHANNELS);
    host.report(r);
  }

  void on_reception(const char* data, size_t n, const sockaddr_in& from) {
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
    else if (root == "View") accept_agent(from, 0, false);
    else if (root == "Panel") accept_agent(from, 0, false, true);
    else ++c.unknown_root;  // Ciber-Rato drops these without a reply
  }

  void on_robot_agent(Agent& a, const char* data, size_t n) {
    iwsd::Actions act;
    if (!iwsd::parse_actions(data, n, &act)) {
      ++c.malformed;
      return;
    }
    ++c.actions;
    a.answered = true;
    const iws_robot_def* d = iws_world_robot_def(world, a.robot);
    if (!d) return;  // removed by a viewer
    if (act.has_motors && d->type != IWS_ROBOT_REAL) iws_world_set_motors(world, a.robot, act.left, act.right);
    if (act.has_pose && d->type == IWS_ROBOT_REAL)
      iws_world_set_pose(world, a.robot, act.x, act.y, act.dir * kPi / 180.0);
    if (act.has_say) iws_world_say(world, a.robot, act.say.data(), act.say.size());
    for (const std::string& name : act.requests) {  // at most NRequestsPerCycle a cycle
      if ((int)a.requests.size() < params.n_requests_per_cycle) a.requests.push_back(name);
      else ++c.requests_refused;
    }
    if (act.leds >= 0) a.leds = (a.leds & ~act.led_mask) | act.leds;
  }

  // A viewer inserts a body (a table, a box, a door leaf): a robot that no agent drives, placed
  // where it says. It answers <BodyAdded Id="N"/> or <BodyRefused Reason="..."/>; the body goes as
  // any robot does (<Robot Id="N" Removed="Yes"/>).
  void add_body(const Agent& viewer, const char* data, size_t n) {
    std::string xml, why;
    bool ciber = false;
    if (!iwsd::parse_add_body(data, n, &xml)) {
      ++c.malformed;
      return;
    }
    int id = 0;
    if (xml.find(" X=") == std::string::npos || xml.find(" Y=") == std::string::npos)
      why = "a body needs its pose (X, Y)";
    else
      id = add_robot(xml.data(), xml.size(), 0, &ciber, &why);
    if (!id) {
      ++c.refused;
      return send_to(viewer.fd, viewer.addr, iwsd::body_refused(why));
    }
    ++c.bodies_added;
    send_to(viewer.fd, viewer.addr, "<BodyAdded Id=\"" + std::to_string(id) + "\"/>\n");
  }

  void on_viewer(Agent& a, const char* data, size_t n) {
    std::string root;
    if (!iwsd::parse_root(data, n, &root)) {
      ++c.malformed;
      return;
    }
    if (root == "LabReq") send_to(a.fd, a.addr, iwsd::lab_xml(map));
    else if (root == "GridReq") send_to(a.fd, a.addr, iwsd::grid_xml(grid));
    else if (root == "Start") running = true;
    else if (root == "Stop") running = false;
    else if (root == "AddBody") add_body(a, data, n);
    else if (const int id = iwsd::parse_removal(data, n)) iws_world_remove_robot(world, id);
    else ++c.unknown_root;
  }

  // Reads what has come on one socket; false when nothing was there.
  // One datagram from the reception port (agent < 0) or from agent `agent`'s socket.
  void on_datagram(const char* buf, size_t n, const sockaddr_in& from, long agent_index) {
    if (n > kMaxDatagram) {
      ++c.oversize;
      return;
    }
    if (agent_index < 0) return on_reception(buf, n, from);
    Agent* agent = &agents[(size_t)agent_index];  // afresh: a registration may grow the vector
    if (from.sin_addr.s_addr != agent->addr.sin_addr.s_addr || from.sin_port != agent->addr.sin_port) {
      ++c.spoofed;
      return;
    }
    agent->last_heard_us = now_us();
    if (agent->budget <= 0) {
      ++c.flooded;
      return;
    }
    --agent->budget;
    if (agent->panel) return;  // Ciber-Rato ignores a panel's commands
    if (agent->robot) on_robot_agent(*agent, buf, n);
    else on_viewer(*agent, buf, n);
  }

  // Reads up to `max` datagrams from a socket, kBatch a call (recvmmsg: one call in the common
  // case of a datagram or two, where recvfrom needed a second one to find the socket empty).
  void drain(int fd, long agent_index, int max) {
    Batch& b = batch;
    for (int read = 0; read < max;) {
      for (int k = 0; k < Batch::kSize; ++k) {
        b.iov[k] = iovec{b.buf[k], sizeof b.buf[k]};
        b.msgs[k].msg_hdr = msghdr{};
        b.msgs[k].msg_hdr.msg_name = &b.from[k];
        b.msgs[k].msg_hdr.msg_namelen = sizeof b.from[k];
        b.msgs[k].msg_hdr.msg_iov = &b.iov[k];
        b.msgs[k].msg_hdr.msg_iovlen = 1;
      }
      const int got = recvmmsg(fd, b.msgs, Batch::kSize, MSG_DONTWAIT, nullptr);
      if (got <= 0) return;
      for (int k = 0; k < got; ++k) on_datagram(b.buf[k], b.msgs[k].msg_len, b.from[k], agent_index);
      read += got;
      if (got < Batch::kSize) return;
    }
  }

  // Waits up to timeout_ms for datagrams and reads all that are there.
  // Only the sockets poll marks are read: reading every agent's socket on every wake-up made a
  // cycle cost grow with the square of the agents.
  void receive(int timeout_ms) {
    std::vector<pollfd>& p = pollfds;  // kept: no allocation per call once grown
    p.clear();
    p.push_back({reception, POLLIN, 0});
    p.push_back({host.fd(), POLLIN, 0});
    for (const Agent& a : agents) p.push_back({a.fd, POLLIN, 0});  // -1 (LCM agents): ignored
    if (poll(p.data(), p.size(), timeout_ms) <= 0) return;
    // At most kMaxReads a socket a call, so a sender faster than the server cannot hold the
    // cycle (what is left waits in the socket, or the kernel drops it).
    constexpr int kMaxReads = 256;
    const size_t udp_agents = p.size() - 2;
    if (p[0].revents & POLLIN) drain(reception, -1, kMaxReads);
    // Indexes, not references: a registration may grow the vector (new agents come after).
    for (size_t i = 0; i < udp_agents; ++i)
      if (!agents[i].lcm && (p[i + 2].revents & POLLIN)) drain(agents[i].fd, (long)i, kMaxReads);
    if (p[1].revents & POLLIN) host.handle(kMaxReads);
  }

  // A robot agent that has not answered its Measures for vanish_us (and said nothing else
  // meanwhile) is dropped; its robot is removed, or kept stopped. One that has answered and waits
  // for the others is never dropped; viewers owe no answers and are kept.
  void drop_vanished(int64_t now) {
    if (vanish_us <= 0) return;
    for (size_t i = 0; i < agents.size();) {
      Agent& a = agents[i];
      if (!a.robot || a.answered || now - std::max(a.last_heard_us, a.asked_us) <= vanish_us) {
        ++i;
        continue;
      }
      ++c.vanished;
      std::fprintf(stderr, "iwsimd: the agent of robot %d vanished: robot %s\n", a.robot,
                   keep_vanished ? "kept as an obstacle" : "removed");
      if (keep_vanished) iws_world_set_motors(world, a.robot, 0, 0);
      else iws_world_remove_robot(world, a.robot);
      if (a.fd >= 0) close(a.fd);
      agents.erase(agents.begin() + (long)i);
    }
  }

  // The counters, the world's state and the load figures, as one JSON object (the status line of
  // --status-every, the log, and the summary at exit).
  std::string status_json() {
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    const int64_t cpu_us = (int64_t)(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1000000 +
                           ru.ru_utime.tv_usec + ru.ru_stime.tv_usec;
    std::vector<int64_t> jitter = period_error_us;
    const long long p50 = (long long)percentile(jitter, 50), p99 = (long long)percentile(jitter, 99);
    char buf[1024];
    auto u = [](uint64_t v) { return (unsigned long long)v; };
    std::snprintf(
        buf, sizeof buf,
        "{\"cycles\":%d,\"robots\":%d,\"agents\":%zu,\"registrations\":%llu,\"refused\":%llu,"
        "\"malformed\":%llu,\"unknown_root\":%llu,\"oversize\":%llu,\"spoofed\":%llu,"
        "\"flooded\":%llu,\"actions\":%llu,\"lockstep_timeouts\":%llu,\"vanished\":%llu,"
        "\"lcm_registrations\":%llu,\"lcm_drives\":%llu,\"lcm_resends\":%llu,"
        "\"stray_drives\":%llu,\"bodies_added\":%llu,\"requests_refused\":%llu,\"cpu_us\":%lld,\"robot_cycles\":%llu,"
        "\"period_error_p50_us\":%lld,\"period_error_p99_us\":%lld,\"hash\":\"%016llx\"}",
        time, iws_world_robot_count(world), agents.size(), u(c.registrations), u(c.refused),
        u(c.malformed), u(c.unknown_root), u(c.oversize), u(c.spoofed), u(c.flooded), u(c.actions),
        u(c.lockstep_timeouts), u(c.vanished), u(c.lcm_registrations), u(c.lcm_drives),
        u(c.lcm_resends), u(c.stray_drives), u(c.bodies_added), u(c.requests_refused), (long long)cpu_us, u(robot_cycles), p50, p99,
        u(iws_world_hash(world)));
    return buf;
  }

  int robot_agents() const {
    int n = 0;
    for (const Agent& a : agents) n += a.robot && iws_world_robot_state(world, a.robot);
    return n;
  }

  bool all_answered() const {
    bool any = false;
    for (const Agent& a : agents)
      if (a.robot && iws_world_robot_state(world, a.robot)) {
        any = true;
        if (!a.answered) return false;
      }
    return any;
  }

  // One cycle: the world steps (if asked), then every agent hears of it.
  void cycle(bool step) {
    robot_cycles += (uint64_t)iws_world_robot_count(world);
    if (status_every > 0 && time > 0 && time % status_every == 0 && step) {
      const std::string s = status_json();
      std::fprintf(stderr, "iwsimd: status %s\n", s.c_str());
      if (log) std::fprintf(log, "status %s\n", s.c_str()), std::fflush(log);
    }
    if (step && sim) {  // the scenario's firmware (doors) runs in the server
      iwh_scenario_script(sc, sim, iwh_sim_time_us(sim));
      iwh_sim_run(sim, 1);
      ++time;
    } else if (step) {
      iws_world_step(world);
      ++time;
    }
    if (out.active()) {
      int ids[IWS_MAX_GRID_POSITIONS];
      const int k = iws_world_robot_ids(world, ids, IWS_MAX_GRID_POSITIONS);
      const int64_t utime = std::llround(iws_world_time(world) * 1e6);
      for (int i = 0; i < k; ++i) out.pose(utime, *iws_world_robot_state(world, ids[i]));
    }
    for (Agent& a : agents) {
      if (a.answered) a.asked_us = now_us();  // the first Measures it has not answered yet
      a.answered = false;
      a.budget = max_per_cycle;
      if (a.lcm) {
        report_to(a);
      } else if (a.robot) {
        const iws_robot_state* s = iws_world_robot_state(world, a.robot);
        if (!s) continue;
        iwsd::MeasureInput m{time, s, iws_world_robot_def(world, a.robot), a.ciber, running, a.leds, {}};
        m.params = &params;
        m.requested = &a.requests;
        delay(a, *s, &m);
        iws_message msgs[8];
        const int k = iws_world_messages(world, a.robot, msgs, 8);
        for (int i = 0; i < k && i < 8; ++i)
          m.heard.emplace_back(msgs[i].from, std::string(msgs[i].text, msgs[i].length));
        send_to(a.fd, a.addr, iwsd::measures(m));
        a.requests.clear();  // requests last one cycle
      } else if (!a.panel) {
        int ids[IWS_MAX_GRID_POSITIONS];
        const int k = iws_world_robot_ids(world, ids, IWS_MAX_GRID_POSITIONS);
        for (int i = 0; i < k; ++i)
          send_to(a.fd, a.addr,
                  iwsd::robot_status(*iws_world_robot_state(world, ids[i]),
                                     *iws_world_robot_def(world, ids[i]), time,
                                     running ? "Running" : "Stopped"));
      }
    }
  }
};

int usage() {
  std::fprintf(stderr,
               "usage: iwsimd (--lab LAB | --scenario FILE) [--grid GRID] [--param PARAMS] [--port 6000] [--bind ADDR] "
               "[--cycle-ms N] [--lockstep] [--autostart] [--cycles N] [--seed N] [--no-noise] "
               "[--agents N] [--agent-timeout-ms 1000] [--max-per-cycle 16] [--max-agents 256] "
               "[--vanish-ms N [--keep-vanished]] "
               "[--lcm URL] [--json] [--realtime | --speed K] [--status-every N] [--log FILE]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Server sv;
  std::string param_path, bind = "127.0.0.1", lcm_url, scenario_path, log_path;
  double speed = 1;  // real time: cycles at K times the cycle rate; lockstep: 0 = as fast as answered
  int port = 6000, cycle_ms = 0;
  long max_cycles = -1, agent_timeout_ms = 1000;
  int min_agents = 1;
  bool started = false;  // lockstep: the first exact step has been taken
  bool lockstep = false, json = false, seed_given = false, speed_given = false;
  iws_world_def wd = iws_world_def_default();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--lab" && more) sv.lab_path = argv[++i];
    else if (a == "--scenario" && more) scenario_path = argv[++i];
    else if (a == "--grid" && more) sv.grid_path = argv[++i];
    else if (a == "--param" && more) param_path = argv[++i];
    else if (a == "--port" && more) port = std::atoi(argv[++i]);
    else if (a == "--bind" && more) bind = argv[++i];
    else if (a == "--cycle-ms" && more) cycle_ms = std::atoi(argv[++i]);
    else if (a == "--cycles" && more) max_cycles = std::atol(argv[++i]);
    else if (a == "--seed" && more) wd.seed = std::strtoull(argv[++i], nullptr, 10), seed_given = true;
    else if (a == "--agent-timeout-ms" && more) agent_timeout_ms = std::atol(argv[++i]);
    else if (a == "--max-per-cycle" && more) sv.max_per_cycle = std::atoi(argv[++i]);
    else if (a == "--vanish-ms" && more) sv.vanish_us = std::atol(argv[++i]) * 1000L;
    else if (a == "--keep-vanished") sv.keep_vanished = true;
    else if (a == "--max-agents" && more) sv.max_agents = std::atoi(argv[++i]);
    else if (a == "--agents" && more) min_agents = std::atoi(argv[++i]);
    else if (a == "--lcm" && more) lcm_url = argv[++i];
    else if (a == "--speed" && more) speed = std::atof(argv[++i]), speed_given = true;
    else if (a == "--realtime") speed = 1, speed_given = true;
    else if (a == "--status-every" && more) sv.status_every = std::atoi(argv[++i]);
    else if (a == "--log" && more) log_path = argv[++i];
    else if (a == "--no-noise") wd.noise = 0;
    else if (a == "--lockstep") lockstep = true;
    else if (a == "--autostart") sv.running = true;
    else if (a == "--json") json = true;
    else return usage();
  }
  if (sv.lab_path.empty() == scenario_path.empty() || port <= 0 || port > 65535 || cycle_ms < 0 ||
      sv.max_agents < 1 ||
      agent_timeout_ms <= 0 || min_agents < 1 || !(speed >= 0) || sv.status_every < 0 ||
      (!lockstep && speed == 0) ||
      sv.max_per_cycle < 1 || sv.vanish_us < 0)
    return usage();
  iws_error err;
  sv.params = iws_params_default();
  if ((!param_path.empty() && iws_params_load(param_path.c_str(), &sv.params, &err) != IWS_OK) ||
      (!sv.lab_path.empty() && iws_map_load_lab(sv.lab_path.c_str(), &sv.own_map, &err) != IWS_OK) ||
      (!sv.grid_path.empty() && iws_grid_load(sv.grid_path.c_str(), &sv.grid, &err) != IWS_OK)) {
    std::fprintf(stderr, "%s\n", err.message);
    return 2;
  }
  if (!scenario_path.empty()) {
    // A scenario's world: its map and obstacles, its robots, their firmware run here (doors);
    // agents' robots join them. Its dt is the cycle.
    if (!(sv.sc = iwh_scenario_load(scenario_path.c_str(), &err))) {
      std::fprintf(stderr, "%s\n", err.message);
      return 2;
    }
    iwh_run_options opts{seed_given, wd.seed, wd.noise ? -1 : 0, 0,
                         IWS_MAX_GRID_POSITIONS};
    if (!(sv.sim = iwh_scenario_start(sv.sc, iwfw_table, iwfw_table_size, &opts, &err))) {
      std::fprintf(stderr, "%s\n", err.message);
      return 2;
    }
    sv.world = iwh_sim_world_mutable(sv.sim);
    sv.map = iwh_scenario_map(sv.sc);
    sv.lab_path = scenario_path;
    const int dt_ms = (int)std::lround(iws_world_get_def(sv.world)->dt * 1000);
    if (cycle_ms && cycle_ms != dt_ms) {
      std::fprintf(stderr, "iwsimd: --cycle-ms %d: %s steps %d ms\n", cycle_ms, scenario_path.c_str(), dt_ms);
      return 2;
    }
    cycle_ms = dt_ms;
  } else {
    if (cycle_ms == 0) cycle_ms = sv.params.cycle_time_ms;
    wd.dt = cycle_ms / 1000.0;
    wd.max_robots = IWS_MAX_GRID_POSITIONS;
    sv.map = sv.own_map;
    if (iws_world_create(&wd, sv.map, &sv.world, &err) != IWS_OK) {
      std::fprintf(stderr, "iwsimd: %s\n", err.message);
      return 2;
    }
  }
  std::string lerr;
  if (!sv.out.open(lcm_url, "", 0, &lerr)) {
    std::fprintf(stderr, "iwsimd: %s\n", lerr.c_str());
    return 1;
  }
  sv.host.open(&sv.out, [&sv](int robot, int64_t session, const std::string& xml) { sv.on_lcm_register(robot, session, xml); },
               [&sv](const iwb::Drive& d) { sv.on_lcm_drive(d); });
  sv.lockstep = lockstep;
  sv.cycle_ms = cycle_ms;
  sv.bind_addr.sin_family = AF_INET;
  sv.bind_addr.sin_port = htons((uint16_t)port);
  if (inet_pton(AF_INET, bind.c_str(), &sv.bind_addr.sin_addr) != 1) {
    std::fprintf(stderr, "iwsimd: --bind %s is not an IPv4 address\n", bind.c_str());
    return 2;
  }
  // No SO_REUSEADDR: a second server on a taken port is an error, not a silent share.
  sv.reception = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (sv.reception < 0 || ::bind(sv.reception, (const sockaddr*)&sv.bind_addr, sizeof sv.bind_addr) != 0) {
    std::fprintf(stderr, "iwsimd: cannot listen on %s:%d: %s\n", bind.c_str(), port,
                 std::strerror(errno));
    return 1;
  }
  if (!log_path.empty() && !(sv.log = std::fopen(log_path.c_str(), "w"))) {
    std::fprintf(stderr, "iwsimd: %s: cannot write the log: %s\n", log_path.c_str(), std::strerror(errno));
    return 1;
  }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  std::fprintf(stderr, "iwsimd: listening on %s:%d, cycle %d ms, %s\n", bind.c_str(), port, cycle_ms,
               lockstep ? "lockstep" : "real time");
  // --speed K: real time runs a cycle every cycle_ms / K; lockstep steps no sooner than that after
  // the last step (--speed 0, lockstep's default: as soon as every agent has answered).
  if (lockstep && !speed_given) speed = 0;
  const int64_t period_us = (int64_t)std::llround(cycle_ms * 1000 / (speed > 0 ? speed : 1));
  const int64_t pace_us = speed > 0 ? period_us : 0;
  int64_t next = now_us() + period_us, not_before = 0;
  while (!g_stop && (max_cycles < 0 || sv.time < max_cycles)) {
    const int64_t now = now_us();
    // Lockstep, running: a step as soon as every robot agent has answered. Otherwise (real time,
    // or stopped) a cycle every period; a lockstep agent silent past the timeout is counted.
    sv.drop_vanished(now);
    // --agents N is the start condition; once started, the run goes on with whoever is left.
    const bool exact = lockstep && sv.running && (started || sv.robot_agents() >= min_agents);
    started = started || exact;
    if (exact && sv.all_answered() && now >= not_before) {
      sv.cycle(true);
      next = now + agent_timeout_ms * 1000;
      not_before = now + pace_us;
      continue;
    }
    if (now >= next) {
      // Lockstep never steps a world without robot agents: how many such steps there would be
      // depends on wall time.
      const bool step = sv.running && (!lockstep || (exact && sv.robot_agents() > 0));
      if (lockstep && step) ++sv.c.lockstep_timeouts;
      if (!lockstep && sv.period_error_us.size() < 1000000) sv.period_error_us.push_back(now - next);
      sv.cycle(step);
      if (exact) {
        next = now + agent_timeout_ms * 1000;
      } else {
        next += period_us;
        if (next < now) next = now + period_us;  // fell behind: do not burst
      }
      continue;
    }
    if (!lockstep) {
      // Real time: what agents send is taken at the next step anyway, so sleep to the cycle's
      // due time (to the microsecond) and read everything that came meanwhile at once: one
      // wake-up a cycle, not one a datagram.
      sleep_until_us(next);
      sv.receive(0);
      continue;
    }
    int64_t due = next;
    if (exact && sv.all_answered()) due = std::min(due, not_before);  // paced lockstep
    int wait_ms = (int)((due - now + 999) / 1000);
    if (sv.vanish_us > 0) wait_ms = std::min(wait_ms, 20);  // look for vanished agents often
    sv.receive(wait_ms);
  }
  const std::string summary = sv.status_json();
  if (json) std::printf("%s\n", summary.c_str());
  else std::printf("iwsimd: %s\n", summary.c_str());
  if (sv.log) {
    std::fprintf(sv.log, "end %s\n", summary.c_str());
    std::fclose(sv.log);
  }
  sv.host.close();
  sv.out.close();
  for (const Agent& a : sv.agents)
    if (a.fd >= 0) close(a.fd);
  close(sv.reception);
  if (sv.sim) {
    iwh_sim_destroy(sv.sim);  // and its world
    iwh_scenario_destroy(sv.sc);
  } else {
    iws_world_destroy(sv.world);
  }
  iws_map_destroy(sv.own_map);
  return 0;
}
