// SPDX-License-Identifier: MIT
// The integer a caller stored in an enum field of a C definition struct. A C caller may store any
// int there; in C++ loading an enum object that holds no enumerator's value is undefined, so the
// checks that refuse such values read the bytes, not the enum.
#pragma once
#include <cstring>
#include <type_traits>

namespace iws {

template <class E>
int enum_value(const E& e) {
  static_assert(std::is_enum<E>::value && sizeof(E) == sizeof(int), "a C enum");
  int v;
  std::memcpy(&v, &e, sizeof v);
  return v;
}

}  // namespace iws
