// SPDX-License-Identifier: MIT
#include "capture_reader.hpp"

#include <cerrno>
#include <cstring>

namespace iwb {

namespace {

constexpr uint32_t kSync = 0xEDA1DA01u;

uint64_t be(const uint8_t* p, int n) {
  uint64_t v = 0;
  for (int k = 0; k < n; ++k) v = v << 8 | p[k];
  return v;
}

}  // namespace

CaptureReader::~CaptureReader() {
  if (f_) std::fclose(f_);
}

bool CaptureReader::open(const std::string& path, std::string* err) {
  f_ = std::fopen(path.c_str(), "rb");
  if (!f_) {
    *err = path + ": cannot read the capture: " + std::strerror(errno);
    return false;
  }
  offset_ = 0;
  return true;
}

bool CaptureReader::open_memory(const void* data, size_t n) {
  static const char empty = 0;
  // fmemopen refuses a size of 0; an empty capture reads as one byte past its end.
  f_ = fmemopen(const_cast<void*>(n ? data : &empty), n ? n : 1, "rb");
  offset_ = 0;
  if (f_ && n == 0) std::fgetc(f_);
  return f_ != nullptr;
}

CaptureReader::Result CaptureReader::next(CaptureRecord* r, std::string* why) {
  uint8_t head[28];  // sync, event number, timestamp, channel length, data length
  const size_t got = std::fread(head, 1, sizeof head, f_);
  const uint64_t at = offset_;
  auto where = [&](const std::string& what) { return "byte " + std::to_string(at) + ": " + what; };
  if (got == 0) return kEnd;
  if (got < sizeof head) {
    *why = where("the capture ends inside a record's header");
    return kCut;
  }
  if ((uint32_t)be(head, 4) != kSync) {
    *why = where("no record starts here (no sync word)");
    return kDamaged;
  }
  const int32_t channel_len = (int32_t)(uint32_t)be(head + 20, 4);
  const int32_t data_len = (int32_t)(uint32_t)be(head + 24, 4);
  if (channel_len < 1 || channel_len > kMaxChannel) {
    *why = where("channel length " + std::to_string(channel_len) + " is outside [1, " +
                 std::to_string(kMaxChannel) + "]");
    return kDamaged;
  }
  if (data_len < 0 || data_len > kMaxData) {
    *why = where("data length " + std::to_string(data_len) + " is outside [0, " +
                 std::to_string(kMaxData) + "]");
    return kDamaged;
  }
  r->offset = at;
  r->eventnum = (int64_t)be(head + 4, 8);
  r->timestamp = (int64_t)be(head + 12, 8);
  r->channel.resize((size_t)channel_len);
  r->data.resize((size_t)data_len);
  if (std::fread(&r->channel[0], 1, (size_t)channel_len, f_) != (size_t)channel_len ||
      std::fread(r->data.data(), 1, (size_t)data_len, f_) != (size_t)data_len) {
    *why = where("the capture ends inside a record");
    return kCut;
  }
  offset_ += sizeof head + (uint64_t)channel_len + (uint64_t)data_len;
  return kRecord;
}

}  // namespace iwb
