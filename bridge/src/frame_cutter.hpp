// SPDX-License-Identifier: MIT
// Bytes from a tty cut into frames at each 0x00 delimiter, as they came (garbage included), for the
// capture and the decoder. Bounded: a run of bytes without a delimiter is handed on in pieces of at
// most kMaxPiece bytes, so line noise never grows memory and every byte still reaches the capture.
#pragma once
#include <cstddef>
#include <cstdint>

#include "iwproto/protocol.h"

namespace iwb {

class FrameCutter {
 public:
  static constexpr size_t kMaxPiece = 4 * IWP_MAX_FRAME;

  // Calls piece(bytes, n) for each frame ended by a delimiter in data, and for each kMaxPiece
  // bytes without one; what remains waits for more bytes.
  template <class Piece>
  void feed(const uint8_t* data, size_t n, Piece&& piece) {
    for (size_t i = 0; i < n; ++i) {
      buf_[len_++] = data[i];
      if (data[i] == 0 || len_ == kMaxPiece) {
        piece(buf_, len_);
        len_ = 0;
      }
    }
  }
  // Hands on what waits for a delimiter (the line went quiet for good: a hang-up, the end).
  template <class Piece>
  void finish(Piece&& piece) {
    if (len_ > 0) piece(buf_, len_);
    len_ = 0;
  }
  void clear() { len_ = 0; }

 private:
  uint8_t buf_[kMaxPiece];
  size_t len_ = 0;
};

}  // namespace iwb
