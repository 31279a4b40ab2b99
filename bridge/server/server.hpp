// SPDX-License-Identifier: MIT
// iwsimd's world server: its agents (UDP and LCM), its counters, and the Server that owns the world.
// The members are defined by topic: server_register.cpp (registrations and refusals),
// server_traffic.cpp (datagrams: Actions, viewers, sockets, vanished agents), server_lcm.cpp
// (robots that joined over LCM), server_cycle.cpp (a cycle: the step, Measures, latencies, status).
#pragma once
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "iwhal/scenario.h"
#include "iwsim/iwsim.h"
#include "lcm_out.hpp"
#include "messages.hpp"
#include "referee.hpp"
#include "world_link.hpp"

namespace iwsd {

constexpr size_t kMaxDatagram = 1023;  // what Ciber-Rato reads; longer ones are counted and dropped
constexpr size_t kMaxReply = 65507;    // the largest UDP datagram over IPv4, with its NUL
constexpr double kPi = 3.14159265358979323846;

// U+201C and U+201D (UTF-8) as '"'.
std::string straight_quotes(const std::string& s);
// A legacy binary robot's registration (22 bytes, comm 10)?
bool is_legacy_registration(const char* data, size_t n);

struct Agent {
  bool lcm = false;     // joined over LCM (iwbridge --server): reports and drives, no datagrams
  int64_t session = 0;  // LCM agents: the only session that may drive it
  int fd = -1;          // its own server socket (UDP agents)
  sockaddr_in addr{};   // the only source that may drive it
  int robot = 0;        // 0: a viewer
  bool ciber = false;   // registered the Ciber-Rato way: Measures without the Intellwheels fields
  bool detail = false;  // a viewer of <View Detail="Sensors"/>: statuses with motors and sensors
  bool panel = false;   // a <Panel/>: accepted, its commands ignored, sent nothing (as Ciber-Rato)
  bool legacy = false;  // Ciber-Rato's binary MicroRato robot (server_legacy.cpp)
  bool answered = false;
  bool unbound = false; // its robot was removed: it is forgotten at the end of the reading
  bool gone = false;    // a viewer whose port is closed: what it sent before is still read, then
                        // it is forgotten at the end of the reading
  int budget = 0;       // datagrams it may still send this cycle (a flood beyond is dropped)
  int leds = 0;
  int leds_heard = 0;   // the LEDs this cycle's Actions named (the referee's "received" flags)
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
           bodies_added = 0, bodies_moved = 0, requests_refused = 0, unsendable = 0, viewers_gone = 0, lcm_registrations = 0, lcm_drives = 0, lcm_resends = 0, stray_drives = 0;
};

struct Server {
  const iws_map* map = nullptr;
  iws_map* own_map = nullptr;     // --lab
  iws_scenario* sc = nullptr;     // --scenario: its map, obstacles and firmware robots (doors)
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
  iwsd::TextOut measures_text;  // each agent's Measures in turn, its buffer kept
  // Every robot's status, made once a cycle at the first viewer that wants it: the texts one
  // after another, each with its NUL, and where each ends. [0] plain, [1] detailed (the viewers
  // of <View Detail="Sensors"/>).
  struct Statuses {
    iwsd::TextOut text;
    std::vector<size_t> ends;
    bool made = false;
  };
  Statuses statuses[2];
  std::vector<int> status_scratch_ids;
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
  std::unique_ptr<Referee> referee;  // Ciber-Rato's states and scores (referee.hpp)
  int sim_time = 0;       // cycles; 0: untimed. At sim_time the simulation is Finished
  // A Start was read while stopped: the next cycle does not step but tells the agents Start="On"
  // with the time still 0, and their answers move the robots in step 1 (Ciber-Rato's timing).
  bool start_pending = false;
  bool finished = false;  // SimTime reached: no more steps, Start is ignored, Measures go on
  // Everything the server holds goes with it, on every path out (an early error included): the
  // referee first (it waits for its builders), then the sockets, the world and the maps.
  ~Server();
  // --- registrations (server_register.cpp) ---

  // False when the datagram was not sent; errno says why (ECONNREFUSED on an agent's connected
  // socket: the agent's port is closed, it is gone).
  bool send_to(int fd, const sockaddr_in& to, const std::string& xml);
  void make_statuses(bool detail);
  // This cycle's statuses to a viewer (made on first need); false when its port is closed.
  bool send_statuses(const Agent& viewer);
  // On an agent's own socket, connected to it (no address to look up a route for).
  bool send_connected(int fd, TextOut& xml);
  int new_socket();
  // An agent's own socket, connected to the agent's address: the kernel drops whatever any other
  // source sends to it, so a spoofing flood cannot fill the buffer the agent's Actions need.
  int new_agent_socket(const sockaddr_in& agent);
  void refuse(const sockaddr_in& from, const std::string& why);
  // robot 0: a viewer, or with `panel` a panel.
  void accept_agent(const sockaddr_in& from, int robot, bool ciber, bool panel = false,
                    bool detail = false);
  // A <Robot> registration (the seed's body and sensors, or Ciber-Rato's name, id and IR angles)
  // put into the world: its id, or 0 with *why. forced_id (LCM agents) overrides the XML's Id.
  int add_robot(const char* data, size_t n, int forced_id, bool* ciber_form, std::string* why,
                bool legacy = false);
  // Makes a parsed Ciber-Rato registration Ciber-Rato's robot: its body, motion, default IR
  // sensors (those the registration names turned to their angles), the parameters' noise, and the
  // navigation sensors the parameters switch on (all for the legacy binary robot).
  bool ciber_robot(iws_robot_def* d, bool legacy, std::string* why) const;
  void register_robot(const char* data, size_t n, const sockaddr_in& from);
  // Ciber-Rato's <RobotBeacon Name Id Height/>: a robot meant to be a beacon, refused when the lab
  // has beacons. It is registered as a Ciber-Rato robot; other robots' beacon sensors do not see
  // it (the real server places such a beacon at (0, 0), which is broken there too).
  void register_robot_beacon(const char* data, size_t n, const sockaddr_in& from);
  void on_reception(const char* data, size_t n, const sockaddr_in& from);

