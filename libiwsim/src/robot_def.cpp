// SPDX-License-Identifier: MIT
// Robot definitions: defaults (seed Tables 4.3, 4.5), the prototype chair (Fig 5.12), checks, and
// the seed-style <Robot> registration parser.
#include <cmath>
#include <cstring>

#include "enum_value.hpp"
#include "error.hpp"
#include "iwsim/robot.h"
#include "robot_xml.hpp"
#include "iwxml/xml_doc.hpp"

using iws::deg2rad;
using iws::fail;
using iws::kPi;

extern "C" {

iws_proximity_def iws_proximity_def_preset(int id, double x, double y, double angle,
                                           iws_sensor_preset preset) {
  iws_proximity_def s;
  std::memset(&s, 0, sizeof s);
  s.id = id;
  s.x = x;
  s.y = y;
  s.angle = angle;
  s.cone = iws_sensor_preset_cone(preset);
  s.model = iws_proximity_model_preset(preset);
  return s;
}

iws_robot_def iws_robot_def_default(void) {
  iws_robot_def d;
  std::memset(&d, 0, sizeof d);
  d.type = IWS_ROBOT_SIMULATED;
  d.width = 1.0;
  d.height = 1.0;
  d.com = 0.5;
  d.max_speed = 0.5;
  d.acceleration_curve = 0.5;
  d.encoder.wheel_radius = 0.17;
  d.encoder.ticks_per_rev = 1024;
  d.encoder.slip_sd = 0.0;
  d.nav.sensors = IWS_SENSE_ALL;
  d.nav.compass_noise = deg2rad(2.0);
  d.nav.gps_noise = 0.5;
  d.nav.gps_dir_noise = deg2rad(5.0);
  d.nav.beacon_noise = deg2rad(2.0);
  d.nav.beacon_aperture = kPi;
  d.nav.motor_noise = 0.0;
  return d;
}

void iws_robot_def_default_sensors(iws_robot_def* d) {
  if (!d) return;
  const double w = d->width, h = d->height, com = d->com, c = deg2rad(60.0);
  const double pos[4][3] = {{w * com, 0.0, 0.0},
                            {0.0, 0.5 * h, deg2rad(90.0)},
                            {0.0, -0.5 * h, deg2rad(-90.0)},
                            {-w * (1.0 - com), 0.0, kPi}};
  d->sensor_count = 4;
  for (int i = 0; i < 4; ++i) {
    d->sensors[i] = iws_proximity_def_preset(i, pos[i][0], pos[i][1], pos[i][2],
                                             IWS_PRESET_CIBERRATO_IR);
    d->sensors[i].cone = c;
  }
}

iws_robot_def iws_robot_def_prototype(iws_sensor_preset preset) {
  iws_robot_def d = iws_robot_def_default();
  std::strcpy(d.name, "WheelChair1");
  d.height = 0.66;
  d.width = 1.04;
  d.com = 0.81;
  d.max_speed = 0.5;
  d.acceleration_curve = 0.2;
  const double s[8][3] = {{0.72, 0.24, 0},    {0.72, -0.24, 0},  {0.54, 0.24, 90},
                          {0.54, -0.24, -90}, {0.05, 0.28, 90},  {0.05, -0.28, -90},
                          {-0.03, 0.28, 180}, {-0.03, -0.28, 180}};
  d.sensor_count = 8;
  for (int i = 0; i < 8; ++i) {
    d.sensors[i] = iws_proximity_def_preset(i, s[i][0], s[i][1], deg2rad(s[i][2]), preset);
    d.sensors[i].cone = deg2rad(60.0);
  }
  return d;
}

iws_status iws_robot_def_check(const iws_robot_def* d, iws_error* err) {
  if (!d) return fail(err, IWS_ERR_ARGUMENT, "robot definition is NULL");
  if (std::memchr(d->name, '\0', sizeof d->name) == nullptr)
    return fail(err, IWS_ERR_VALUE, "Name is longer than %d characters", IWS_MAX_NAME);
  if (d->id < 0 || d->id > IWS_MAX_ROBOTS)
    return fail(err, IWS_ERR_VALUE, "Id %d is outside [0, %d]", d->id, IWS_MAX_ROBOTS);
  const int type = iws::enum_value(d->type);
  if (type != IWS_ROBOT_SIMULATED && type != IWS_ROBOT_REAL && type != IWS_ROBOT_DOOR)
    return fail(err, IWS_ERR_VALUE, "Type %d is none of Simulated, Real, Door", type);
  if (!(d->width > 0 && d->width <= IWS_MAX_BODY_SIZE))
    return fail(err, IWS_ERR_VALUE, "Width %g is outside ]0, %g] m", d->width, IWS_MAX_BODY_SIZE);
  if (!(d->height > 0 && d->height <= IWS_MAX_BODY_SIZE))
    return fail(err, IWS_ERR_VALUE, "Height %g is outside ]0, %g] m", d->height, IWS_MAX_BODY_SIZE);
  if (!(d->com > 0 && d->com < 1))
    return fail(err, IWS_ERR_VALUE, "COM %g is outside ]0, 1[", d->com);
  const int shape = iws::enum_value(d->shape);
  if (shape != IWS_BODY_RECTANGLE && shape != IWS_BODY_DISC)
    return fail(err, IWS_ERR_VALUE, "body shape %d is neither a rectangle nor a disc", shape);
  if (!(std::fabs(d->x) <= IWS_MAX_COORD && std::fabs(d->y) <= IWS_MAX_COORD) ||
      !std::isfinite(d->dir))
    return fail(err, IWS_ERR_VALUE, "start pose (%g, %g, %g) is not finite or beyond %g m", d->x,
                d->y, d->dir, IWS_MAX_COORD);
  if (!(d->max_speed > 0 && d->max_speed <= IWS_MAX_SPEED))
    return fail(err, IWS_ERR_VALUE, "MaxSpeed %g is outside ]0, %g] m/s", d->max_speed, IWS_MAX_SPEED);
  if (!(d->acceleration_curve >= 0 && d->acceleration_curve < 1))
    return fail(err, IWS_ERR_VALUE,
                "AccelerationCurve %g is outside [0, 1[ (a curve of 1 would never move)",
                d->acceleration_curve);
  if (d->sensor_count < 0 || d->sensor_count > IWS_MAX_SENSORS)
    return fail(err, IWS_ERR_LIMIT, "%d sensors; at most %d", d->sensor_count, IWS_MAX_SENSORS);
  for (int i = 0; i < d->sensor_count; ++i) {
    const iws_proximity_def& s = d->sensors[i];
    if (s.id < 0) return fail(err, IWS_ERR_VALUE, "sensor %d: Id %d is negative", i, s.id);
    for (int j = 0; j < i; ++j)
      if (d->sensors[j].id == s.id)
        return fail(err, IWS_ERR_VALUE, "sensor Id %d is used twice", s.id);
    if (!(std::fabs(s.x) <= IWS_MAX_BODY_SIZE && std::fabs(s.y) <= IWS_MAX_BODY_SIZE) ||
        !std::isfinite(s.angle))
      return fail(err, IWS_ERR_VALUE, "sensor %d: position (%g, %g) beyond %g m, or angle not finite",
                  s.id, s.x, s.y, IWS_MAX_BODY_SIZE);
    if (!(s.model.max_range <= IWS_MAX_RANGE))
      return fail(err, IWS_ERR_VALUE, "sensor %d: MaxRange %g m is over %g m", s.id,
                  s.model.max_range, IWS_MAX_RANGE);
    if (!(s.cone > 0 && s.cone < kPi))
      return fail(err, IWS_ERR_VALUE, "sensor %d: Cone %g deg is outside ]0, 180[", s.id,
                  iws::rad2deg(s.cone));
    const int geometry = iws::enum_value(s.geometry);
    if (geometry != IWS_GEOMETRY_CONE && geometry != IWS_GEOMETRY_CIBERRATO)
      return fail(err, IWS_ERR_VALUE, "sensor %d: geometry %d is neither the cone nor Ciber-Rato's",
                  s.id, geometry);
    iws_error e;
    if (iws_proximity_model_check(&s.model, &e) != IWS_OK)
      return fail(err, IWS_ERR_VALUE, "sensor %d: %s", s.id, e.message);
  }
  if (!(d->encoder.wheel_radius >= IWS_MIN_WHEEL_RADIUS &&
        d->encoder.wheel_radius <= IWS_MAX_WHEEL_RADIUS))
    return fail(err, IWS_ERR_VALUE, "encoder wheel radius %g is outside [%g, %g] m",
                d->encoder.wheel_radius, IWS_MIN_WHEEL_RADIUS, IWS_MAX_WHEEL_RADIUS);
  if (d->encoder.ticks_per_rev <= 0)
    return fail(err, IWS_ERR_VALUE, "encoder ticks per revolution %d must be > 0",
                d->encoder.ticks_per_rev);
  if (!(d->encoder.slip_sd >= 0) || !std::isfinite(d->encoder.slip_sd))
    return fail(err, IWS_ERR_VALUE, "encoder slip %g must be >= 0", d->encoder.slip_sd);
  const double nav[] = {d->nav.compass_noise, d->nav.gps_noise, d->nav.gps_dir_noise,
                        d->nav.beacon_noise, d->nav.motor_noise};
  for (double v : nav)
    if (!(v >= 0) || !std::isfinite(v))
      return fail(err, IWS_ERR_VALUE, "a navigation noise (%g) must be finite and >= 0", v);
  const int ground = iws::enum_value(d->nav.ground_rule);
  if (ground != IWS_GROUND_CENTRE && ground != IWS_GROUND_WHOLE_BODY)
    return fail(err, IWS_ERR_VALUE, "ground rule %d is neither centre nor whole body", ground);
  if (d->nav.sensors & ~IWS_SENSE_ALL)
    return fail(err, IWS_ERR_VALUE, "unknown sensor bits 0x%x", d->nav.sensors & ~IWS_SENSE_ALL);
  if (!(d->nav.beacon_aperture >= 0 && d->nav.beacon_aperture <= kPi))
    return fail(err, IWS_ERR_VALUE, "beacon aperture %g must be in [0, pi]",
                d->nav.beacon_aperture);
  return IWS_OK;
}

}  // extern "C"

