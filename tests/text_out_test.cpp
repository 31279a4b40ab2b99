// SPDX-License-Identifier: MIT
// iwsimd's %g (bridge/server/text_out.*) against the C library's printf, byte for byte.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "text_out.hpp"

namespace {

std::string ours(double v) {
  char buf[iwsd::kGChars];
  return std::string(buf, iwsd::format_g(v, buf));
}

std::string printf_g(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// "" when the two forms agree on every value of `gen` (called with 0..n-1); else how many differ
// and the first.
template <class Gen>
std::string mismatches(long n, Gen gen) {
  long bad = 0;
  std::string first;
  for (long i = 0; i < n; ++i) {
    const double v = gen(i);
    const std::string a = ours(v), b = printf_g(v);
    if (a != b && bad++ == 0) first = a + " where printf writes " + b;
  }
  return bad ? std::to_string(bad) + " differ, the first: " + first : "";
}

// A fixed-seed generator of its own (splitmix64): the same values every run.
uint64_t mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

TEST_CASE("%g: the values messages carry", "[text]") {
  // Sensor readings to 0.1 as the model quantizes them (k * 0.1 is rarely the nearest double).
  CHECK(mismatches(400001, [](long i) { return (double)(i - 200000) * 0.1; }) == "");
  CHECK(mismatches(400001, [](long i) { return (double)(i - 200000) / 10.0; }) == "");
  // Whole degrees, ticks, cycle counts.
  CHECK(mismatches(200001, [](long i) { return (double)(i - 100000) * 7.0; }) == "");
  // Poses: metres with every digit used.
  CHECK(mismatches(200000, [](long i) { return 0.0001 * (double)i * 1.000001; }) == "");
}

TEST_CASE("%g: every tenth and whole number below 10^5 and the doubles beside them", "[text]") {
  // The quick path for k / 10 and k (|k| < 10^6), and its edges: the neighbours must fall through.
  CHECK(mismatches(2000001, [](long i) { return (double)(i - 1000000) / 10.0; }) == "");
  CHECK(mismatches(2000001, [](long i) { return std::nextafter((i - 1000000) / 10.0, 1e9); }) == "");
  CHECK(mismatches(2000001, [](long i) { return std::nextafter((i - 1000000) / 10.0, -1e9); }) == "");
  CHECK(mismatches(200001, [](long i) { return (double)(i - 100000); }) == "");
}

TEST_CASE("%g: random doubles over every magnitude, ties, powers of ten", "[text]") {
  // Log-uniform magnitudes from 1e-12 to 1e12, both signs.
  CHECK(mismatches(500000, [](long i) {
          const uint64_t r = mix((uint64_t)i);
          const double m = std::pow(10.0, -12.0 + 24.0 * (double)(r >> 11) * 0x1p-53);
          return (r & 1) ? -m : m;
        }) == "");
  // Any bit pattern (NaNs, infinities, denormals included).
  CHECK(mismatches(300000, [](long i) {
          const uint64_t bits = mix((uint64_t)i + 77);
          double v;
          std::memcpy(&v, &bits, sizeof v);
          return v;
        }) == "");
  // Decimal ties at the sixth digit and their neighbours, where a scaled rounding would go wrong.
  CHECK(mismatches(300000, [](long i) {
          const double tie = ((double)(100000 + i % 900000) + 0.5) * std::pow(10.0, (double)(i % 13) - 9);
          return i % 3 == 0 ? tie : std::nextafter(tie, i % 3 == 1 ? 0.0 : 1e300);
        }) == "");
  // Powers of ten and their neighbours, where the exponent and the notation change.
  CHECK(mismatches(3 * 41, [](long i) {
          const double p = std::pow(10.0, (double)(i / 3) - 20);
          return i % 3 == 0 ? p : std::nextafter(p, i % 3 == 1 ? 0.0 : 1e300);
        }) == "");
  CHECK(mismatches(8, [](long i) {
          const double v[] = {999999.5, 999999.4999999, 99999.95, 9.999995, 0.000099999995, 0.0001,
                              -0.0, 123456.5};
          return v[i];
        }) == "");
}

TEST_CASE("TextOut: appends, keeps its buffer across clears", "[text]") {
  iwsd::TextOut t;
  t.put("<A V=\"").put_g(0.7000000000000001).put("\" N=\"").put_int(-42).put("\"/>");
  CHECK(t.str() == "<A V=\"0.7\" N=\"-42\"/>");
  const size_t cap = t.capacity();
  t.clear();
  CHECK(t.str().empty());
  CHECK(t.capacity() == cap);
  CHECK(std::string(t.c_str()).empty());
  t.put(std::string("x")).put_g(-1e-5).put_g(1e6).put_g(NAN);
  CHECK(t.str() == "x-1e-051e+06nan");
  const std::string big(5000, 'a');  // longer than any before: it grows, keeping what it had
  t.put(big);
  CHECK(t.size() == 15 + 5000);
  CHECK(std::string(t.c_str()) == "x-1e-051e+06nan" + big);
}
