// SPDX-License-Identifier: MIT
// Frames waiting for a non-blocking fd (the control software's pty, the real boards' tty). A write
// never blocks the cycle: what the fd does not take now waits here, in a fixed ring of whole frames
// (no allocation), and is written as the fd drains. When the reader is not reading, report and command frames
// are coalesced (those not yet begun give way to the newest set) and a frame that still finds no
// room is dropped; both are counted. A frame begun on the wire is always finished, so the reader
// never sees a torn frame.
#pragma once
#include <cstddef>
#include <cstdint>

#include "iwproto/protocol.h"

namespace iwb {

class TxQueue {
 public:
  static constexpr int kSlots = 16;  // frames; four report sets

  // Queues a whole encoded frame (n <= IWP_MAX_FRAME). `replaceable`: a report or command frame that a newer one
  // may replace (see coalesce). False, counted in dropped(), when no slot is free.
  bool push(const uint8_t* frame, size_t n, bool replaceable);
  // Drops the queued replaceable frames not yet begun (a newer set or command replaces them); counted in
  // coalesced(). Returns how many were dropped.
  int coalesce();
  // Writes what the fd takes now, never waiting. False when the fd failed (not EAGAIN or EINTR):
  // errno tells why, and the queue is kept.
  bool flush(int fd);
  // Forgets everything queued (the reader hung up).
  void clear();
  bool empty() const { return count_ == 0; }
  int size() const { return count_; }
  uint64_t dropped() const { return dropped_; }
  uint64_t coalesced() const { return coalesced_; }

 private:
  struct Slot {
    uint8_t bytes[IWP_MAX_FRAME];
    uint16_t n;
    bool replaceable;
  };
  Slot slots_[kSlots];
  int head_ = 0, count_ = 0;
  size_t written_ = 0;  // bytes of the head frame already written
  uint64_t dropped_ = 0, coalesced_ = 0;
};

}  // namespace iwb
