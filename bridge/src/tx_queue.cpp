// SPDX-License-Identifier: MIT
#include "tx_queue.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace iwb {

bool TxQueue::push(const uint8_t* frame, size_t n, bool replaceable) {
  if (count_ == kSlots || n == 0 || n > IWP_MAX_FRAME) {
    ++dropped_;
    return false;
  }
  Slot& s = slots_[(head_ + count_) % kSlots];
  std::memcpy(s.bytes, frame, n);
  s.n = (uint16_t)n;
  s.replaceable = replaceable;
  ++count_;
  return true;
}

int TxQueue::coalesce() {
  // The head frame stays if it is begun; the other frames are compacted in order, keeping only
  // those that are not replaceable.
  const int first = written_ > 0 ? 1 : 0;
  int kept = first, dropped = 0;
  for (int i = first; i < count_; ++i) {
    const Slot& s = slots_[(head_ + i) % kSlots];
    if (s.replaceable) {
      ++dropped;
      continue;
    }
    if (kept != i) slots_[(head_ + kept) % kSlots] = s;
    ++kept;
  }
  count_ = kept;
  coalesced_ += (uint64_t)dropped;
  return dropped;
}

bool TxQueue::flush(int fd) {
  while (count_ > 0) {
    const Slot& s = slots_[head_];
    const ssize_t w = write(fd, s.bytes + written_, s.n - written_);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;
    if (w <= 0) return false;
    written_ += (size_t)w;
    if (written_ == s.n) {
      written_ = 0;
      head_ = (head_ + 1) % kSlots;
      --count_;
    }
  }
  return true;
}

void TxQueue::clear() {
  head_ = count_ = 0;
  written_ = 0;
}

}  // namespace iwb
