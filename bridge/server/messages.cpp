// SPDX-License-Identifier: MIT
#include "messages.hpp"

#include <pugixml.hpp>

#include "text_out.hpp"
#include "iwxml/xml_doc.hpp"

#include <climits>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <charconv>
#include <cstring>
#include <sstream>
#include <vector>

namespace iwsd {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

// A document from a datagram, through the project's XML reader (no DOCTYPE, size limit, numbers
// consumed whole). A trailing NUL is allowed (Ciber-Rato's C clients send one).
bool load(iws::XmlDoc* doc, const char* data, size_t n) {
  n = datagram_length(data, n);
  if (std::memchr(data, '\0', n)) return false;
  iws_error err;
  return doc->load_buffer(data, n, "datagram", &err);
}

bool number(const iws::XmlDoc& doc, pugi::xml_node node, const char* name, double* out) {
  iws_error err;
  return node.attribute(name) && doc.number(node, name, true, out, &err);
}

// printf's %g (text_out.hpp).
std::string g(double v) {
  char buf[kGChars];
  return std::string(buf, format_g(v, buf));
}

}  // namespace

size_t datagram_length(const char* data, size_t n) {
  while (n > 0 && data[n - 1] == '\0') --n;
  return n;
}

bool parse_root(const char* data, size_t n, std::string* root) {
  iws::XmlDoc doc;
  if (!load(&doc, data, n)) return false;
  *root = doc.root().name();
  return true;
}

bool parse_simple_actions(const char* data, size_t n, Actions* out) {
  n = datagram_length(data, n);
  static const char kOpen[] = "<Actions";
  const size_t open = sizeof kOpen - 1;
  if (n < open + 2 || std::memcmp(data, kOpen, open) != 0) return false;
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  auto name_char = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  };
  constexpr int kMaxAttributes = 16;
  constexpr size_t kMaxValue = 64;
  struct Attribute { const char* name; size_t name_len; char value[kMaxValue + 1]; };
  Attribute attrs[kMaxAttributes];
  int count = 0;
  size_t i = open;
  for (;;) {
    const size_t before = i;
    while (i < n && space(data[i])) ++i;
    if (i + 1 < n && data[i] == '/' && data[i + 1] == '>') {
      for (i += 2; i < n; ++i)
        if (!space(data[i])) return false;  // anything after the element: the full parse decides
      break;
    }
    if (i == before || count == kMaxAttributes || i >= n || !name_char(data[i]) ||
        (data[i] >= '0' && data[i] <= '9'))
      return false;
    Attribute& a = attrs[count++];
    a.name = data + i;
    while (i < n && name_char(data[i])) ++i;
    a.name_len = (size_t)(data + i - a.name);
    if (i + 1 >= n || data[i] != '=' || data[i + 1] != '"') return false;
    i += 2;
    size_t len = 0;
    for (; i < n && data[i] != '"'; ++i) {
      const unsigned char c = (unsigned char)data[i];
      // No entity, markup or character that XML rewrites in attribute values (tabs, line ends).
      if (c < 0x20 || c == '<' || c == '&' || len == kMaxValue) return false;
      a.value[len++] = (char)c;
    }
    if (i >= n) return false;
    a.value[len] = '\0';
    ++i;  // the closing quote
    for (int k = 0; k + 1 < count; ++k)
      if (attrs[k].name_len == a.name_len && std::memcmp(attrs[k].name, a.name, a.name_len) == 0)
        return false;  // twice: refused by the full parse
  }
  auto find = [&](const char* name) -> const char* {
    const size_t len = std::strlen(name);
    for (int k = 0; k < count; ++k)
      if (attrs[k].name_len == len && std::memcmp(attrs[k].name, name, len) == 0) return attrs[k].value;
    return nullptr;
  };
  // The same meaning as the full parse below; a value that is not a number is left to it.
  double v[5];
  bool has[5];
  const char* names[5] = {"LeftMotor", "RightMotor", "X", "Y", "DIR"};
  for (int k = 0; k < 5; ++k) {
    const char* text = find(names[k]);
    has[k] = text != nullptr;
    if (has[k] && !iws::parse_number(text, &v[k])) return false;
  }
  if (has[2] && has[3] && has[4] && !(std::fabs(v[2]) <= IWS_MAX_COORD && std::fabs(v[3]) <= IWS_MAX_COORD))
    return false;
  Actions act;
  if (has[0] && has[1]) act.has_motors = true, act.left = v[0], act.right = v[1];
  if (has[2] && has[3] && has[4]) act.has_pose = true, act.x = v[2], act.y = v[3], act.dir = v[4];
  const char* leds[3] = {"EndLed", "ReturningLed", "VisitingLed"};
  for (int k = 0; k < 3; ++k)
    if (const char* led = find(leds[k])) {
      if (act.leds < 0) act.leds = 0;
      act.led_mask |= 1 << k;
      if (!std::strcmp(led, "On")) act.leds |= 1 << k;  // any other value: off
    }
  *out = std::move(act);
  return true;
}

