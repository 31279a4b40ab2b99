// SPDX-License-Identifier: MIT
// The Ciber-Rato / Intellwheels XML messages of iwsimd (see ../../shared/CIBERRATO-PROTOCOL.md):
// what agents send (parsed) and what the server sends (formatted, Ciber-Rato's layout: tabs,
// newlines and %g numbers, so existing agents and viewers read them unmodified).
#pragma once
#include <string>
#include <vector>

#include "iwsim/iwsim.h"
#include "referee.hpp"
#include "text_out.hpp"

namespace iwsd {

// What one Actions datagram carries; absent fields are not set.
struct Actions {
  bool has_motors = false;
  double left = 0, right = 0;   // power, clamped to +-0.15 by the world
  bool has_pose = false;        // a Real robot's pose: m, m, deg
  double x = 0, y = 0, dir = 0;
  bool has_say = false;
  std::string say;              // at most 100 bytes (longer is ignored, as Ciber-Rato does)
  int leds = -1;                // bits: 1 end, 2 returning, 4 visiting; -1 absent
  int led_mask = 0;             // which LEDs were named
  std::vector<std::string> requests;  // SensorRequests with "Yes"
};

// The datagram's length without its trailing NULs.
size_t datagram_length(const char* data, size_t n);
// Parses an agent's datagram. The root names the kind: "Actions", "Robot", "View", "Start",
// "Stop", "LabReq", "GridReq", ... (returned in *root); false for malformed XML.
bool parse_root(const char* data, size_t n, std::string* root);
// An agent's <Actions>: false when it is malformed (not XML, not Actions, a motor or pose value
// that is not a finite number, a pose beyond IWS_MAX_COORD).
bool parse_actions(const char* data, size_t n, Actions* out);
// The two ways parse_actions reads: the plain form nearly every agent sends (<Actions
// Name="value" .../> with short plain values, no children), read without building a document
// (false: not of that form, *out untouched); and the full XML parse for everything else. Both give
// the same Actions for whatever the first accepts (the fuzz target checks it).
bool parse_simple_actions(const char* data, size_t n, Actions* out);
bool parse_actions_document(const char* data, size_t n, Actions* out);
// A viewer's <AddBody><Robot .../></AddBody>: the <Robot> (a registration with its pose) as text.
bool parse_add_body(const char* data, size_t n, std::string* robot_xml);
// A viewer's <Robot Id="n" Removed="Yes"/>: the id, or 0.
int parse_removal(const char* data, size_t n);
// A viewer's <MoveBody Id="N" X Y DIR/> (m, m, degrees): false unless every value is there and a
// finite number and the Id is positive.
struct BodyMove {
  int id = 0;
  double x = 0, y = 0, dir = 0;
};
bool parse_move_body(const char* data, size_t n, BodyMove* out);
// A <View Detail="Sensors"/> registration: the viewer wants the detailed status.
bool parse_view_detail(const char* data, size_t n);

// beacons: the lab's (NBeacons: libRobSock sizes its beacon arrays from it). robot: the Id the
// registration got (an attribute of <Reply>: Ciber-Rato clients ignore it), 0 for a viewer.
std::string reply_ok(const iws_params& p, int beacons, const std::string& lab, const std::string& grid,
                     int robot);
std::string reply_refused(const std::string& why);
std::string body_refused(const std::string& why);  // to a viewer whose <AddBody> failed

struct MeasureInput {
  int time;                       // cycle number
  const iws_robot_state* s;       // a Ciber-Rato robot's from ciber_view (its Collision as Ciber-Rato's)
  const iws_robot_def* d;
  bool ciber;                     // a Ciber-Rato robot: IR values as it prints them
  bool running;                   // the Start/Stop buttons
  int leds;
  std::vector<std::pair<int, std::string>> heard;  // (from, text)
  // Ciber-Rato's latencies: each sensor class's reading from `latency` cycles ago (null: there is
  // none yet, and the class's default goes out: IR 0, Compass 0, Ground -1, Collision No, beacons
  // NotVisible). Null pointers here mean "use s".
  const iws_robot_state *obstacle = nullptr, *beacon = nullptr, *ground = nullptr,
                        *compass = nullptr, *collision = nullptr;
  bool delayed = false;  // false: every class reads s, no latency
  // Requestable classes (the parameters' *Requestable) go out only when requested in the Actions
  // this Measures answers: names as SensorRequests spell them (IRSensor0, Compass, Beacon1, ...).
  const iws_params* params = nullptr;
  const std::vector<std::string>* requested = nullptr;
  const Standing* standing = nullptr;  // the referee's, for the Score sensor
};
// Writes the Measures into *out (cleared first; its buffer is kept for the next one).
void measures(const MeasureInput& m, TextOut* out);
std::string measures(const MeasureInput& m);

// A viewer's <Robot> status: the seed's Fig 6.3 fields and Ciber-Rato's (score, times, state).
// (For a Ciber-Rato robot, pass ciber_view's state: its Collision as Ciber-Rato flags it.)
std::string robot_status(const iws_robot_state& s, const iws_robot_def& d, int time,
                         const Standing& standing);
// `detail`: iwsim's additions for a viewer that registered with <View Detail="Sensors"/>: after
// the Position, <Motion V Omega Path Shape/>, <Motors InLeft InRight Left Right/> (powers) and an
// <IRSensor Id X Y Angle Cone MaxRange Value Distance Status/> per proximity sensor (robot frame,
// m and degrees; Distance -1: nothing in range). Viewers that do not know them skip them.
void robot_status(const iws_robot_state& s, const iws_robot_def& d, int time, const Standing& standing,
                  TextOut* out, bool detail = false);  // appended
// The lab for a viewer's LabReq; compact: without indentation and line breaks (for a lab whose
// indented form does not fit in one datagram).
std::string lab_xml(const iws_map* map, bool compact = false);
std::string lab_refused(const std::string& why);  // to a viewer whose LabReq cannot be answered
std::string grid_xml(const iws_grid& g);

}  // namespace iwsd
