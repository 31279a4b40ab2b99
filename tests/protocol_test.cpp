// SPDX-License-Identifier: MIT
// The boards' protocol (bridge/PROTOCOL.md): the shared vectors, the stream decoder's failure
// modes (each counted, never a crash), and the conservative merge rule.
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "iwproto/merge.h"
#include "iwproto/protocol.h"
#include "support.hpp"

namespace {

struct Vector {
  std::string name;
  iwp_msg msg;
  std::vector<uint8_t> frame;
};

std::vector<uint8_t> unhex(const std::string& h) {
  std::vector<uint8_t> out;
  for (size_t i = 0; i + 1 < h.size(); i += 2) out.push_back((uint8_t)std::stoi(h.substr(i, 2), nullptr, 16));
  return out;
}

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// Parses the fields column into a message (the same syntax tools/iwproto.py reads).
iwp_msg parse(int type, int seq, const std::string& fields) {
  iwp_msg m;
  std::memset(&m, 0, sizeof m);
  m.type = (uint8_t)type;
  m.sequence = (uint16_t)seq;
  std::istringstream in(fields);
  std::string item;
  while (in >> item) {
    const std::string key = item.substr(0, item.find('=')), val = item.substr(item.find('=') + 1);
    const long long v = key == "ch" ? 0 : std::stoll(val);
    if (key == "major") m.u.hello.version_major = (uint8_t)v;
    else if (key == "minor") m.u.hello.version_minor = (uint8_t)v;
    else if (key == "board") m.u.hello.board_id = (uint16_t)v;
    else if (key == "period") m.u.report_config.period_ms = (uint16_t)v;
    else if (key == "mask") m.u.report_config.mask = (uint8_t)v;
    else if (key == "enable") m.u.motors.enable = (uint8_t)v;
    else if (key == "bumper") m.u.inputs.bumper = (uint8_t)v;
    else if (key == "jx") m.u.inputs.joy_x = (int16_t)v;
    else if (key == "jy") m.u.inputs.joy_y = (int16_t)v;
    else if (key == "flags") m.u.status.flags = (uint16_t)v;
    else if (key == "faults") m.u.status.faults = (uint16_t)v;
    else if (key == "time") {
      if (type == IWP_PROXIMITY) m.u.proximity.time_us = (uint32_t)v;
      if (type == IWP_ENCODERS) m.u.encoders.time_us = (uint32_t)v;
      if (type == IWP_INPUTS) m.u.inputs.time_us = (uint32_t)v;
      if (type == IWP_STATUS) m.u.status.time_us = (uint32_t)v;
    } else if (key == "left" || key == "right") {
      const bool left = key == "left";
      if (type == IWP_MOTORS) (left ? m.u.motors.left : m.u.motors.right) = (int16_t)v;
      else (left ? m.u.encoders.left : m.u.encoders.right) = (int32_t)v;
    } else if (key == "ch") {
      std::istringstream cs(val);
      std::string c;
      while (std::getline(cs, c, ',')) {
        unsigned kind, status, value;
        REQUIRE(std::sscanf(c.c_str(), "%u:%u:%u", &kind, &status, &value) == 3);
        m.u.proximity.ch[m.u.proximity.count++] = iwp_channel{(uint8_t)kind, (uint8_t)status, (uint16_t)value};
      }
    }
  }
  return m;
}

std::vector<Vector> vectors() {
  std::ifstream f(std::string(IWSIM_TEST_DATA) + "/protocol_vectors.txt");
  REQUIRE(f);
  std::vector<Vector> out;
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cols;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, '|')) cols.push_back(trim(c));
    REQUIRE(cols.size() == 5);
    out.push_back({cols[0], parse(std::stoi(cols[1]), std::stoi(cols[2]), cols[3]), unhex(cols[4])});
  }
  return out;
}

bool same(const iwp_msg& a, const iwp_msg& b) {
  uint8_t fa[IWP_MAX_FRAME], fb[IWP_MAX_FRAME];
  const size_t na = iwp_encode(&a, fa, sizeof fa), nb = iwp_encode(&b, fb, sizeof fb);
  return na > 0 && na == nb && std::memcmp(fa, fb, na) == 0;
}

struct Collect {
  std::vector<iwp_msg> got;
  static void on(void* u, const iwp_msg* m) { static_cast<Collect*>(u)->got.push_back(*m); }
};

}  // namespace

TEST_CASE("protocol: CRC-16/CCITT-FALSE check value", "[protocol]") {
  CHECK(iwp_crc16((const uint8_t*)"123456789", 9) == 0x29B1);
}