bool parse_actions(const char* data, size_t n, Actions* out) {
  return parse_simple_actions(data, n, out) || parse_actions_document(data, n, out);
}

bool parse_actions_document(const char* data, size_t n, Actions* out) {
  iws::XmlDoc doc;
  if (!load(&doc, data, n)) return false;
  pugi::xml_node a = doc.root();
  if (std::strcmp(a.name(), "Actions") != 0) return false;
  // A motor or pose value that is there but not a finite number (NaN, inf, text) makes the whole
  // Actions malformed: counted as such, not as an action quietly ignored.
  double scratch;
  for (const char* name : {"LeftMotor", "RightMotor", "X", "Y", "DIR"})
    if (a.attribute(name) && !number(doc, a, name, &scratch)) return false;
  double l, r;
  if (number(doc, a, "LeftMotor", &l) && number(doc, a, "RightMotor", &r))
    out->has_motors = true, out->left = l, out->right = r;
  double x, y, dir;
  if (number(doc, a, "X", &x) && number(doc, a, "Y", &y) && number(doc, a, "DIR", &dir)) {
    if (!(std::fabs(x) <= IWS_MAX_COORD && std::fabs(y) <= IWS_MAX_COORD)) return false;
    out->has_pose = true, out->x = x, out->y = y, out->dir = dir;
  }
  const char* leds[3] = {"EndLed", "ReturningLed", "VisitingLed"};
  for (int k = 0; k < 3; ++k)
    if (pugi::xml_attribute led = a.attribute(leds[k])) {
      if (out->leds < 0) out->leds = 0;
      out->led_mask |= 1 << k;
      if (!std::strcmp(led.value(), "On")) out->leds |= 1 << k;  // any other value: off
    }
  if (pugi::xml_node say = a.child("Say")) {
    const std::string text = say.child_value();
    if (text.size() <= IWS_MESSAGE_MAX_SEND && !text.empty()) out->has_say = true, out->say = text;
  }
  if (pugi::xml_node req = a.child("SensorRequests"))
    for (pugi::xml_attribute at = req.first_attribute(); at; at = at.next_attribute())
      if (!std::strcmp(at.value(), "Yes")) out->requests.push_back(at.name());
  return true;
}

bool parse_add_body(const char* data, size_t n, std::string* robot_xml) {
  iws::XmlDoc doc;
  if (!load(&doc, data, n)) return false;
  pugi::xml_node r = doc.root();
  if (std::strcmp(r.name(), "AddBody") != 0 || !r.child("Robot")) return false;
  std::ostringstream s;
  r.child("Robot").print(s, "", pugi::format_raw);
  *robot_xml = s.str();
  return true;
}

bool parse_move_body(const char* data, size_t n, BodyMove* out) {
  iws::XmlDoc doc;
  if (!load(&doc, data, n)) return false;
  pugi::xml_node r = doc.root();
  if (std::strcmp(r.name(), "MoveBody") != 0) return false;
  double id = 0;
  if (!number(doc, r, "Id", &id) || !number(doc, r, "X", &out->x) || !number(doc, r, "Y", &out->y) ||
      !number(doc, r, "DIR", &out->dir))
    return false;
  if (!(id >= 1 && id <= 2147483647.0) || id != (double)(int)id) return false;
  out->id = (int)id;
  return true;
}

bool parse_view_detail(const char* data, size_t n) {
  iws::XmlDoc doc;
  if (!load(&doc, data, n)) return false;
  pugi::xml_node r = doc.root();
  return std::strcmp(r.name(), "View") == 0 && std::strcmp(r.attribute("Detail").value(), "Sensors") == 0;
}

