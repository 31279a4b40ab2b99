// SPDX-License-Identifier: MIT
// Reads a capture (LCM's event-log format: bridge/README.md) record by record, trusting nothing in
// it: every length is bounded before anything is allocated, and a record that is not whole or not
// well formed ends the reading with a message that names its byte offset. A capture cut short (a
// power cut) is told apart from one that is damaged.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace iwb {

struct CaptureRecord {
  int64_t eventnum = 0, timestamp = 0;  // timestamp: simulation time, us
  std::string channel;
  std::vector<uint8_t> data;
  uint64_t offset = 0;                  // the record's first byte in the file
};

class CaptureReader {
 public:
  static constexpr int32_t kMaxChannel = 256;       // bytes of a channel name
  static constexpr int32_t kMaxData = 8 << 20;      // bytes of one message

  enum Result { kRecord, kEnd, kCut, kDamaged };

  ~CaptureReader();
  // False with *err when the file cannot be opened.
  bool open(const std::string& path, std::string* err);
  // Reads a capture held in memory (tests, fuzzing); the bytes must outlive the reader.
  bool open_memory(const void* data, size_t n);
  // The next record into *r (kRecord); kEnd at a clean end; kCut when the file ends inside a
  // record; kDamaged when a record is malformed (no sync word, a length out of bounds). For kCut
  // and kDamaged *why says what and where ("byte 1234: ...").
  Result next(CaptureRecord* r, std::string* why);

 private:
  FILE* f_ = nullptr;
  uint64_t offset_ = 0;
};

}  // namespace iwb