namespace {

using iws::XmlDoc;

// Reads an optional number attribute under any of its aliases; degrees converted when asked.
bool read_alias(const XmlDoc& doc, pugi::xml_node n, const char* aliases, double* out,
                bool degrees, iws_error* err) {
  const char* used = nullptr;
  if (!XmlDoc::alias(n, aliases, &used)) return true;
  double v = 0;
  if (!doc.number(n, used, true, &v, err)) return false;
  *out = degrees ? deg2rad(v) : v;
  return true;
}

iws_status parse_sensor(const XmlDoc& doc, pugi::xml_node s, int index, iws_proximity_def* out,
                        iws_error* err) {
  iws_sensor_preset preset = IWS_PRESET_CIBERRATO_IR;
  if (pugi::xml_attribute m = s.attribute("Model")) {
    int p = iws_sensor_preset_from_name(m.value());
    if (p < 0)
      return doc.fail_at(err, IWS_ERR_VALUE, s, "Model",
                         "<IRSensor> Model=\"%s\" is none of ciberrato-ir, srf08, hc-sr04, gp2d12, "
                         "distance",
                         m.value());
    preset = (iws_sensor_preset)p;
  }
  *out = iws_proximity_def_preset(index, 0, 0, 0, preset);
  out->cone = deg2rad(60.0);
  int id = index;
  if (!doc.integer(s, "Id", false, &id, err)) return IWS_ERR_VALUE;
  out->id = id;
  if (!read_alias(doc, s, "X\0", &out->x, false, err) ||
      !read_alias(doc, s, "Y\0", &out->y, false, err) ||
      !read_alias(doc, s, "Angle\0", &out->angle, true, err) ||
      !read_alias(doc, s, "Cone\0", &out->cone, true, err) ||
      !read_alias(doc, s, "Noise\0", &out->model.noise_sd, false, err) ||
      !read_alias(doc, s, "MinRange\0", &out->model.min_range, false, err) ||
      !read_alias(doc, s, "MaxRange\0", &out->model.max_range, false, err) ||
      !read_alias(doc, s, "Dropout\0", &out->model.dropout, false, err))
    return IWS_ERR_VALUE;
  if (pugi::xml_attribute g = s.attribute("Geometry")) {
    if (!std::strcmp(g.value(), "cone")) out->geometry = IWS_GEOMETRY_CONE;
    else if (!std::strcmp(g.value(), "ciberrato")) out->geometry = IWS_GEOMETRY_CIBERRATO;
    else
      return doc.fail_at(err, IWS_ERR_VALUE, s, "Geometry",
                         "<IRSensor> Geometry=\"%s\" is neither cone nor ciberrato", g.value());
  }
  const struct { const char* name; double v, max; } bounds[] = {
      {"X", std::fabs(out->x), IWS_MAX_BODY_SIZE},
      {"Y", std::fabs(out->y), IWS_MAX_BODY_SIZE},
      {"MaxRange", out->model.max_range, IWS_MAX_RANGE}};
  for (const auto& b : bounds)
    if (!(b.v <= b.max))
      return doc.fail_at(err, IWS_ERR_VALUE, s, b.name, "<IRSensor> %s=%s is beyond %g m", b.name,
                         s.attribute(b.name).value(), b.max);
  const double cone_deg = iws::rad2deg(out->cone);
  if (!(cone_deg > 0 && cone_deg < 180))
    return doc.fail_at(err, IWS_ERR_VALUE, s, "Cone", "<IRSensor> Cone=%g is outside ]0, 180[",
                       cone_deg);
  iws_error e;
  if (iws_proximity_model_check(&out->model, &e) != IWS_OK)
    return doc.fail_at(err, IWS_ERR_VALUE, s, nullptr, "<IRSensor Id=\"%d\">: %s", id, e.message);
  return IWS_OK;
}

}  // namespace

