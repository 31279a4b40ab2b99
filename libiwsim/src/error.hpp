// SPDX-License-Identifier: MIT
// Filling the caller's iws_error: one place, printf-style.
#pragma once
#include <cstdarg>
#include <cstdio>

#include "iwsim/base.h"

namespace iws {

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
inline iws_status fail(iws_error* err, iws_status status, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  iws_error_vset(err, status, fmt, ap);  // the one writer (world.cpp)
  va_end(ap);
  return status;
}

constexpr double kPi = 3.14159265358979323846;
inline double deg2rad(double d) { return d * (kPi / 180.0); }
inline double rad2deg(double r) { return r * (180.0 / kPi); }

}  // namespace iws
