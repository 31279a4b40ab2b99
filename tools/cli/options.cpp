// SPDX-License-Identifier: MIT
#include "options.hpp"

#include <getopt.h>

#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "iwsim/iwsim.h"

namespace iwcli {

Args::Args(const char* prog, const char* usage, std::vector<Option> options)
    : prog_(prog), usage_(usage), options_(std::move(options)) {}

int Args::index_of(const char* name) const {
  for (size_t i = 0; i < options_.size(); ++i)
    if (!std::strcmp(options_[i].name, name)) return (int)i;
  return -1;
}

int Args::fail(const char* fmt, ...) {
  std::fprintf(stderr, "%s: ", prog_.c_str());
  va_list ap;
  va_start(ap, fmt);
  std::vfprintf(stderr, fmt, ap);
  va_end(ap);
  std::fprintf(stderr, "\n%s", usage_.c_str());
  exit_code_ = 2;
  return 2;
}

bool Args::parse(int argc, char** argv) {
  // Codes: 1 is getopt's for an operand; options are kFirst + their index.
  constexpr int kHelp = 1000, kVersion = 1001, kFirst = 2000;
  std::vector<option> longs;
  for (size_t i = 0; i < options_.size(); ++i)
    longs.push_back({options_[i].name, options_[i].takes_value ? required_argument : no_argument,
                     nullptr, kFirst + (int)i});
  longs.push_back({"help", no_argument, nullptr, kHelp});
  longs.push_back({"version", no_argument, nullptr, kVersion});
  longs.push_back({nullptr, 0, nullptr, 0});
  // getopt wants a program name first: the sub-command's arguments get one in front.
  std::vector<char*> av;
  av.push_back(const_cast<char*>(prog_.c_str()));
  for (int i = 0; i < argc; ++i) av.push_back(argv[i]);
  av.push_back(nullptr);
  optind = 0;  // glibc: start afresh (a process may parse more than once)
  opterr = 0;  // the messages below name the option
  // "-" keeps operands in place, in order, as code 1 (so "run FILE --seed 3" works).
  for (int opt; (opt = getopt_long((int)av.size() - 1, av.data(), "-", longs.data(), nullptr)) != -1;) {
    if (opt == 1) positional_.push_back(optarg);
    else if (opt == kHelp) {
      std::fputs(usage_.c_str(), stdout);
      exit_code_ = 0;
      return false;
    } else if (opt == kVersion) {
      // "iwsim run" -> "iwsim 0.1.0"; "iwbridge" -> "iwbridge 0.1.0"
      std::printf("%s %s\n", prog_.substr(0, prog_.find(' ')).c_str(), iws_version());
      exit_code_ = 0;
      return false;
    } else if (opt >= kFirst && opt < kFirst + (int)options_.size()) {
      given_.push_back({opt - kFirst, optarg});
    } else {
      const char* arg = av[optind - 1];
      if (optopt >= kFirst && optopt < kFirst + (int)options_.size()) fail("%s needs a value", arg);
      else fail("unknown option '%s'", arg);
      return false;
    }
  }
  return true;
}

bool Args::has(const char* name) const {
  const int k = index_of(name);
  for (const auto& g : given_)
    if (g.first == k) return true;
  return false;
}

const char* Args::value(const char* name) const {
  const int k = index_of(name);
  const char* v = nullptr;
  for (const auto& g : given_)
    if (g.first == k) v = g.second;
  return v;
}

std::vector<const char*> Args::values(const char* name) const {
  const int k = index_of(name);
  std::vector<const char*> out;
  for (const auto& g : given_)
    if (g.first == k) out.push_back(g.second);
  return out;
}

bool Args::integer(const char* name, long long lo, long long hi, long long* out) {
  const char* v = value(name);
  if (!v) return true;
  char* end = nullptr;
  errno = 0;
  const long long x = std::strtoll(v, &end, 10);
  if (errno || end == v || *end || x < lo || x > hi) {
    fail("--%s %s: not a whole number in [%lld, %lld]", name, v, lo, hi);
    return false;
  }
  *out = x;
  return true;
}

bool Args::unsigned64(const char* name, unsigned long long* out) {
  const char* v = value(name);
  if (!v) return true;
  char* end = nullptr;
  errno = 0;
  const unsigned long long x = std::strtoull(v, &end, 10);
  // strtoull takes "-1" as 2^64-1 and skips leading space: only digits are a whole number here.
  if (errno || end == v || *end || !(v[0] >= '0' && v[0] <= '9')) {
    fail("--%s %s: not a whole number in [0, 2^64-1]", name, v);
    return false;
  }
  *out = x;
  return true;
}

bool Args::real(const char* name, double lo, double hi, double* out) {
  const char* v = value(name);
  if (!v) return true;
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(v, &end);
  if (errno || end == v || *end || !std::isfinite(x) || x < lo || x > hi) {
    fail("--%s %s: not a number in [%g, %g]", name, v, lo, hi);
    return false;
  }
  *out = x;
  return true;
}

}  // namespace iwcli