int parse_removal(const char* data, size_t n) {
  iws::XmlDoc doc;
  if (!load(&doc, data, n)) return 0;
  pugi::xml_node r = doc.root();
  if (std::strcmp(r.name(), "Robot") != 0 || std::strcmp(r.attribute("Removed").value(), "Yes") != 0)
    return 0;
  return r.attribute("Id").as_int(0);
}

std::string reply_ok(const iws_params& p, int beacons, const std::string& lab, const std::string& grid,
                     int robot) {
  char buf[1024];
  auto onoff = [](int v) { return v ? "On" : "Off"; };
  char id[24] = "";
  if (robot > 0) std::snprintf(id, sizeof id, " Id=\"%d\"", robot);
  // Ciber-Rato's attributes in its order. ShowActions is its GUI's echo of each Actions, which
  // iwsimd has not: always False.
  std::snprintf(buf, sizeof buf,
                "<Reply Status=\"Ok\"%s>\n\t<Parameters SimTime=\"%d\" CycleTime=\"%d\" "
                "CompassNoise=\"%g\" BeaconNoise=\"%g\" ObstacleNoise=\"%g\" MotorsNoise=\"%g\" "
                "KeyTime=\"%d\" GPS=\"%s\" GPSLinNoise=\"%g\" GPSDirNoise=\"%g\" BeaconSensor=\"%s\" "
                "CompassSensor=\"%s\" ScoreSensor=\"%s\" ShowActions=\"False\" NBeacons=\"%d\" "
                "NRequestsPerCycle=\"%d\" ObstacleRequestable=\"%s\" BeaconRequestable=\"%s\" "
                "GroundRequestable=\"%s\" CompassRequestable=\"%s\" CollisionRequestable=\"%s\" "
                "ObstacleLatency=\"%d\" BeaconLatency=\"%d\" GroundLatency=\"%d\" "
                "CompassLatency=\"%d\" CollisionLatency=\"%d\" BeaconAperture=\"%f\" "
                "ReturnTimePenalty=\"%d\" ArrivalTimePenalty=\"%d\" CollisionWallPenalty=\"%d\" "
                "CollisionRobotPenalty=\"%d\" TargetReward=\"%d\" HomeReward=\"%d\"",
                id, p.sim_time, p.cycle_time_ms, p.compass_noise, p.beacon_noise, p.obstacle_noise,
                p.motors_noise, p.key_time, onoff(p.gps), p.gps_lin_noise, p.gps_dir_noise,
                onoff(p.beacon_sensor), onoff(p.compass_sensor), onoff(p.score_sensor), beacons,
                p.n_requests_per_cycle, onoff(p.obstacle_requestable), onoff(p.beacon_requestable),
                onoff(p.ground_requestable), onoff(p.compass_requestable),
                onoff(p.collision_requestable), p.obstacle_latency, p.beacon_latency,
                p.ground_latency, p.compass_latency, p.collision_latency, p.beacon_aperture,
                p.return_time_penalty, p.arrival_time_penalty, p.collision_wall_penalty,
                p.collision_robot_penalty, p.target_reward, p.home_reward);
  std::string s = buf;
  // Paths only while the Reply stays under 1024 bytes (pClient reads it with recvfrom(1024)).
  std::string paths;
  if (!lab.empty()) paths += " Lab=\"" + lab + "\"";
  if (!grid.empty()) paths += " Grid=\"" + grid + "\"";
  if (s.size() + paths.size() + 20 < 1024) s += paths;
  s += "\n/>\n</Reply>\n";
  return s;
}

// Any text (a name an agent chose) as an attribute value, escaped so the document stays well
// formed and reads back as the same text (tabs and line ends as character references, which a
// reader's attribute normalisation keeps); characters XML cannot carry become '?'.
static void put_escaped(TextOut& o, const char* s, size_t n) {
  size_t plain = 0;  // the start of the run of characters that go out as they are
  for (size_t i = 0; i < n; ++i) {
    const char c = s[i];
    const char* with = nullptr;
    switch (c) {
      case '"': with = "&quot;"; break;
      case '<': with = "&lt;"; break;
      case '>': with = "&gt;"; break;
      case '&': with = "&amp;"; break;
      case '\'': with = "&apos;"; break;
      case '\t': with = "&#9;"; break;
      case '\n': with = "&#10;"; break;
      case '\r': with = "&#13;"; break;
      default: with = (unsigned char)c < 0x20 ? "?" : nullptr;
    }
    if (!with) continue;
    o.put(s + plain, i - plain).put(with);
    plain = i + 1;
  }
  o.put(s + plain, n - plain);
}

