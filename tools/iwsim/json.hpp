// SPDX-License-Identifier: MIT
// A minimal JSON writer for the command line's output: numbers in the shortest form that reads
// back to the same double (std::to_chars), so printed values are exact.
#pragma once
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace iwcli {

class Json {
 public:
  Json& begin_object() { sep(); out_ += '{'; first_ = true; return *this; }
  Json& end_object() { out_ += '}'; first_ = false; return *this; }
  Json& begin_array() { sep(); out_ += '['; first_ = true; return *this; }
  Json& end_array() { out_ += ']'; first_ = false; return *this; }
  Json& key(const char* k) {
    sep();
    string_literal(k);
    out_ += ':';
    first_ = true;  // the value follows without a comma
    return *this;
  }
  Json& num(double v) {
    sep();
    if (!std::isfinite(v)) { out_ += "null"; return *this; }
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, r.ptr);
    return *this;
  }
  Json& integer(long long v) { sep(); out_ += std::to_string(v); return *this; }
  Json& boolean(bool v) { sep(); out_ += v ? "true" : "false"; return *this; }
  Json& null() { sep(); out_ += "null"; return *this; }
  Json& str(const std::string& s) { sep(); string_literal(s.c_str()); return *this; }
  Json& hex64(uint64_t v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "%016llx", (unsigned long long)v);
    return str(buf);
  }
  const std::string& text() const { return out_; }
  void clear() { out_.clear(); first_ = true; }

 private:
  void sep() {
    if (!first_) out_ += ',';
    first_ = false;
  }
  void string_literal(const char* s) {
    out_ += '"';
    for (; *s; ++s) {
      unsigned char c = (unsigned char)*s;
      if (c == '"' || c == '\\') { out_ += '\\'; out_ += (char)c; }
      else if (c < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        out_ += buf;
      } else out_ += (char)c;
    }
    out_ += '"';
  }
  std::string out_;
  bool first_ = true;
};

}  // namespace iwcli
