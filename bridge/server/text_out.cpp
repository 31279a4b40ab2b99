// SPDX-License-Identifier: MIT
#include "text_out.hpp"

#include <charconv>
#include <cmath>
#include <cstring>

namespace iwsd {
namespace {

// 10^k for k = 0..9, exact as doubles.
constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};

char* general_6(double v, char* out) {
  return std::to_chars(out, out + kGChars, v, std::chars_format::general, 6).ptr;
}

}  // namespace

// The fast path covers the values messages mostly carry (sensor readings, poses, degrees): finite,
// |v| in [1e-4, 1e6). There, %g prints the six significant digits of v correctly rounded. With e
// the decimal exponent of |v|, t = |v| * 10^(5 - e) is one rounding away from the exact scaled
// value (scale exact, t < 10^6 + 1, so the error is below 2e-10); unless t lies within 1e-6 of a
// rounding tie, rounding t gives the same six digits as rounding the exact value. Near a tie, or
// if e came out wrong, the library's correctly rounded formatter takes over (as it does outside
// the range).
char* format_g(double v, char* out) {
  if (v == 0) {  // "0" or "-0", as printf
    char* p = out;
    if (std::signbit(v)) *p++ = '-';
    *p++ = '0';
    return p;
  }
  const double a = std::fabs(v);
  // Whole numbers and tenths below 10^5 (compass degrees, IR readings to 0.1): k or k / 10 has at
  // most six significant digits, and the double nearest it is far closer than the half digit
  // that would round it elsewhere, so %g prints k's digits.
  if (a < 1e5) {
    const double tenths = a * 10;
    const long k = (long)tenths;  // below 10^6
    if ((double)k == tenths && (double)k / 10 == a) {
      char digits[8];
      char* end = std::to_chars(digits, digits + sizeof digits, k / 10).ptr;
      char* p = out;
      if (v < 0) *p++ = '-';
      std::memcpy(p, digits, (size_t)(end - digits));
      p += end - digits;
      if (k % 10) *p++ = '.', *p++ = (char)('0' + k % 10);
      return p;
    }
  }
  if (!(a >= 1e-4 && a < 999999.5)) return general_6(v, out);
  int e = 5;  // the decimal exponent of a, from 10^e <= a (a < 10^-4 and a >= 10^6 are out)
  if (a < 1.0) {
    e = a >= 0.1 ? -1 : a >= 0.01 ? -2 : a >= 0.001 ? -3 : -4;
  } else {
    while (e > 0 && a < kPow10[e]) --e;
  }
  const int shift = 5 - e;  // 0..9
  const double t = a * kPow10[shift];
  const double r = std::nearbyint(t);
  if (std::fabs(t - r) > 0.5 - 1e-6 || r < 1e5 || r > 1e6) return general_6(v, out);
  long digits = (long)r;  // six digits, or 10^6 when it rounded up to the next power of ten
  int x = e;              // the exponent of the rounded value: %g's choice of notation
  if (digits == 1000000) digits = 100000, ++x;
  if (x > 5) return general_6(v, out);  // rounded up to 10^6: exponential notation
  char d[6];
  for (int k = 5; k >= 0; --k) d[k] = (char)('0' + digits % 10), digits /= 10;
  char* p = out;
  if (v < 0) *p++ = '-';
  // Fixed notation with 5 - x decimals; the six digits start at 10^x.
  int last = 5;  // the last digit kept: trailing zeros of the fraction go
  const int int_digits = x >= 0 ? x + 1 : 0;
  while (last >= int_digits && d[last] == '0') --last;
  if (x >= 0) {
    for (int k = 0; k < int_digits; ++k) *p++ = d[k];
    if (last >= int_digits) {
      *p++ = '.';
      for (int k = int_digits; k <= last; ++k) *p++ = d[k];
    }
  } else {
    *p++ = '0';
    *p++ = '.';
    for (int k = 0; k < -x - 1; ++k) *p++ = '0';
    for (int k = 0; k <= last; ++k) *p++ = d[k];
  }
  return p;
}

void TextOut::grow(size_t more) {
  size_t cap = cap_ < 256 ? 256 : cap_;
  while (n_ + more >= cap) cap *= 2;
  std::unique_ptr<char[]> bigger(new char[cap]);
  if (n_) std::memcpy(bigger.get(), buf_.get(), n_);
  buf_ = std::move(bigger);
  cap_ = cap;
}

TextOut& TextOut::put_int(long long v) {
  char buf[24];
  return put(buf, (size_t)(std::to_chars(buf, buf + sizeof buf, v).ptr - buf));
}

TextOut& TextOut::put_g(double v) {
  char buf[kGChars];
  return put(buf, (size_t)(format_g(v, buf) - buf));
}

}  // namespace iwsd