static std::string escaped(const std::string& s) {
  TextOut o;
  put_escaped(o, s.data(), s.size());
  return o.str();
}

// Text inside CDATA: a "]]>" in it (a hostile Say) would end the section and let the rest be
// read as markup, so it is split across two sections; characters XML cannot carry become '?'.
static std::string cdata_text(const std::string& s) {
  std::string w;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == ']' && s.compare(i, 3, "]]>") == 0) {
      w += "]]]]><![CDATA[>";
      i += 2;
    } else {
      w += (unsigned char)c < 0x20 && c != '\t' && c != '\n' && c != '\r' ? '?' : c;
    }
  }
  return w;
}

// A reason as an attribute value: no quotes or markup.
static std::string attribute_text(const std::string& s) {
  std::string w;
  for (char c : s) w += c == '"' ? '\'' : (c == '<' || c == '>' || c == '&' ? ' ' : c);
  return w;
}

std::string reply_refused(const std::string& why) {
  return "<Reply Status=\"Refused\" Reason=\"" + attribute_text(why) + "\"></Reply>\n";
}

std::string body_refused(const std::string& why) {
  return "<BodyRefused Reason=\"" + attribute_text(why) + "\"/>\n";
}

void measures(const MeasureInput& m, TextOut* out) {
  const iws_robot_state& s = *m.s;
  TextOut& o = *out;
  o.clear();
  // Which reading each class shows (its latency), and whether a part goes out (its requests).
  auto source = [&](const iws_robot_state* delayed) { return m.delayed ? delayed : &s; };
  // A requestable class's name (as SensorRequests spells it: a prefix and, for IR sensors and
  // beacons, a number) is only made when the class is requestable.
  constexpr int kUnnumbered = INT_MIN;
  auto sent = [&](int requestable, const char* name, int number) {
    if (!m.params || !requestable) return true;
    if (!m.requested) return false;
    const std::string full = number == kUnnumbered ? std::string(name) : name + std::to_string(number);
    return std::find(m.requested->begin(), m.requested->end(), full) != m.requested->end();
  };
  const iws_params* p = m.params;
  o.put("<Measures Time=\"").put_int(m.time).put("\">\n\t<Sensors");
  if (sent(p ? p->collision_requestable : 0, "Collision", kUnnumbered)) {
    const iws_robot_state* c = source(m.collision);
    o.put(c && c->collision ? " Collision=\"Yes\"" : " Collision=\"No\"");
  }
  // A Ciber-Rato robot carries the sensors the parameters switch on (CompassSensor, BeaconSensor,
  // GPS, ScoreSensor); an Intellwheels one carries them all.
  const bool ciber_params = m.ciber && p;
  if ((!ciber_params || p->compass_sensor) && sent(p ? p->compass_requestable : 0, "Compass", kUnnumbered)) {
    const iws_robot_state* c = source(m.compass);
    o.put(" Compass=\"").put_g(c ? std::round(c->compass * kDeg) : 0.0).put("\"");
  }
  if (sent(p ? p->ground_requestable : 0, "Ground", kUnnumbered)) {
    const iws_robot_state* c = source(m.ground);
    o.put(" Ground=\"").put_int(c ? c->ground : -1).put("\"");
  }
  o.put(">\n");
  const iws_robot_state* ir = source(m.obstacle);
  for (int k = 0; k < s.proximity_count; ++k) {
    if (!sent(p ? p->obstacle_requestable : 0, "IRSensor", s.proximity[k].id)) continue;
    if (!ir) {  // no reading old enough yet
      o.put("\t\t<IRSensor Id=\"").put_int(s.proximity[k].id).put("\" Value=\"0\"/>\n");
      continue;
    }
    const iws_proximity_reading& r = ir->proximity[k];
    o.put("\t\t<IRSensor Id=\"").put_int(r.id).put("\" Value=\"").put_g(r.value).put("\"");
    // Status only when the reading is not a plain one (Ciber-Rato clients ignore the attribute).
    static const char* const kStatus[] = {"", "NoEcho", "TooClose", "Dropout"};
    if (r.status > IWS_PROX_OK && r.status <= IWS_PROX_DROPOUT)
      o.put(" Status=\"").put(kStatus[r.status]).put("\"");
    o.put("/>\n");
  }
  const iws_robot_state* bs = source(m.beacon);
  for (int b = 0; b < (!ciber_params || p->beacon_sensor ? s.beacon_count : 0); ++b) {
    if (!sent(p ? p->beacon_requestable : 0, "Beacon", b)) continue;
    o.put("\t\t<BeaconSensor Id=\"").put_int(b).put("\" Value=\"");
    if (bs && bs->beacon_visible[b]) o.put_g(std::round(bs->beacon_angle[b] * kDeg));
    else o.put("NotVisible");
    o.put("\"/>\n");
  }
  if (!m.ciber) {  // Intellwheels extensions: encoders, GPS with heading
    o.put("\t\t<Encoders Left=\"").put_int(s.encoder_ticks[0]);
    o.put("\" Right=\"").put_int(s.encoder_ticks[1]).put("\"/>\n");
    o.put("\t\t<GPS X=\"").put_g(s.gps_x).put("\" Y=\"").put_g(s.gps_y);
    o.put("\" Dir=\"").put_g(s.gps_dir * kDeg).put("\" />\n");
  } else if (ciber_params && p->gps) {  // Ciber-Rato's: position only, to 0.1 (no offset added)
    o.put("\t\t<GPS X=\"").put_g(std::round(s.gps_x * 10) / 10);
    o.put("\" Y=\"").put_g(std::round(s.gps_y * 10) / 10).put("\" />\n");
  }
  if (ciber_params && p->score_sensor && m.standing) {
    const Standing& st = *m.standing;
    o.put("\t\t<Score Score=\"").put_int(st.score).put("\" ArrivalTime=\"").put_int(st.arrival_time);
    o.put("\" ReturningTime=\"").put_int(st.returning_time).put("\" Collisions=\"").put_int(st.collisions);
    o.put("\" Collision=\"").put(s.collision ? "True" : "False");
    o.put("\" VisitedMask=\"").put(st.visited).put("\" />\n");
  }
  for (const auto& h : m.heard)
    o.put("\t\t<Message From=\"").put_int(h.first).put("\"><![CDATA[").put(cdata_text(h.second)).put("]]></Message>\n");
  o.put("\t</Sensors>\n\t<Leds EndLed=\"").put((m.leds & 1) ? "On" : "Off");
  o.put("\" ReturningLed=\"").put((m.leds & 2) ? "On" : "Off");
  o.put("\" VisitingLed=\"").put((m.leds & 4) ? "On" : "Off");
  o.put("\"/>\n\t<Buttons Start=\"").put(m.running ? "On" : "Off");
  o.put("\" Stop=\"").put(m.running ? "Off" : "On").put("\"/>\n</Measures>\n");
}

