// SPDX-License-Identifier: MIT
// The server's message text: printf's %g without printf, and an appending writer that keeps its
// buffer from one message to the next (a Measures a robot a cycle allocates nothing once warm).
#pragma once
#include <cstddef>
#include <cstring>
#include <string>

namespace iwsd {

// Writes printf("%g", v) (6 significant digits, trailing zeros dropped, fixed notation for
// decimal exponents -4..5, exponential otherwise) at out, which holds at least kGChars bytes;
// returns the end (no NUL). Byte for byte what glibc's printf writes, in the "C" locale.
constexpr size_t kGChars = 32;
char* format_g(double v, char* out);

// Text appended to a string that is cleared, not freed, between messages.
class TextOut {
 public:
  void clear() { s_.clear(); }
  TextOut& put(const char* text) { return put(text, std::strlen(text)); }
  TextOut& put(const char* text, size_t n) {
    s_.append(text, n);
    return *this;
  }
  TextOut& put(const std::string& text) { return put(text.data(), text.size()); }
  TextOut& put_int(long long v);
  TextOut& put_g(double v);
  const std::string& str() const { return s_; }

 private:
  std::string s_;
};

}  // namespace iwsd
