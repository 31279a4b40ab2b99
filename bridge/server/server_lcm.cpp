// SPDX-License-Identifier: MIT
// Robots that joined over LCM (iwbridge --server): registration, drives, world reports.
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

Agent* Server::lcm_agent(int robot) {
  for (Agent& a : agents)
    if (a.lcm && a.robot == robot) return &a;
  return nullptr;
}

void Server::on_lcm_register(int robot, int64_t session, const std::string& xml) {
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

void Server::on_lcm_drive(const iwb::Drive& d) {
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

void Server::report_to(const Agent& a) {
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

}  // namespace iwsd