namespace iws {

iws_status parse_robot_element(const XmlDoc& doc, pugi::xml_node r, iws_robot_def* out,
                               int* has_pose, iws_error* err) {
  if (!doc.expect(r, "Robot", err)) return IWS_ERR_PARSE;
  iws_robot_def d = iws_robot_def_default();
  const char* name = r.attribute("Name").value();
  if (std::strlen(name) > IWS_MAX_NAME)
    return doc.fail_at(err, IWS_ERR_VALUE, r, "Name", "Name \"%s\" is longer than %d characters",
                       name, IWS_MAX_NAME);
  std::strcpy(d.name, name);
  if (!doc.integer(r, "Id", false, &d.id, err)) return IWS_ERR_VALUE;
  if (d.id < 0) return doc.fail_at(err, IWS_ERR_VALUE, r, "Id", "Id=%d is negative", d.id);
  if (pugi::xml_attribute t = r.attribute("Type")) {
    const char* v = t.value();
    if (!std::strcmp(v, "Simulated")) d.type = IWS_ROBOT_SIMULATED;
    else if (!std::strcmp(v, "Real")) d.type = IWS_ROBOT_REAL;
    else if (!std::strcmp(v, "Door")) d.type = IWS_ROBOT_DOOR;
    else
      return doc.fail_at(err, IWS_ERR_VALUE, r, "Type",
                         "Type=\"%s\" is none of Simulated, Real, Door", v);
  }
  if (pugi::xml_attribute sh = r.attribute("Shape")) {
    if (!std::strcmp(sh.value(), "Rectangle")) d.shape = IWS_BODY_RECTANGLE;
    else if (!std::strcmp(sh.value(), "Disc")) d.shape = IWS_BODY_DISC;
    else
      return doc.fail_at(err, IWS_ERR_VALUE, r, "Shape", "Shape=\"%s\" is neither Rectangle nor Disc",
                         sh.value());
  }
  if (pugi::xml_attribute gr = r.attribute("Ground")) {
    if (!std::strcmp(gr.value(), "Centre")) d.nav.ground_rule = IWS_GROUND_CENTRE;
    else if (!std::strcmp(gr.value(), "WholeBody")) d.nav.ground_rule = IWS_GROUND_WHOLE_BODY;
    else
      return doc.fail_at(err, IWS_ERR_VALUE, r, "Ground",
                         "Ground=\"%s\" is neither Centre nor WholeBody", gr.value());
  }
  if (!read_alias(doc, r, "Width\0", &d.width, false, err) ||
      !read_alias(doc, r, "Height\0Heigth\0", &d.height, false, err) ||
      !read_alias(doc, r, "COM\0COMass\0CenterOfMovement\0", &d.com, false, err) ||
      !read_alias(doc, r, "X\0", &d.x, false, err) || !read_alias(doc, r, "Y\0", &d.y, false, err) ||
      !read_alias(doc, r, "DIR\0Dir\0", &d.dir, true, err) ||
      !read_alias(doc, r, "MaxSpeed\0", &d.max_speed, false, err) ||
      !read_alias(doc, r, "AccelerationCurve\0AccerelationCurve\0", &d.acceleration_curve, false,
                  err))
    return IWS_ERR_VALUE;
  struct Check { const char* aliases; bool ok; const char* why; };
  const Check checks[] = {
      {"Width\0", d.width > 0 && d.width <= IWS_MAX_BODY_SIZE, "is outside ]0, 1000] m"},
      {"Height\0Heigth\0", d.height > 0 && d.height <= IWS_MAX_BODY_SIZE, "is outside ]0, 1000] m"},
      {"COM\0COMass\0CenterOfMovement\0", d.com > 0 && d.com < 1, "is outside ]0, 1["},
      {"X\0", std::fabs(d.x) <= IWS_MAX_COORD, "is beyond 1e7 m"},
      {"Y\0", std::fabs(d.y) <= IWS_MAX_COORD, "is beyond 1e7 m"},
      {"MaxSpeed\0", d.max_speed > 0 && d.max_speed <= IWS_MAX_SPEED, "is outside ]0, 100] m/s"},
      {"AccelerationCurve\0AccerelationCurve\0",
       d.acceleration_curve >= 0 && d.acceleration_curve < 1,
       "is outside [0, 1[ (a curve of 1 would never move)"}};
  for (const Check& c : checks)
    if (!c.ok) {
      const char* used = nullptr;
      pugi::xml_attribute a = XmlDoc::alias(r, c.aliases, &used);
      return doc.fail_at(err, IWS_ERR_VALUE, r, used, "%s=%s %s", used, a.value(), c.why);
    }
  int n = 0;
  for (pugi::xml_node s = r.child("IRSensor"); s; s = s.next_sibling("IRSensor")) {
    if (n >= IWS_MAX_SENSORS)
      return doc.fail_at(err, IWS_ERR_LIMIT, s, nullptr, "more than %d <IRSensor> elements",
                         IWS_MAX_SENSORS);
    iws_status st = parse_sensor(doc, s, n, &d.sensors[n], err);
    if (st != IWS_OK) return st;
    for (int j = 0; j < n; ++j)
      if (d.sensors[j].id == d.sensors[n].id)
        return doc.fail_at(err, IWS_ERR_VALUE, s, "Id", "<IRSensor> Id=%d is used twice",
                           d.sensors[n].id);
    ++n;
  }
  d.sensor_count = n;
  if (pugi::xml_node e = r.child("Encoder")) {
    double ticks = d.encoder.ticks_per_rev;
    if (!read_alias(doc, e, "WheelRadius\0", &d.encoder.wheel_radius, false, err) ||
        !read_alias(doc, e, "TicksPerRev\0", &ticks, false, err) ||
        !read_alias(doc, e, "Slip\0", &d.encoder.slip_sd, false, err))
      return IWS_ERR_VALUE;
    if (!(ticks >= 1 && ticks <= 1e9) || ticks != std::floor(ticks))
      return doc.fail_at(err, IWS_ERR_VALUE, e, "TicksPerRev",
                         "<Encoder> TicksPerRev=%g must be a whole number in [1, 1e9]", ticks);
    const double r = d.encoder.wheel_radius;
    if (!(r >= IWS_MIN_WHEEL_RADIUS && r <= IWS_MAX_WHEEL_RADIUS))
      return doc.fail_at(err, IWS_ERR_VALUE, e, "WheelRadius",
                         "<Encoder> WheelRadius=%g is outside [%g, %g] m", r, IWS_MIN_WHEEL_RADIUS,
                         IWS_MAX_WHEEL_RADIUS);
    d.encoder.ticks_per_rev = (int)ticks;
  }
  iws_error e;
  if (iws_robot_def_check(&d, &e) != IWS_OK)
    return doc.fail_at(err, e.status, r, nullptr, "<Robot>: %s", e.message);
  if (has_pose) *has_pose = r.attribute("X") && r.attribute("Y");
  *out = d;
  return IWS_OK;
}

}  // namespace iws

namespace {

iws_status parse_robot(const XmlDoc& doc, iws_robot_def* out, int* has_pose, iws_error* err) {
  return iws::parse_robot_element(doc, doc.root(), out, has_pose, err);
}

}  // namespace

extern "C" {

iws_status iws_robot_def_parse(const char* data, size_t len, const char* source,
                               iws_robot_def* out, int* has_pose, iws_error* err) {
  if (!out) return fail(err, IWS_ERR_ARGUMENT, "iws_robot_def_parse: out is NULL");
  XmlDoc doc;
  if (!doc.load_buffer(data ? data : "", data ? len : 0, source, err))
    return err ? err->status : IWS_ERR_PARSE;
  return parse_robot(doc, out, has_pose, err);
}

iws_status iws_robot_def_load(const char* path, iws_robot_def* out, int* has_pose,
                              iws_error* err) {
  if (!out) return fail(err, IWS_ERR_ARGUMENT, "iws_robot_def_load: out is NULL");
  XmlDoc doc;
  if (!doc.load_file(path, err)) return err ? err->status : IWS_ERR_PARSE;
  return parse_robot(doc, out, has_pose, err);
}

}  // extern "C"