TEST_CASE("protocol: every vector encodes to its bytes and decodes back", "[protocol]") {
  const std::vector<Vector> vs = vectors();
  REQUIRE(vs.size() == 9);
  for (const Vector& v : vs) {
    INFO(v.name);
    uint8_t frame[IWP_MAX_FRAME];
    const size_t n = iwp_encode(&v.msg, frame, sizeof frame);
    REQUIRE(n == v.frame.size());
    CHECK(std::memcmp(frame, v.frame.data(), n) == 0);
    CHECK(frame[n - 1] == 0);
    CHECK(std::memchr(frame, 0, n - 1) == nullptr);  // COBS: the delimiter is the only zero
    iwp_msg back;
    REQUIRE(iwp_decode_frame(v.frame.data(), v.frame.size() - 1, &back) == 0);
    CHECK(same(back, v.msg));
  }
}

TEST_CASE("protocol: the stream decoder resynchronises and counts every failure", "[protocol]") {
  const std::vector<Vector> vs = vectors();
  std::vector<uint8_t> s;
  auto put = [&](const std::vector<uint8_t>& b) { s.insert(s.end(), b.begin(), b.end()); };
  put({0x13, 0x37, 'g', 'a', 'r', 'b', 0x00});  // garbage, then a delimiter
  put(vs[0].frame);
  put(vs[1].frame);                            // merged frames
  std::vector<uint8_t> bad = vs[2].frame;
  bad[4] ^= 0x10;                              // a flipped bit
  put(bad);
  put(std::vector<uint8_t>(300, 0x55));        // an oversize run...
  put({0x00});                                 // ...ended
  put(vs[3].frame);
  // An unknown type and a wrong version, with valid CRCs.
  for (uint8_t hdr0 : {(uint8_t)IWP_VERSION, (uint8_t)9}) {
    uint8_t raw[8] = {hdr0, hdr0 == 9 ? (uint8_t)IWP_STATUS : (uint8_t)0x7E, 0, 0, 1, 2};
    const uint16_t crc = iwp_crc16(raw, 6);
    raw[6] = (uint8_t)crc, raw[7] = (uint8_t)(crc >> 8);
    // COBS by hand for these bytes: 7E/STATUS 00 00 01 02 crc...
    std::vector<uint8_t> enc;
    std::vector<uint8_t> block;
    auto flush = [&]() { enc.push_back((uint8_t)(block.size() + 1)); enc.insert(enc.end(), block.begin(), block.end()); block.clear(); };
    for (uint8_t b : raw) {
      if (b == 0) flush();
      else block.push_back(b);
    }
    flush();
    enc.push_back(0);
    put(enc);
  }
  put(vs[4].frame);
  iwp_decoder d;
  iwp_decoder_init(&d);
  Collect c;
  for (size_t at = 0; at < s.size();) {  // arbitrary splits, one byte to eleven
    const size_t n = 1 + (at * 7) % 11;
    iwp_decoder_feed(&d, s.data() + at, std::min(n, s.size() - at), Collect::on, &c);
    at += n;
  }
  REQUIRE(c.got.size() == 4);
  CHECK(same(c.got[0], vs[0].msg));
  CHECK(same(c.got[1], vs[1].msg));
  CHECK(same(c.got[2], vs[3].msg));
  CHECK(same(c.got[3], vs[4].msg));
  CHECK(d.counters.frames == 4);
  CHECK(d.counters.crc_errors + d.counters.cobs_errors + d.counters.too_short >= 2);
  CHECK(d.counters.oversize == 1);
  CHECK(d.counters.unknown_types == 1);
  CHECK(d.counters.other_versions == 1);
  CHECK(d.counters.sequence_gaps == 0);  // the decoded ones are 0, 1, 2, 3
  CHECK(d.counters.garbage_bytes >= 300 + 6);
  // A lost frame shows as a gap in the sequence numbers.
  iwp_decoder g;
  iwp_decoder_init(&g);
  iwp_decoder_feed(&g, vs[0].frame.data(), vs[0].frame.size(), nullptr, nullptr);  // 0
  iwp_decoder_feed(&g, vs[4].frame.data(), vs[4].frame.size(), nullptr, nullptr);  // 3
  CHECK(g.counters.sequence_gaps == 1);
}

