// SPDX-License-Identifier: MIT
// One cycle: the step, every agent's Measures or status, Ciber-Rato's latencies, the status line.
#include <arpa/inet.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "iwproto/world_report.h"
#include "server.hpp"
#include "load_figures.hpp"
#include "wall_clock.hpp"

namespace iwsd {

using iwb::now_us;

void Server::delay(Agent& a, const iws_robot_state& s, iwsd::MeasureInput* m) {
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

void Server::referee_pass(bool scoring) {
  int ids[IWS_MAX_GRID_POSITIONS];
  const int k = iws_world_robot_ids(world, ids, IWS_MAX_GRID_POSITIONS);
  int leds[IWS_MAX_GRID_POSITIONS] = {}, heard[IWS_MAX_GRID_POSITIONS] = {};
  for (const Agent& a : agents) {
    const int* at = std::lower_bound(ids, ids + k, a.robot);
    if (a.robot && at != ids + k && *at == a.robot) leds[at - ids] = a.leds, heard[at - ids] = a.leds_heard;
  }
  for (int i = 0; i < k; ++i) {
    if (scoring) referee->score(world, ids[i], leds[i], heard[i] & kReturningLed, time, sim_time);
    else referee->update_phase(world, ids[i], leds[i], running || finished);
  }
}

std::string Server::status_json() {
  const int64_t cpu_us = iwb::cpu_us();
  std::vector<int64_t> jitter = period_error_us;
  const long long p50 = (long long)iwb::percentile(jitter, 50), p99 = (long long)iwb::percentile(jitter, 99);
  char buf[2048];
  auto u = [](uint64_t v) { return (unsigned long long)v; };
  std::snprintf(
      buf, sizeof buf,
      "{\"cycles\":%d,\"finished\":%s,\"robots\":%d,\"agents\":%zu,\"registrations\":%llu,\"refused\":%llu,"
      "\"malformed\":%llu,\"unknown_root\":%llu,\"oversize\":%llu,\"spoofed\":%llu,"
      "\"flooded\":%llu,\"actions\":%llu,\"lockstep_timeouts\":%llu,\"vanished\":%llu,"
      "\"lcm_registrations\":%llu,\"lcm_drives\":%llu,\"lcm_resends\":%llu,"
      "\"stray_drives\":%llu,\"lcm_malformed\":%llu,\"bodies_added\":%llu,\"bodies_moved\":%llu,\"requests_refused\":%llu,"
      "\"unsendable\":%llu,\"viewers_gone\":%llu,\"cpu_us\":%lld,\"robot_cycles\":%llu,"
      "\"period_error_p50_us\":%lld,\"period_error_p99_us\":%lld,\"hash\":\"%016llx\"}",
      time, finished ? "true" : "false", iws_world_robot_count(world), agents.size(), u(c.registrations), u(c.refused),
      u(c.malformed), u(c.unknown_root), u(c.oversize), u(c.spoofed), u(c.flooded), u(c.actions),
      u(c.lockstep_timeouts), u(c.vanished), u(c.lcm_registrations), u(c.lcm_drives),
      u(c.lcm_resends), u(c.stray_drives), u(host.bad_messages()), u(c.bodies_added), u(c.bodies_moved),
      u(c.requests_refused), u(c.unsendable), u(c.viewers_gone), (long long)cpu_us, u(robot_cycles), p50, p99,
      u(iws_world_hash(world)));
  return buf;
}

int Server::robot_agents() const {
  int n = 0;
  for (const Agent& a : agents) n += a.robot && iws_world_robot_state(world, a.robot);
  return n;
}

bool Server::all_answered() const {
  bool any = false;
  for (const Agent& a : agents)
    if (a.robot && iws_world_robot_state(world, a.robot)) {
      any = true;
      if (!a.answered) return false;
    }
  return any;
}

void Server::make_statuses(bool detail) {
  // The Ciber-Rato robots' collisions as Ciber-Rato flags them (ciber_view).
  std::vector<int>& ciber_ids = status_scratch_ids;
  ciber_ids.clear();
  for (const Agent& b : agents)
    if (b.robot && b.ciber) ciber_ids.push_back(b.robot);
  std::sort(ciber_ids.begin(), ciber_ids.end());
  Statuses& out = statuses[detail];
  out.text.clear();
  out.ends.clear();
  out.made = true;
  int ids[IWS_MAX_GRID_POSITIONS];
  const int k = iws_world_robot_ids(world, ids, IWS_MAX_GRID_POSITIONS);
  for (int i = 0; i < k; ++i)
    if (const Standing* st = referee->standing(ids[i])) {
      iws_robot_state scratch;
      const iws_robot_state* s = std::binary_search(ciber_ids.begin(), ciber_ids.end(), ids[i])
                                     ? referee->ciber_view(world, ids[i], &scratch)
                                     : iws_world_robot_state(world, ids[i]);
      iwsd::robot_status(*s, *iws_world_robot_def(world, ids[i]), time, *st, &out.text, detail);
      out.text.put("", 1);  // each datagram's NUL
      out.ends.push_back(out.text.size());
    }
}

bool Server::send_statuses(const Agent& viewer) {
  // Batches of datagrams through one call (the viewer's socket is connected to it).
  constexpr size_t kBatch = 64;
  mmsghdr msgs[kBatch];
  iovec iov[kBatch];
  if (!statuses[viewer.detail].made) make_statuses(viewer.detail);  // once a cycle, for every viewer
  const std::vector<size_t>& status_ends = statuses[viewer.detail].ends;
  const char* text = statuses[viewer.detail].text.c_str();
  for (size_t done = 0; done < status_ends.size();) {
    const size_t n = std::min(kBatch, status_ends.size() - done);
    for (size_t k = 0; k < n; ++k) {
      const size_t begin = done + k == 0 ? 0 : status_ends[done + k - 1];
      iov[k].iov_base = const_cast<char*>(text + begin);
      iov[k].iov_len = status_ends[done + k] - begin;
      std::memset(&msgs[k], 0, sizeof msgs[k]);
      msgs[k].msg_hdr.msg_iov = &iov[k];
      msgs[k].msg_hdr.msg_iovlen = 1;
    }
    const int sent = sendmmsg(viewer.fd, msgs, (unsigned)n, 0);
    if (sent < 0) return errno != ECONNREFUSED;  // a full buffer: the rest waits for a cycle
    if (sent == 0) return true;
    done += (size_t)sent;
  }
  return true;
}

void Server::cycle(bool step) {
  if (start_pending) step = start_pending = false;  // the cycle that reads Start does not step
  robot_cycles += (uint64_t)iws_world_robot_count(world);
  if (status_every > 0 && time > 0 && time % status_every == 0 && step) {
    const std::string s = status_json();
    std::fprintf(stderr, "iwsimd: status %s\n", s.c_str());
    if (log) std::fprintf(log, "status %s\n", s.c_str()), std::fflush(log);
  }
  referee->sync(world);  // robots that came or went since the last cycle
  if (step && sim) {  // the scenario's firmware (doors) runs in the server
    iwh_scenario_script(sc, sim, iwh_sim_time_us(sim));
    iwh_sim_run(sim, 1);
    ++time;
  } else if (step) {
    iws_world_step(world);
    ++time;
  } else {
    iws_world_sense(world);  // stopped, the agents still read their surroundings
  }
  if (step) referee_pass(true);
  if (out.active()) {
    int ids[IWS_MAX_GRID_POSITIONS];
    const int k = iws_world_robot_ids(world, ids, IWS_MAX_GRID_POSITIONS);
    const int64_t utime = std::llround(iws_world_time(world) * 1e6);
    for (int i = 0; i < k; ++i) out.pose(utime, *iws_world_robot_state(world, ids[i]));
  }
  statuses[0].made = statuses[1].made = false;
  for (Agent& a : agents) {
    if (a.unbound || a.gone) continue;  // forgotten at the next reading
    if (a.answered) a.asked_us = now_us();  // the first Measures it has not answered yet
    a.answered = false;
    a.budget = max_per_cycle;
    if (a.lcm) {
      report_to(a);
    } else if (a.legacy) {  // a Ciber-Rato robot
      iws_robot_state scratch;
      if (iws_world_robot_state(world, a.robot))
        send_raw(a.fd, a.addr, legacy_sense(a, *referee->ciber_view(world, a.robot, &scratch)));
    } else if (a.robot) {
      const iws_robot_state* s = iws_world_robot_state(world, a.robot);
      if (!s) continue;
      // A Ciber-Rato robot is told of a collision as Ciber-Rato flags it (its history too).
      iws_robot_state scratch;
      if (a.ciber) s = referee->ciber_view(world, a.robot, &scratch);
      iwsd::MeasureInput m{time, s, iws_world_robot_def(world, a.robot), a.ciber, running, a.leds, {}};
      m.params = &params;
      m.requested = &a.requests;
      m.standing = referee->standing(a.robot);
      delay(a, *s, &m);
      iws_message msgs[8];
      const int k = iws_world_messages(world, a.robot, msgs, 8);
      for (int i = 0; i < k && i < 8; ++i)
        m.heard.emplace_back(msgs[i].from, std::string(msgs[i].text, msgs[i].length));
      iwsd::measures(m, &measures_text);
      send_connected(a.fd, measures_text);
      a.requests.clear();  // requests last one cycle
    } else if (!a.panel) {
      if (!send_statuses(a)) {
        // The viewer's port is closed (its socket is connected to it, so the kernel says so):
        // it left without a word. Forgotten once what it sent is read (its last removal of a
        // body), so viewers that come and go never pile up.
        a.gone = true;
        ++c.viewers_gone;
        std::fprintf(stderr, "iwsimd: a viewer left (its port is closed)\n");
      }
    }
  }
  referee_pass(false);
  for (Agent& a : agents) a.leds_heard = 0;
  if (step && sim_time > 0 && time >= sim_time) finished = true, running = false;
}

}  // namespace iwsd
