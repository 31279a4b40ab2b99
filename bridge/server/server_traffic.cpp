// SPDX-License-Identifier: MIT
// Datagrams from agents: Actions, viewer requests, the sockets' reading, vanished agents.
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

void Server::on_robot_agent(Agent& a, const char* data, size_t n) {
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
  a.leds_heard |= act.led_mask;
}

void Server::add_body(const Agent& viewer, const char* data, size_t n) {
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
    send_to(viewer.fd, viewer.addr, iwsd::body_refused(why));
    return;
  }
  ++c.bodies_added;
  viewer_bodies.push_back(id);
  send_to(viewer.fd, viewer.addr, "<BodyAdded Id=\"" + std::to_string(id) + "\"/>\n");
}

void Server::move_body(const Agent& viewer, const char* data, size_t n) {
  iwsd::BodyMove m;
  if (!iwsd::parse_move_body(data, n, &m)) {
    ++c.malformed;
    return;
  }
  std::string why;
  const double dir = m.dir * (3.14159265358979323846 / 180.0);
  if (std::find(viewer_bodies.begin(), viewer_bodies.end(), m.id) == viewer_bodies.end())
    why = "robot " + std::to_string(m.id) + " is not a body a viewer added";
  else if (const int verdict = iws_world_pose_is_free_for(world, m.id, m.x, m.y, dir); verdict < 0)
    why = "a pose beyond 1e7 m";
  else if (verdict == 0)
    why = "body " + std::to_string(m.id) + " would touch a wall, the lab's limits or a robot there";
  else if (iws_world_place(world, m.id, m.x, m.y, dir) != IWS_OK)
    why = "body " + std::to_string(m.id) + " cannot be placed there";
  if (!why.empty()) {
    ++c.refused;
    send_to(viewer.fd, viewer.addr, iwsd::body_refused(why));
    return;
  }
  ++c.bodies_moved;
  send_to(viewer.fd, viewer.addr, "<BodyMoved Id=\"" + std::to_string(m.id) + "\"/>\n");
}

void Server::send_lab(const Agent& viewer) {
  std::string xml = iwsd::lab_xml(map);
  if (xml.size() + 1 > kMaxReply) xml = iwsd::lab_xml(map, true);
  if (xml.size() + 1 > kMaxReply) {
    ++c.unsendable;
    const std::string why = "the lab is " + std::to_string(xml.size() + 1) +
                            " bytes, over one datagram's " + std::to_string(kMaxReply);
    std::fprintf(stderr, "iwsimd: LabReq not answered: %s\n", why.c_str());
    send_to(viewer.fd, viewer.addr, iwsd::lab_refused(why));
    return;
  }
  send_to(viewer.fd, viewer.addr, xml);
}

void Server::on_viewer(Agent& a, const char* data, size_t n) {
  std::string root;
  if (!iwsd::parse_root(data, n, &root)) {
    ++c.malformed;
    return;
  }
  if (root == "LabReq") send_lab(a);
  else if (root == "GridReq") send_to(a.fd, a.addr, iwsd::grid_xml(grid));
  else if (root == "Start") {
    if (!running && !finished) running = start_pending = true;  // after SimTime, as Ciber-Rato: no restart
  }
  else if (root == "Stop") running = start_pending = false;
  else if (root == "AddBody") add_body(a, data, n);
  else if (root == "MoveBody") move_body(a, data, n);
  else if (const int id = iwsd::parse_removal(data, n)) remove_robot(id);
  else ++c.unknown_root;
}

void Server::on_datagram(const char* buf, size_t n, const sockaddr_in& from, long agent_index) {
  if (n > kMaxDatagram) {
    ++c.oversize;
    return;
  }
  if (agent_index < 0) return on_reception(buf, n, from);
  Agent* agent = &agents[(size_t)agent_index];  // afresh: a registration may grow the vector
  if (agent->unbound) return;  // its robot is gone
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
  if (agent->legacy) return on_legacy_actions(*agent, buf, n);
  if (agent->robot) on_robot_agent(*agent, buf, n);
  else on_viewer(*agent, buf, n);
}

void Server::drain(int fd, long agent_index, int max) {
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
    int got = recvmmsg(fd, b.msgs, Batch::kSize, MSG_DONTWAIT, nullptr);
    // A connected socket reports a refused datagram it sent (the peer's port closed) on its next
    // call, once: the datagrams behind it are still there.
    if (got < 0 && errno == ECONNREFUSED) got = recvmmsg(fd, b.msgs, Batch::kSize, MSG_DONTWAIT, nullptr);
    if (got <= 0) return;
    for (int k = 0; k < got; ++k) on_datagram(b.buf[k], b.msgs[k].msg_len, b.from[k], agent_index);
    read += got;
    if (got < Batch::kSize) return;
  }
}

void Server::receive(int timeout_ms) {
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
  forget_unbound();
}

void Server::remove_robot(int id) {
  iws_world_remove_robot(world, id);
  viewer_bodies.erase(std::remove(viewer_bodies.begin(), viewer_bodies.end(), id), viewer_bodies.end());
  for (Agent& a : agents)
    if (a.robot == id && !a.unbound) {
      a.unbound = true;
      std::fprintf(stderr, "iwsimd: robot %d removed: its agent is unbound\n", id);
    }
}

void Server::forget_unbound() {
  for (size_t i = 0; i < agents.size();) {
    if (!agents[i].unbound && !agents[i].gone) {
      ++i;
      continue;
    }
    if (agents[i].fd >= 0) close(agents[i].fd);
    agents.erase(agents.begin() + (long)i);
  }
}

void Server::drop_vanished(int64_t now) {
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

}  // namespace iwsd
