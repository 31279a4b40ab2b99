// SPDX-License-Identifier: MIT
// The virtual world: the in-process scenario's steps, or the world server's reports over LCM.
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "bridge.hpp"
#include "iwproto/merge.h"
#include "iwproto/world_report.h"
#include "wall_clock.hpp"

namespace iwb {

void Bridge::set_motors(double left, double right) {
  if (!server && (board_faults.strength[0] != 1.0f || board_faults.strength[1] != 1.0f)) {
    iws_world_set_motors(world, robot, iwp_board_motor_power(&board_faults, 0, (float)left),
                         iwp_board_motor_power(&board_faults, 1, (float)right));  // a weak motor
  } else if (!server) {
    iws_world_set_motors(world, robot, left * IWS_MOTOR_MAX_POWER, right * IWS_MOTOR_MAX_POWER);
  } else if (left == 0 && right == 0 && !augmented && wc.has_report()) {
    iwb::Drive d = wc.answer();
    d.stop = true;
    wc.drive(d);
  }
}

void Bridge::update_board_faults() {
  const double t = (double)iwh_sim_time_us(sim) * 1e-6;
  for (const iws_fault& f : board_fault_list) {  // every channel and wheel named: cleared, then
    if (f.kind <= IWS_FAULT_NOISE) iwp_board_fault_channel(&board_faults, f.channel, IWP_FAULT_NONE, 0);
    else iwp_board_fault_wheel(&board_faults, f.channel, IWP_FAULT_NONE, 0);
  }
  for (const iws_fault& f : board_fault_list) {  // each one due, in order (a later one wins)
    if (!(f.from <= t && t < f.to)) continue;
    if (f.kind <= IWS_FAULT_NOISE)
      iwp_board_fault_channel(&board_faults, f.channel, (iwp_fault_kind)f.kind, (int32_t)std::lround(f.value));
    else iwp_board_fault_wheel(&board_faults, f.channel, (iwp_fault_kind)f.kind, f.value);
  }
}

void Bridge::refresh_local() {
  const iws_robot_state* s = iws_world_robot_state(world, robot);
  rd.t_us = (int64_t)iwh_sim_time_us(sim);
  rd.n = iwp_world_channels(world, robot, rd.ch, IWP_MAX_CHANNELS);
  if (!board_fault_list.empty()) update_board_faults();
  iwp_board_faults_channels(&board_faults, rd.ch, rd.n);
  const int64_t ticks[2] = {s->encoder_ticks[0], s->encoder_ticks[1]}, *reported = ticks;
  int64_t slipped[2];
  if (!board_fault_list.empty()) {
    iwp_board_faults_encoders(&board_faults, ticks, slipped);
    reported = slipped;
  }
  rd.enc[0] = (int32_t)reported[0], rd.enc[1] = (int32_t)reported[1];
  rd.collision = s->collision != 0;
  iws_scenario_joystick(sc, robot, iwh_sim_time_us(sim), &rd.jx, &rd.jy);
}

void Bridge::take_report() {
  const iwb::WorldReport& r = wc.report();
  rd.t_us = r.utime;
  rd.n = r.count;
  std::memcpy(rd.ch, r.ch, sizeof rd.ch[0] * (size_t)r.count);
  rd.enc[0] = r.encoders[0], rd.enc[1] = r.encoders[1];
  rd.collision = r.collision;
  if (rd.stale) std::fprintf(stderr, "iwbridge: the world server answers again\n");
  rd.stale = false;
}

void Bridge::server_silent() {
  if (!rd.stale) std::fprintf(stderr, "iwbridge: the world server is silent: virtual data stale\n");
  rd.stale = true;
}

void Bridge::server_cycle(double left, double right) {
  iwb::Drive d = wc.answer();
  d.pose = augmented;
  d.left = left, d.right = right;
  d.x = odo.x, d.y = odo.y, d.dir = odo.dir;
  if (wc.exchange(d, 200, (int)(server_timeout_us / 1000), &g_stop)) take_report();
  else server_silent();
}

void Bridge::step() {
  iwh_scenario_script(sc, sim, iwh_sim_time_us(sim));
  iwh_sim_run(sim, 1);
  refresh_local();
  ++cycles;
  maybe_report();
}

void Bridge::tick(int64_t now) {
  if (watchdog(now)) set_motors(0, 0);
  else set_motors(cmd[0], cmd[1]);
  step();
}

void Bridge::server_tick(int64_t now) {
  take_report();
  const bool quiet = watchdog(now);
  iwb::Drive d = wc.answer();
  d.left = quiet ? 0 : cmd[0], d.right = quiet ? 0 : cmd[1];
  wc.drive(d);
  ++cycles;
  maybe_report();
}

}  // namespace iwb