  // --- datagrams from agents (server_traffic.cpp) ---
  void on_robot_agent(Agent& a, const char* data, size_t n);
  // A viewer inserts a body (a table, a box, a door leaf): a robot that no agent drives, placed
  // where it says. It answers <BodyAdded Id="N"/> or <BodyRefused Reason="..."/>; the body goes as
  // any robot does (<Robot Id="N" Removed="Yes"/>).
  void add_body(const Agent& viewer, const char* data, size_t n);
  // A viewer moves a body a viewer added (<MoveBody Id X Y DIR/>) to a free pose: it keeps its Id.
  // Answered by <BodyMoved Id="N"/> or <BodyRefused Reason="..."/>.
  void move_body(const Agent& viewer, const char* data, size_t n);
  std::vector<int> viewer_bodies;  // the Ids of the bodies viewers added and nobody removed
  void on_viewer(Agent& a, const char* data, size_t n);
  // The lab for a LabReq: indented, compact when that does not fit one datagram, else refused
  // with the reason (<LabRefused Reason="..."/>), logged and counted (`unsendable`).
  void send_lab(const Agent& viewer);
  // One datagram from the reception port (agent < 0) or from agent `agent`'s socket.
  void on_datagram(const char* buf, size_t n, const sockaddr_in& from, long agent_index);
  // Reads up to `max` datagrams from a socket, kBatch a call (recvmmsg: one call in the common
  // case of a datagram or two, where recvfrom needed a second one to find the socket empty).
  void drain(int fd, long agent_index, int max);
  // Waits up to timeout_ms for datagrams and reads all that are there.
  // Only the sockets poll marks are read: reading every agent's socket on every wake-up made a
  // cycle cost grow with the square of the agents.
  void receive(int timeout_ms);
  // A robot agent that has not answered its Measures for vanish_us (and said nothing else
  // meanwhile) is dropped; its robot is removed, or kept stopped. One that has answered and waits
  // for the others is never dropped; viewers owe no answers and are kept.
  void drop_vanished(int64_t now);
  // A robot leaves the world (a viewer's removal, its agent vanished): the agents bound to it are
  // unbound, so a later robot with the same Id is never driven or told by them.
  void remove_robot(int id);
  // Closes and forgets the unbound and gone agents (between readings: indexes into agents stay
  // valid while datagrams are handled).
  void forget_unbound();

  // --- robots over LCM (server_lcm.cpp) ---
  Agent* lcm_agent(int robot);
  // A robot joining over LCM. A repeat (the answer was lost) gets the same answer again; another
  // session asking for the same robot is refused.
  void on_lcm_register(int robot, int64_t session, const std::string& xml);
  // A drive from a robot that joined over LCM: motors (Simulated) or its pose (Real). In lockstep
  // a drive for an older cycle is a resend after a lost report: the report goes again, nothing
  // else changes.
  void on_lcm_drive(const iwb::Drive& d);
  // What an LCM robot's boards would report this cycle.
  void report_to(const Agent& a);

  // --- the legacy binary robot (server_legacy.cpp) ---
  void send_raw(int fd, const sockaddr_in& to, const std::string& bytes);  // no NUL added
  void register_legacy(const char* data, const sockaddr_in& from);
  void on_legacy_actions(Agent& a, const char* data, size_t n);
  std::string legacy_sense(const Agent& a, const iws_robot_state& s) const;

  // --- a cycle (server_cycle.cpp) ---
  // Ciber-Rato's latencies: the state is recorded every cycle (stepped or not, as Ciber-Rato's
  // FIFOs advance while stopped) and each class reads the one `latency` cycles old.
  void delay(Agent& a, const iws_robot_state& s, iwsd::MeasureInput* m);
  // The counters, the world's state and the load figures, as one JSON object (the status line of
  // --status-every, the log, and the summary at exit).
  std::string status_json();
  int robot_agents() const;
  bool all_answered() const;
  // The referee's part of a cycle: `scoring` after the step (robots' scores), otherwise after
  // the Measures went out (their states).
  void referee_pass(bool scoring);
  // One cycle: the world steps (if asked), then every agent hears of it.
  void cycle(bool step);
};

}  // namespace iwsd