std::string measures(const MeasureInput& m) {
  TextOut out;
  measures(m, &out);
  return out.str();
}

void robot_status(const iws_robot_state& s, const iws_robot_def& d, int time, const Standing& st,
                  TextOut* out, bool detail) {
  TextOut& o = *out;
  const char* type = d.type == IWS_ROBOT_REAL ? "Real" : (d.type == IWS_ROBOT_DOOR ? "Door" : "Simulated");
  o.put("<Robot Name=\"");
  put_escaped(o, d.name, strnlen(d.name, sizeof d.name));
  o.put("\" Id=\"").put_int(s.id);
  o.put("\" Height=\"").put_g(d.height).put("\" Width=\"").put_g(d.width);
  o.put("\" CenterOfMovement=\"").put_g(d.com).put("\" Type=\"").put(type);
  o.put("\" Time=\"").put_int(time).put("\" Score=\"").put_int(st.score);
  o.put("\" ArrivalTime=\"").put_int(st.arrival_time).put("\" ReturningTime=\"").put_int(st.returning_time);
  o.put("\" VisitedMask=\"").put(st.visited).put("\" Collisions=\"").put_int(st.collisions);
  o.put("\" Collision=\"").put(s.collision ? "True" : "False").put("\" State=\"").put(phase_name(st.phase));
  o.put("\">\n\t<Position X=\"").put_g(s.x).put("\" Y=\"").put_g(s.y).put("\" Dir=\"").put_g(s.dir * kDeg);
  o.put("\"/>\n");
  if (detail) {
    // iwsim's detailed status (a viewer registered with Detail="Sensors"): speed, motors, the
    // shape and every proximity sensor's mounting and reading.
    o.put("\t<Motion V=\"").put_g(s.v).put("\" Omega=\"").put_g(s.omega).put("\" Path=\"").put_g(s.path_length);
    o.put("\" Shape=\"").put(d.shape == IWS_BODY_DISC ? "Disc" : "Rectangle").put("\"/>\n");
    o.put("\t<Motors InLeft=\"").put_g(s.motor_in[0]).put("\" InRight=\"").put_g(s.motor_in[1]);
    o.put("\" Left=\"").put_g(s.motor_out[0]).put("\" Right=\"").put_g(s.motor_out[1]).put("\"/>\n");
    for (int k = 0; k < s.proximity_count && k < d.sensor_count; ++k) {
      const iws_proximity_def& p = d.sensors[k];
      const iws_proximity_reading& r = s.proximity[k];
      o.put("\t<IRSensor Id=\"").put_int(p.id).put("\" X=\"").put_g(p.x).put("\" Y=\"").put_g(p.y);
      o.put("\" Angle=\"").put_g(p.angle * kDeg).put("\" Cone=\"").put_g(p.cone * kDeg);
      o.put("\" MaxRange=\"").put_g(p.model.max_range).put("\" Value=\"").put_g(r.value);
      o.put("\" Distance=\"").put_g(r.distance).put("\" Status=\"").put_int((int)r.status).put("\"/>\n");
    }
  }
  o.put("</Robot>\n");
}

