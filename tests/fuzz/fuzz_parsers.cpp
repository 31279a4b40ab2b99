// SPDX-License-Identifier: MIT
// libFuzzer target: every XML entry point of the library, iwsimd's message parsers, and its
// referee and way-back graph on the labs that load, on arbitrary bytes. Any crash, leak or
// sanitizer report is a bug; errors must come back as statuses with a message.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "iwproto/merge.h"
#include "iwproto/protocol.h"
#include "iwsim/iwsim.h"
#include "messages.hpp"
#include "path_graph.hpp"
#include "referee.hpp"
#include "text_out.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  iws_error err;
  iws_map* map = nullptr;
  if (iws_map_load_lab_buffer(text, size, "fuzz", &map, &err) == IWS_OK) {
    // A map that loads must also build a world and survive a step with a robot in it.
    iws_world_def def = iws_world_def_default();
    iws_world* w = nullptr;
    if (iws_world_create(&def, map, &w, &err) == IWS_OK) {
      iws_robot_def r = iws_robot_def_default();
      r.x = iws_map_width(map) / 2;
      r.y = iws_map_height(map) / 2;
      int id = 0;
      if (iws_world_add_robot(w, &r, &id, &err) == IWS_OK) {
        iws_world_set_motors(w, id, 0.15, 0.1);
        iws_world_step(w);
        // iwsimd's referee on it: a robot enters and is scored (its targets, its LEDs).
        iwsd::Referee referee(map, iws_params_default());
        referee.sync(w);
        referee.score(w, id, iwsd::kVisitingLed, false, 1, 0);
        referee.update_phase(w, id, iwsd::kReturningLed, true);
      }
      iws_world_destroy(w);
    }
    // The way back's graph, on labs small enough to build in a moment (it is O(corners^2)):
    // lengths are >= 0 or +inf, never NaN.
    int corners = 0;
    for (int i = 0; i < iws_map_wall_count(map); ++i) corners += iws_map_wall(map, i, nullptr, nullptr, 0);
    if (corners <= 64) {
      const iwsd::PathGraph graph(map, 0.5);
      const iwsd::Point start{iws_map_width(map) / 3, iws_map_height(map) / 3};
      const iwsd::PathGraph::Field field = graph.field_to(start);
      const double d = graph.distance(field, {iws_map_width(map) * 0.75, iws_map_height(map) * 0.6});
      if (!(d >= 0)) std::abort();
    }
    iws_map_destroy(map);
  } else if (std::strlen(err.message) == 0) {
    std::abort();  // a failure must say why
  }
  iws_grid grid;
  iws_grid_load_buffer(text, size, "fuzz", &grid, &err);
  iws_params params = iws_params_default();
  iws_params_load_buffer(text, size, "fuzz", &params, &err);
  iws_robot_def robot;
  int has_pose = 0;
  if (iws_robot_def_parse(text, size, "fuzz", &robot, &has_pose, &err) == IWS_OK) {
    // A robot that parses must join an empty world (discs, Ciber-Rato's geometry and all) and
    // survive steps beside another.
    iws_error e;
    iws_map* room = iws_map_create("room", 40, 40, &e);
    iws_world_def def = iws_world_def_default();
    iws_world* w = nullptr;
    if (room && iws_world_create(&def, room, &w, &e) == IWS_OK) {
      robot.x = 20, robot.y = 20, robot.id = 1;
      iws_robot_def other = iws_robot_def_default();
      other.x = 22, other.y = 20, other.id = 2;
      other.shape = IWS_BODY_DISC;
      if (iws_world_add_robot(w, &robot, nullptr, &e) == IWS_OK &&
          iws_world_add_robot(w, &other, nullptr, &e) == IWS_OK) {
        iws_world_set_motors(w, 1, 0.15, 0.15);
        for (int k = 0; k < 3; ++k) iws_world_step(w);
      }
      iws_world_destroy(w);
    }
    iws_map_destroy(room);
  }
  // Scenarios (their Map relative to the shipped scenarios' folder), and a fault from the bytes.
  static const char* scenario_dir = std::getenv("IWSIM_FUZZ_SCENARIO_DIR");
  if (scenario_dir && !std::memchr(text, '<', size)) {  // a --fault spec, on the door scenario
    const std::string door = std::string(scenario_dir) + "/door.xml";
    if (iws_scenario* sc = iws_scenario_load(door.c_str(), &err)) {
      const std::string spec(text, strnlen(text, size));
      if (iws_scenario_add_fault(sc, spec.c_str(), "fuzz", &err) == IWS_OK) {
        const iws_fault f = iws_scenario_fault(sc, iws_scenario_fault_count(sc) - 1);
        if (!(f.to > f.from) || f.robot < 1 || f.kind < IWS_FAULT_STUCK || f.kind > IWS_FAULT_BOARD_SILENT)
          __builtin_trap();  // accepted means within its documented ranges
      }
      iws_scenario_destroy(sc);
    }
  }
  if (iws_scenario* sc = iws_scenario_load_buffer(text, size, "fuzz", scenario_dir, &err)) {
    iws_world* w = nullptr;
    if (iws_scenario_create_world(sc, nullptr, &w, &err) == IWS_OK) {
      for (int k = 0; k < 2; ++k) iws_world_step(w);
      iws_world_destroy(w);
    }
    for (int i = 0; i < iws_scenario_fault_count(sc); ++i) (void)iws_scenario_fault(sc, i);
    iws_scenario_destroy(sc);
  }
  // iwsimd's messages: roots, Actions, viewer bodies and removals.
  std::string root, body;
  iwsd::parse_root(text, size, &root);
  iwsd::Actions act;
  iwsd::parse_actions(text, size, &act);
  // The quick reading of plain Actions must agree with the full parse on everything it takes.
  iwsd::Actions quick, full;
  if (iwsd::parse_simple_actions(text, size, &quick)) {
    if (!iwsd::parse_actions_document(text, size, &full)) __builtin_trap();
    const bool same =
        quick.has_motors == full.has_motors && quick.has_pose == full.has_pose &&
        std::memcmp(&quick.left, &full.left, sizeof(double)) == 0 &&
        std::memcmp(&quick.right, &full.right, sizeof(double)) == 0 &&
        std::memcmp(&quick.x, &full.x, sizeof(double)) == 0 && std::memcmp(&quick.y, &full.y, sizeof(double)) == 0 &&
        std::memcmp(&quick.dir, &full.dir, sizeof(double)) == 0 && quick.has_say == full.has_say &&
        quick.say == full.say && quick.leds == full.leds && quick.led_mask == full.led_mask &&
        quick.requests == full.requests;
    if (!same) __builtin_trap();
  }
  iwsd::parse_add_body(text, size, &body);
  iwsd::parse_removal(text, size);
  iwsd::parse_view_detail(text, size);
  iwsd::BodyMove move;
  iwsd::parse_move_body(text, size, &move);
  iwsd::datagram_length(text, size);
  // The server's %g on the bytes read as doubles: it must agree with printf on every one.
  for (size_t at = 0; at + sizeof(double) <= size && at < 256; at += sizeof(double)) {
    double v;
    std::memcpy(&v, data + at, sizeof v);
    char ours[iwsd::kGChars + 1], theirs[64];
    *iwsd::format_g(v, ours) = '\0';
    std::snprintf(theirs, sizeof theirs, "%g", v);
    if (std::strcmp(ours, theirs) != 0) std::abort();
  }
  // The boards' protocol: a stream decoder over the same bytes, whole and split in two.
  iwp_decoder dec;
  iwp_decoder_init(&dec);
  iwp_decoder_feed(&dec, data, size, nullptr, nullptr);
  iwp_decoder_feed(&dec, data, size / 2, nullptr, nullptr);
  iwp_decoder_feed(&dec, data + size / 2, size - size / 2, nullptr, nullptr);
  iwp_msg msg;
  iwp_decode_frame(data, size, &msg);
  return 0;
}