TEST_CASE("protocol: random bytes never crash the decoder and never decode by chance",
          "[protocol]") {
  iwp_decoder d;
  iwp_decoder_init(&d);
  uint64_t x = 99;
  std::vector<uint8_t> buf(1 << 16);
  for (uint8_t& b : buf) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    b = (uint8_t)(x >> 56);
    if (b < 8) b = 0;  // frequent delimiters: many short candidate frames
  }
  Collect c;
  iwp_decoder_feed(&d, buf.data(), buf.size(), Collect::on, &c);
  CHECK(c.got.size() <= 2);  // a 16-bit CRC: about 1 in 65536 candidates slips through
  CHECK(d.counters.garbage_bytes > 50000);
}

TEST_CASE("protocol: encoding refuses what it cannot represent", "[protocol]") {
  iwp_msg m;
  std::memset(&m, 0, sizeof m);
  uint8_t out[IWP_MAX_FRAME];
  m.type = 0x55;
  CHECK(iwp_encode(&m, out, sizeof out) == 0);
  m.type = IWP_PROXIMITY;
  m.u.proximity.count = IWP_MAX_CHANNELS + 1;
  CHECK(iwp_encode(&m, out, sizeof out) == 0);
  m.u.proximity.count = IWP_MAX_CHANNELS;  // the largest frame fits the bound
  CHECK(iwp_encode(&m, out, sizeof out) > 0);
  CHECK(iwp_encode(&m, out, 10) == 0);
}

TEST_CASE("merge: the conservative rule's cases", "[merge]") {
  const iwp_channel ok_near{0, IWP_PROX_OK, 800}, ok_far{0, IWP_PROX_OK, 2500};
  const iwp_channel none{0, IWP_PROX_NO_ECHO, 0}, invalid{0, IWP_PROX_INVALID, 0};
  auto m = [](iwp_channel r, int rf, iwp_channel v, int vf) { return iwp_merge(r, rf, v, vf); };
  CHECK(m(ok_far, 1, ok_near, 1).value == 800);      // the nearer wins, whichever source
  CHECK(m(ok_near, 1, ok_far, 1).value == 800);
  CHECK(m(none, 1, ok_near, 1).value == 800);        // a virtual obstacle the real chair cannot see
  CHECK(m(ok_far, 1, none, 1).value == 2500);        // a real obstacle the world does not have
  CHECK(m(ok_far, 1, ok_near, 0).value == 2500);     // stale virtual: real only
  CHECK(m(invalid, 1, ok_near, 1).value == 800);     // broken real sensor: still the obstacle
  CHECK(m(invalid, 1, ok_near, 1).status == IWP_PROX_OK);
  CHECK(m(none, 1, none, 1).status == IWP_PROX_NO_ECHO);
  CHECK(m(none, 1, none, 0).status == IWP_PROX_NO_ECHO);     // real-only "clear"
  CHECK(m(invalid, 1, none, 1).status == IWP_PROX_INVALID);  // a virtual "clear" cannot vouch
  CHECK(m(none, 0, none, 1).status == IWP_PROX_INVALID);     // stale real: nothing vouches
  CHECK(m(ok_near, 0, ok_far, 1).value == 2500);             // stale real distance is not used
  const iwp_channel ir_near{1, IWP_PROX_OK, 300}, ir_far{1, IWP_PROX_OK, 60};
  CHECK(m(ir_far, 1, ir_near, 1).value == 300);              // IR counts: larger is nearer
}

TEST_CASE("merge: never farther than any usable source, over random readings", "[merge]") {
  uint64_t x = 7;
  auto next = [&]() {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    return (uint32_t)(x >> 33);
  };
  for (int i = 0; i < 200000; ++i) {
    iwp_channel r{0, (uint8_t)(next() % 3), 0}, v{0, (uint8_t)(next() % 3), 0};
    if (r.status == IWP_PROX_OK) r.value = (uint16_t)(next() % 6000);
    if (v.status == IWP_PROX_OK) v.value = (uint16_t)(next() % 6000);
    const int rf = (int)(next() % 4 != 0), vf = (int)(next() % 4 != 0);
    const iwp_channel out = iwp_merge(r, rf, v, vf);
    const bool ru = rf && r.status == IWP_PROX_OK, vu = vf && v.status == IWP_PROX_OK;
    if (ru || vu) {
      REQUIRE(out.status == IWP_PROX_OK);
      if (ru) REQUIRE(out.value <= r.value);
      if (vu) REQUIRE(out.value <= v.value);
      REQUIRE((out.value == r.value || out.value == v.value));
    } else {
      // "Clear" only on the real sensor's fresh word.
      REQUIRE(out.status == (rf && r.status == IWP_PROX_NO_ECHO ? IWP_PROX_NO_ECHO : IWP_PROX_INVALID));
    }
  }
}