std::string robot_status(const iws_robot_state& s, const iws_robot_def& d, int time,
                         const Standing& st) {
  TextOut out;
  robot_status(s, d, time, st, &out);
  return out.str();
}

std::string lab_xml(const iws_map* map, bool compact) {
  const char* t1 = compact ? "" : "\t";
  const char* t2 = compact ? "" : "\t\t";
  const char* nl = compact ? "" : "\n";
  std::string out = "<Lab Name=\"" + escaped(iws_map_name(map)) + "\" Height=\"" +
                    g(iws_map_height(map)) + "\" Width=\"" + g(iws_map_width(map)) + "\">" + nl;
  for (int i = 0; i < iws_map_beacon_count(map); ++i) {
    const iws_beacon b = iws_map_beacon(map, i);
    out += t1 + std::string("<Beacon X=\"") + g(b.x) + "\" Y=\"" + g(b.y) + "\" Height=\"" + g(b.height) + "\"/>" + nl;
  }
  for (int i = 0; i < iws_map_target_count(map); ++i) {
    const iws_target t = iws_map_target(map, i);
    out += t1 + std::string("<Target X=\"") + g(t.x) + "\" Y=\"" + g(t.y) + "\" Radius=\"" + g(t.radius) + "\"/>" + nl;
  }
  std::vector<iws_vec2> pts;
  for (int i = 0; i < iws_map_wall_count(map); ++i) {
    double h = 0;
    const int n = iws_map_wall(map, i, &h, nullptr, 0);
    pts.resize((size_t)n);
    iws_map_wall(map, i, &h, pts.data(), n);
    // Counter-clockwise, as Ciber-Rato sends a wall it read clockwise: the corners reversed.
    double area2 = 0;
    for (int k = 0; k < n; ++k) {
      const iws_vec2& a = pts[(size_t)k];
      const iws_vec2& b = pts[(size_t)((k + 1) % n)];
      area2 += a.x * b.y - b.x * a.y;
    }
    if (area2 < 0) std::reverse(pts.begin(), pts.end());
    out += t1 + std::string("<Wall Height=\"") + g(h) + "\">" + nl;
    for (const iws_vec2& p : pts) out += t2 + std::string("<Corner X=\"") + g(p.x) + "\" Y=\"" + g(p.y) + "\"/>" + nl;
    out += t1 + std::string("</Wall>") + nl;
  }
  return out + "</Lab>\n";
}

std::string lab_refused(const std::string& why) {
  return "<LabRefused Reason=\"" + attribute_text(why) + "\"/>\n";
}

std::string grid_xml(const iws_grid& gr) {
  std::string out = "<Grid>\n";
  for (int i = 0; i < gr.count; ++i)
    out += "\t<Position X=\"" + g(gr.positions[i].x) + "\" Y=\"" + g(gr.positions[i].y) + "\" Dir=\"" +
           g(gr.positions[i].dir * kDeg) + "\"/>\n";
  return out + "</Grid>\n";
}

}  // namespace iwsd
