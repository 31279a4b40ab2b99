// SPDX-License-Identifier: MIT
// The real boards (augmented and real modes): their readings, the odometry, lockstep and real-time cycles, silence.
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

void Bridge::lose_boards() {
  std::fprintf(stderr, "iwbridge: the real boards stopped answering: fault\n");
  boards.close();
  boards_ok = false;
}

void Bridge::invalidate_real() {
  for (int k = 0; k < real_n; ++k) real_ch[k].status = IWP_PROX_INVALID, real_ch[k].value = 0;
}

void Bridge::take_real() {
  const iwp_msg& p = boards.reports().proximity;
  real_n = p.u.proximity.count;
  std::memcpy(real_ch, p.u.proximity.ch, sizeof real_ch[0] * (size_t)real_n);
  odo.update(boards.reports().encoders.u.encoders.left, boards.reports().encoders.u.encoders.right);
}

void Bridge::augmented_cycle(int16_t left, int16_t right) {
  if (!boards_ok) {
    std::string err;
    boards_ok = boards.open(boards_path, capture_hook(), &err);
    if (boards_ok) std::fprintf(stderr, "iwbridge: the real boards are back\n");
  }
  if (boards_ok && !boards.exchange(left, right, 1, 5000)) lose_boards();
  if (boards_ok) {
    faults &= (uint16_t)~IWP_FAULT_BOARDS_SILENT;
    take_real();
  } else {
    faults |= IWP_FAULT_BOARDS_SILENT;
    invalidate_real();
  }
  boards_cycle();
}

void Bridge::boards_cycle() {
  if (server && lockstep) {
    server_cycle(0, 0);
  } else if (server) {
    iwb::Drive d = wc.answer();
    d.pose = true;
    d.x = odo.x, d.y = odo.y, d.dir = odo.dir;
    wc.drive(d);
    if (wc.poll(0) || now_us() - wc.report_wall_us() <= 5 * period_us) take_report();
    else server_silent();
  } else if (!real_only) {
    iws_world_set_pose(world, robot, odo.x, odo.y, odo.dir);
    iwh_scenario_script(sc, sim, iwh_sim_time_us(sim));
    iwh_sim_run(sim, 1);
    refresh_local();
  }
  ++cycles;
  maybe_report();
}

void Bridge::realtime_boards_set() {
  take_real();
  faults &= (uint16_t)~IWP_FAULT_BOARDS_SILENT;
  boards_cycle();
  const bool quiet = faults & IWP_FAULT_WATCHDOG;
  boards.send_motors(quiet ? 0 : (int16_t)std::lround(cmd[0] * 10000),
                     quiet ? 0 : (int16_t)std::lround(cmd[1] * 10000), 1);
}

std::function<void(int, const uint8_t*, size_t)> Bridge::capture_hook() {
  return [this](int dir, const uint8_t* d, size_t n) { out.frame(sim_us(), "boards", dir, d, n); };
}

void Bridge::realtime_checks(int64_t now, int64_t* last_boards, int64_t* next_own_set,
                            int64_t* next_reconnect) {
  const bool was_quiet = faults & IWP_FAULT_WATCHDOG;
  if (watchdog(now) && connected && !was_quiet && boards_ok) boards.send_motors(0, 0, 1);
  if (boards_ok && now - *last_boards > 5 * period_us) lose_boards();
  if (!boards_ok) {
    faults |= IWP_FAULT_BOARDS_SILENT;
    if (now >= *next_reconnect) {
      std::string err;
      boards_ok = boards.open(boards_path, capture_hook(), &err, 200);
      *next_reconnect = now + 1000000;
      if (boards_ok) {
        std::fprintf(stderr, "iwbridge: the real boards are back\n");
        *last_boards = now_us();
        return;
      }
    }
    if (now >= *next_own_set) {  // keep the control software informed, at the cycle's pace
      invalidate_real();
      maybe_report();
      *next_own_set = now + period_us;
    }
  }
}

}  // namespace iwb
