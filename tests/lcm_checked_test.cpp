// SPDX-License-Identifier: MIT
// LCM messages are checked against their layout before lcm-gen's decoders see them (issue 11):
// every type as the generated encoder writes it is accepted, and every cut, bad length and count
// is refused with its byte offset.
#include <catch2/catch.hpp>
#include <cstring>
#include <vector>

#include "iwsim_drive_t.h"
#include "iwsim_frame_t.h"
#include "iwsim_motor_cmd_t.h"
#include "iwsim_pose_t.h"
#include "iwsim_proximity_t.h"
#include "iwsim_register_t.h"
#include "iwsim_registered_t.h"
#include "iwsim_status_t.h"
#include "iwsim_world_report_t.h"
#include "lcm_checked.hpp"
#include "lcm_out.hpp"

using Catch::Matchers::Contains;
using iwb::encode;
using iwb::lcm_check;

namespace {

// Every proper prefix of a good message, and the message with a byte more, are refused.
void cuts_are_refused(const iwb::LcmLayout& l, std::vector<uint8_t> bytes) {
  std::string why;
  REQUIRE(lcm_check(l, bytes.data(), bytes.size(), &why));
  for (size_t n = 0; n < bytes.size(); ++n) {
    INFO(l.type << " cut to " << n << " bytes");
    CHECK_FALSE(lcm_check(l, bytes.data(), n, &why));
  }
  bytes.push_back(0);
  CHECK_FALSE(lcm_check(l, bytes.data(), bytes.size(), &why));
  CHECK_THAT(why, Contains("1 bytes after the message"));
}

void put_be32(std::vector<uint8_t>* b, size_t at, int32_t v) {
  for (int k = 0; k < 4; ++k) (*b)[at + (size_t)k] = (uint8_t)((uint32_t)v >> (24 - 8 * k));
}

}  // namespace

TEST_CASE("lcm_checked: every type the encoder writes passes its layout, and no cut of it does",
          "[lcm][checked]") {
  char xml[] = "<Robot Id=\"1\"/>", mode[] = "virtual", port[] = "pty", reason[] = "";
  uint8_t data[] = {1, 2, 0};
  int8_t kind[] = {0, 1}, status[] = {0, 2};
  int32_t value[] = {1200, 7};
  const iwsim_pose_t pose{1, 2, 3.5, 4, 0.5, 0.1, 0.2, 1, 3};
  const iwsim_motor_cmd_t motors{1, 2, 0.5, -0.5, 1};
  const iwsim_proximity_t prox{1, 2, 2, kind, status, value};
  const iwsim_status_t st{1, 2, mode, 3, 4, 5};
  const iwsim_frame_t frame{1, 2, port, 0, 3, data};
  const iwsim_register_t reg{0, 1, 99, xml};
  const iwsim_registered_t ack{1, 1, 99, 1, reason, 1, 2, 3, 50};
  const iwsim_drive_t drive{1, 1, 99, 4, 0, 0.5, 0.5, 0, 0, 0};
  const iwsim_world_report_t report{1, 1, 4, 1, 2, 3, {10, 11}, 0, 0, 2, kind, status, value};
  cuts_are_refused(iwb::kPoseLayout, encode(pose, iwsim_pose_t_encoded_size, iwsim_pose_t_encode));
  cuts_are_refused(iwb::kMotorCmdLayout,
                   encode(motors, iwsim_motor_cmd_t_encoded_size, iwsim_motor_cmd_t_encode));
  cuts_are_refused(iwb::kProximityLayout,
                   encode(prox, iwsim_proximity_t_encoded_size, iwsim_proximity_t_encode));
  cuts_are_refused(iwb::kStatusLayout, encode(st, iwsim_status_t_encoded_size, iwsim_status_t_encode));
  cuts_are_refused(iwb::kFrameLayout, encode(frame, iwsim_frame_t_encoded_size, iwsim_frame_t_encode));
  cuts_are_refused(iwb::kRegisterLayout,
                   encode(reg, iwsim_register_t_encoded_size, iwsim_register_t_encode));
  cuts_are_refused(iwb::kRegisteredLayout,
                   encode(ack, iwsim_registered_t_encoded_size, iwsim_registered_t_encode));
  cuts_are_refused(iwb::kDriveLayout, encode(drive, iwsim_drive_t_encoded_size, iwsim_drive_t_encode));
  cuts_are_refused(iwb::kWorldReportLayout,
                   encode(report, iwsim_world_report_t_encoded_size, iwsim_world_report_t_encode));
  // A type is not another type, even of the same size.
  std::string why;
  const auto b = encode(pose, iwsim_pose_t_encoded_size, iwsim_pose_t_encode);
  CHECK_FALSE(lcm_check(iwb::kMotorCmdLayout, b.data(), b.size(), &why));
  CHECK_THAT(why, Contains("fingerprint"));
}

TEST_CASE("lcm_checked: a string length or count of -1, or past the bound, is refused where it is",
          "[lcm][checked]") {
  char xml[] = "<Robot Id=\"1\"/>";
  const iwsim_register_t reg{0, 1, 99, xml};
  auto bytes = encode(reg, iwsim_register_t_encoded_size, iwsim_register_t_encode);
  put_be32(&bytes, 28, -1);  // fingerprint 8, utime 8, robot 4, session 8: the string's length
  std::string why;
  CHECK_FALSE(lcm_check(iwb::kRegisterLayout, bytes.data(), bytes.size(), &why));
  CHECK_THAT(why, Contains("register_t: byte 28: string length -1"));
  iwsim_register_t out;
  CHECK_FALSE(iwb::lcm_decode_checked(iwb::kRegisterLayout, bytes.data(), bytes.size(), &out,
                                      iwsim_register_t_decode, &why));

  int8_t kind[] = {0}, status[] = {0};
  int32_t value[] = {5};
  const iwsim_world_report_t report{1, 1, 4, 1, 2, 3, {10, 11}, 0, 0, 1, kind, status, value};
  auto r = encode(report, iwsim_world_report_t_encoded_size, iwsim_world_report_t_encode);
  const size_t count_at = 8 + 8 + 4 + 8 + 3 * 8 + 2 * 4 + 1 + 4;
  for (int32_t bad : {-1, 33, 1 << 30}) {
    put_be32(&r, count_at, bad);
    CHECK_FALSE(lcm_check(iwb::kWorldReportLayout, r.data(), r.size(), &why));
    CHECK_THAT(why, Contains("byte 65: count " + std::to_string(bad)));
  }
}

TEST_CASE("lcm_checked: random corruption of every byte never passes a wrong size or crashes",
          "[lcm][checked]") {
  uint8_t data[40];
  std::memset(data, 7, sizeof data);
  data[39] = 0;
  char port[] = "boards";
  const iwsim_frame_t frame{1, 2, port, 0, 40, data};
  const auto good = encode(frame, iwsim_frame_t_encoded_size, iwsim_frame_t_encode);
  uint64_t state = 12345;
  int accepted = 0;
  for (int k = 0; k < 20000; ++k) {
    auto b = good;
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    b[(state >> 33) % b.size()] ^= (uint8_t)(1u << ((state >> 20) % 8));
    std::string why;
    iwsim_frame_t out;
    if (iwb::lcm_decode_checked(iwb::kFrameLayout, b.data(), b.size(), &out, iwsim_frame_t_decode,
                                &why)) {
      ++accepted;  // a flipped payload byte is still a well-formed message
      CHECK(out.length == 40);
      iwsim_frame_t_decode_cleanup(&out);
    }
  }
  CHECK(accepted > 0);
  CHECK(accepted < 20000);
}
