// SPDX-License-Identifier: MIT
// The server's message text: printf's %g without printf, and an appending writer that keeps its
// buffer from one message to the next (a Measures a robot a cycle allocates nothing once warm).
#pragma once
#include <cstddef>
#include <cstring>
#include <memory>
#include <string>

namespace iwsd {

// Writes printf("%g", v) (6 significant digits, trailing zeros dropped, fixed notation for
// decimal exponents -4..5, exponential otherwise) at out, which holds at least kGChars bytes;
// returns the end (no NUL). Byte for byte what glibc's printf writes, in the "C" locale.
constexpr size_t kGChars = 32;
char* format_g(double v, char* out);

// Text appended to a buffer that is cleared, not freed, between messages: an append is a copy,
// and the buffer grows only when a message is longer than any before.
class TextOut {
 public:
  void clear() { n_ = 0; }
  TextOut& put(const char* text) { return put(text, std::strlen(text)); }
  TextOut& put(const char* text, size_t n) {
    if (n_ + n >= cap_) grow(n);  // always room for the NUL c_str() writes
    std::memcpy(buf_.get() + n_, text, n);
    n_ += n;
    return *this;
  }
  TextOut& put(const std::string& text) { return put(text.data(), text.size()); }
  TextOut& put_int(long long v);
  TextOut& put_g(double v);
  size_t size() const { return n_; }
  size_t capacity() const { return cap_; }
  // The text with a NUL after it (every server datagram ends with one); valid until the next put.
  const char* c_str() {
    if (cap_ == 0) grow(0);
    buf_[n_] = '\0';
    return buf_.get();
  }
  std::string str() const { return std::string(buf_.get() ? buf_.get() : "", n_); }

 private:
  void grow(size_t more);
  std::unique_ptr<char[]> buf_;
  size_t n_ = 0, cap_ = 0;
};

}  // namespace iwsd
