// SPDX-License-Identifier: MIT
// The control software's side: frames in and out of the pty, report sets, commands, the watchdog, hang-ups.
#include <poll.h>
#include <termios.h>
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

void Bridge::receive(const uint8_t* data, size_t n) {
  if (out.active())
    cutter.feed(data, n, [this](const uint8_t* piece, size_t len) { out.frame(sim_us(), "pty", 0, piece, len); });
  iwp_decoder_feed(&dec, data, n, on_msg, this);
}

void Bridge::finish_received() {
  cutter.finish([this](const uint8_t* piece, size_t len) { out.frame(sim_us(), "pty", 0, piece, len); });
}

bool Bridge::apply_link_faults(uint8_t* frame, size_t n) {
  const double t = (double)sim_us() * 1e-6;
  for (const iws_fault& f : link_faults) {
    if (!(f.from <= t && t < f.to)) continue;
    if (f.kind == IWS_FAULT_BOARD_SILENT) {
      ++frames_silenced;
      return false;
    }
    // One draw per fault and frame whether or not it strikes, so runs stay in step.
    const double u = iws_rng_uniform(&fault_rng);
    const uint64_t pick = iws_rng_next(&fault_rng);
    if (f.kind == IWS_FAULT_FRAME_LOSS && u < f.value) {
      ++frames_lost;
      return false;
    }
    if (f.kind == IWS_FAULT_FRAME_CORRUPT && u < f.value && n > 1) {
      frame[pick % (n - 1)] ^= 0x24;  // any byte but the delimiter: the receiver's CRC drops it
      ++frames_corrupted;
    }
  }
  return true;
}

bool Bridge::send(iwp_msg* m, bool report) {
  uint8_t frame[IWP_MAX_FRAME];
  m->sequence = seq++;
  const size_t n = iwp_encode(m, frame, sizeof frame);
  if (m->type != IWP_HELLO && !link_faults.empty() && !apply_link_faults(frame, n)) return true;
  out.frame(sim_us(), "pty", 1, frame, n);  // as queued: a frame the pty never took is counted
  const bool queued = tx.push(frame, n, report);
  flush_pty();
  return queued;
}

void Bridge::flush_pty() {
  // EIO: no one has the slave open; the read side notices the hang-up.
  if (!tx.flush(pty.master) && errno == EIO) tx.clear();
}

bool Bridge::report_due() const {
  if (lockstep || report_period_us < 0) return true;
  if (report_period_us == 0) return commanded;
  return sim_us() - last_set_us >= report_period_us;
}

void Bridge::maybe_report() {
  if (connected && report_due()) report_set();
  else if (!connected) publish_state();  // no one on the pty: LCM and the capture still hear
}

uint16_t Bridge::status_flags() const {
  return (uint16_t)((faults & IWP_FAULT_WATCHDOG ? 0 : IWP_STATUS_MOTORS_ENABLED) |
                    (lockstep ? IWP_STATUS_LOCKSTEP : 0) |
                    (rd.stale && !real_only ? IWP_STATUS_VIRTUAL_STALE : 0));
}

void Bridge::publish_pose() {
  if (server) return;  // the server publishes it
  iws_robot_state o = *iws_world_robot_state(world, robot);
  if (augmented) o.x = odo.x, o.y = odo.y, o.dir = odo.dir;  // the chair's pose is its odometry
  out.pose(sim_us(), o);
}

void Bridge::publish_state() {
  publish_pose();
  out.status(sim_us(), real_only ? "real" : (augmented ? "augmented" : "virtual"), status_flags(),
             faults, (int64_t)cycles);
}

void Bridge::report_set() {
  last_set_us = sim_us();
  commanded = false;
  // A set the control software has not begun to read gives way to this newer one.
  if (!tx.empty()) tx.coalesce();
  // Real mode passes the boards' clock through; otherwise the world's (in lockstep augmented
  // mode the two step together).
  const uint32_t t = real_only ? boards.reports().status.u.status.time_us : (uint32_t)rd.t_us;
  iwp_msg m;
  std::memset(&m, 0, sizeof m);
  m.type = IWP_PROXIMITY;
  m.u.proximity.time_us = t;
  if (real_only) {
    m.u.proximity.count = (uint8_t)real_n;  // passthrough
    std::memcpy(m.u.proximity.ch, real_ch, sizeof real_ch[0] * (size_t)real_n);
  } else if (augmented) {
    // Per channel, the conservative merge of the real and the virtual reading. Both are this
    // cycle's (lockstep); the real ones are unusable while the boards are silent.
    m.u.proximity.count = (uint8_t)real_n;
    for (int k = 0; k < real_n; ++k) {
      const bool virt = k < rd.n && !rd.stale;  // stale virtual data: real only
      const iwp_channel none{real_ch[k].kind, IWP_PROX_INVALID, 0};
      m.u.proximity.ch[k] = iwp_merge(real_ch[k], boards_ok, virt ? rd.ch[k] : none, virt);
    }
    out.proximity_as(sim_us(), "PROXIMITY_REAL", real_ch, real_n);
    out.proximity_as(sim_us(), "PROXIMITY_VIRTUAL", rd.ch, rd.stale ? 0 : rd.n);
  } else {
    m.u.proximity.count = (uint8_t)rd.n;
    for (int k = 0; k < rd.n; ++k)  // a silent server vouches for nothing
      m.u.proximity.ch[k] = rd.stale ? iwp_channel{rd.ch[k].kind, IWP_PROX_INVALID, 0} : rd.ch[k];
  }
  if (report_mask & IWP_REPORT_PROXIMITY) send(&m, true);
  out.proximity(sim_us(), m.u.proximity.ch, m.u.proximity.count);
  std::memset(&m, 0, sizeof m);
  m.type = IWP_ENCODERS;
  m.u.encoders.time_us = t;
  if (augmented) {
    m.u.encoders.left = boards.reports().encoders.u.encoders.left;
    m.u.encoders.right = boards.reports().encoders.u.encoders.right;
  } else {
    m.u.encoders.left = rd.enc[0];
    m.u.encoders.right = rd.enc[1];
  }
  if (report_mask & IWP_REPORT_ENCODERS) send(&m, true);
  std::memset(&m, 0, sizeof m);
  m.type = IWP_INPUTS;
  m.u.inputs.time_us = t;
  // Augmented: the real bumper, or a touch of a virtual body.
  m.u.inputs.bumper = (uint8_t)(rd.collision || (augmented && boards.reports().inputs.u.inputs.bumper));
  m.u.inputs.joy_x = (int16_t)std::lround(rd.jx * 10000.0f);
  m.u.inputs.joy_y = (int16_t)std::lround(rd.jy * 10000.0f);
  if (report_mask & IWP_REPORT_INPUTS) send(&m, true);
  std::memset(&m, 0, sizeof m);
  m.type = IWP_STATUS;
  m.u.status.time_us = t;
  m.u.status.flags = status_flags();
  m.u.status.faults = faults;
  // The pose goes out before STATUS ends the set: a control software that stops after its
  // last cycle and hangs up must not race the last pose. With --server the server publishes it.
  publish_pose();
  send(&m, true);  // STATUS ends a report set
  out.status(sim_us(), real_only ? "real" : (augmented ? "augmented" : "virtual"),
             m.u.status.flags, faults, (int64_t)cycles);
}

