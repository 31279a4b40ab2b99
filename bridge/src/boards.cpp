// SPDX-License-Identifier: MIT
#include "boards.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "serial_port.hpp"

namespace iwb {

bool Boards::open(const std::string& path,
                  std::function<void(int, const uint8_t*, size_t)> on_frame, std::string* err,
                  int timeout_ms) {
  on_frame_ = std::move(on_frame);
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY);
  if (fd_ < 0) {
    *err = path + ": cannot open the boards: " + std::strerror(errno);
    return false;
  }
  // Non-blocking: boards that stop reading (flow control, a wedged emulator) must never stop the
  // bridge's cycle or its watchdog.
  fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);
  tx_.clear();
  cutter_.clear();
  if (!configure_serial(fd_, baud, err)) {
    *err = path + ": " + *err;
    ::close(fd_);
    fd_ = -1;
    return false;
  }
  iwp_decoder_init(&dec_);
  iwp_msg hello;
  std::memset(&hello, 0, sizeof hello);
  hello.type = IWP_HELLO;
  hello.u.hello.version_major = IWP_VERSION;
  set_done_ = hello_ = false;
  if (!send(&hello) || !wait_set(timeout_ms) || !hello_) {
    *err = path + ": the boards did not answer";
    ::close(fd_);
    fd_ = -1;
    return false;
  }
  return true;
}

void Boards::close() {
  if (fd_ < 0) return;
  iwp_msg off;
  std::memset(&off, 0, sizeof off);
  off.type = IWP_MOTORS;  // enable 0: the motors off, not a cycle
  send(&off);
  // The last word gets a bounded wait to reach the wire (at exit only, never in a cycle).
  for (int tries = 0; pending() && tries < 10; ++tries) {
    struct pollfd p = {fd_, POLLOUT, 0};
    if (poll(&p, 1, 20) < 0 && errno != EINTR) break;
    if (!flush()) break;
  }
  ::close(fd_);
  fd_ = -1;
}

bool Boards::send(iwp_msg* m) {
  uint8_t frame[IWP_MAX_FRAME];
  m->sequence = seq_++;
  const size_t n = iwp_encode(m, frame, sizeof frame);
  if (on_frame_) on_frame_(1, frame, n);
  // A command the tty has not taken yet gives way to the newer one; a full queue drops, counted.
  const bool command = m->type == IWP_MOTORS;
  if (command) tx_.coalesce();
  tx_.push(frame, n, command);
  return flush();
}

void Boards::on_msg(void* user, const iwp_msg* m) {
  Boards* b = static_cast<Boards*>(user);
  switch (m->type) {
    case IWP_HELLO: b->hello_ = true; break;
    case IWP_PROXIMITY: b->reports_.proximity = *m; break;
    case IWP_ENCODERS: b->reports_.encoders = *m; break;
    case IWP_INPUTS: b->reports_.inputs = *m; break;
    case IWP_STATUS: b->reports_.status = *m; b->set_done_ = true; break;
    default: break;
  }
}

bool Boards::wait_set(int timeout_ms) {
  while (!set_done_) {
    struct pollfd p = {fd_, (short)(POLLIN | (pending() ? POLLOUT : 0)), 0};
    const int r = poll(&p, 1, timeout_ms);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    if ((p.revents & POLLOUT) && !flush()) return false;
    if (!(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
    uint8_t buf[1024];
    const ssize_t n = read(fd_, buf, sizeof buf);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) return false;
    consume(buf, (size_t)n);
  }
  return true;
}

void Boards::consume(const uint8_t* buf, size_t n) {
  cutter_.feed(buf, n, [this](const uint8_t* piece, size_t len) {  // for the capture, then decoded
    if (on_frame_) on_frame_(0, piece, len);
    iwp_decoder_feed(&dec_, piece, len, on_msg, this);
  });
}

bool Boards::read_available() {
  for (;;) {
    struct pollfd p = {fd_, POLLIN, 0};
    if (poll(&p, 1, 0) <= 0) return !(p.revents & (POLLHUP | POLLERR));
    uint8_t buf[1024];
    const ssize_t n = read(fd_, buf, sizeof buf);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) return true;
    if (n <= 0) return false;
    consume(buf, (size_t)n);
  }
}

bool Boards::send_motors(int16_t left, int16_t right, int enable) {
  iwp_msg m;
  std::memset(&m, 0, sizeof m);
  m.type = IWP_MOTORS;
  m.u.motors.left = left;
  m.u.motors.right = right;
  m.u.motors.enable = (uint8_t)enable;
  return send(&m);
}

bool Boards::exchange(int16_t left, int16_t right, int enable, int timeout_ms) {
  set_done_ = false;
  return send_motors(left, right, enable) && wait_set(timeout_ms);
}

void Odometry::update(int32_t left, int32_t right) {
  if (!started) {
    last[0] = left, last[1] = right;
    started = true;
    return;
  }
  const double dl = (left - last[0]) * per_tick, dr = (right - last[1]) * per_tick;
  last[0] = left, last[1] = right;
  const double ds = 0.5 * (dl + dr), dth = (dr - dl) / track;
  x += ds * std::cos(dir + 0.5 * dth);
  y += ds * std::sin(dir + 0.5 * dth);
  dir = std::remainder(dir + dth, 2 * kPi);
}

}  // namespace iwb