void Bridge::handle(const iwp_msg& m) {
  ++frames_in;
  if (m.type == IWP_HELLO) {
    iwp_msg hello;
    std::memset(&hello, 0, sizeof hello);
    hello.type = IWP_HELLO;
    hello.u.hello.version_major = IWP_VERSION;
    hello.u.hello.board_id = (uint16_t)robot;
    send(&hello);
    connected = true;
    last_command_us = now_us();  // the watchdog counts from the greeting
    if (augmented) take_real();
    report_set();  // the readings before the first cycle
  } else if (m.type == IWP_REPORT_CONFIG) {
    report_mask = m.u.report_config.mask;
    report_period_us = (int64_t)m.u.report_config.period_ms * 1000;
  } else if (m.type == IWP_MOTORS) {
    commanded = true;
    out.motors(sim_us(), m.u.motors.left / 10000.0, m.u.motors.right / 10000.0, m.u.motors.enable);
  }
  if (m.type == IWP_MOTORS && !m.u.motors.enable) {
    cmd[0] = cmd[1] = 0;
    set_motors(0, 0);  // motors off at once; not a control cycle
  } else if (m.type == IWP_MOTORS && !lockstep) {
    cmd[0] = m.u.motors.left / 10000.0;  // taken at the next step (virtual) or forwarded now
    cmd[1] = m.u.motors.right / 10000.0;
    last_command_us = now_us();
    if (augmented && boards_ok && !(faults & IWP_FAULT_WATCHDOG))
      boards.send_motors(m.u.motors.left, m.u.motors.right, 1);
  } else if (m.type == IWP_MOTORS && augmented) {
    augmented_cycle(m.u.motors.left, m.u.motors.right);
  } else if (m.type == IWP_MOTORS && server) {
    server_cycle(m.u.motors.left / 10000.0, m.u.motors.right / 10000.0);
    ++cycles;
    maybe_report();
  } else if (m.type == IWP_MOTORS) {
    set_motors(m.u.motors.left / 10000.0, m.u.motors.right / 10000.0);
    step();
  }
}

bool Bridge::watchdog(int64_t now) {
  const bool silent = !connected || now - last_command_us > watchdog_us;
  if (silent && connected && !(faults & IWP_FAULT_WATCHDOG)) {
    std::fprintf(stderr, "iwbridge: watchdog: no motor command for %lld ms: motors off\n",
                 (long long)(watchdog_us / 1000));
    faults |= IWP_FAULT_WATCHDOG;
    ++watchdog_trips;
    cmd[0] = cmd[1] = 0;
  }
  if (!silent) faults &= (uint16_t)~IWP_FAULT_WATCHDOG;
  return silent;
}

void Bridge::hang_up() {
  std::fprintf(stderr, "iwbridge: the control software hung up: motors off\n");
  ++hangups;
  cmd[0] = cmd[1] = 0;
  set_motors(0, 0);
  if (boards_ok) boards.send_motors(0, 0, 1);
  connected = hung_up = false;
  finish_received();
  tx.clear();  // nothing queued for the last control software reaches the next one
  tcflush(pty.master, TCOFLUSH);
  iwp_counters_add(&totals, &dec.counters);  // the summary counts every connection
  iwp_decoder_init(&dec);
}

void Bridge::read_pty() {
  uint8_t buf[1024];
  const ssize_t n = read(pty.master, buf, sizeof buf);
  if (n > 0) {
    receive(buf, (size_t)n);
  } else if (n < 0 && errno == EIO) {  // no one has the slave open
    if (connected) hung_up = true;
    else usleep(10000);
  } else if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
    hung_up = connected;
  }
}

}  // namespace iwb
