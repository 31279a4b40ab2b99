// SPDX-License-Identifier: MIT
// JUnit XML through pugixml, which escapes every name and message it is given.
#include "junit.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <pugixml.hpp>

namespace iwcli {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string hex(uint64_t v) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", (unsigned long long)v);
  return buf;
}

void property(pugi::xml_node props, const char* name, const std::string& value) {
  pugi::xml_node p = props.append_child("property");
  p.append_attribute("name") = name;
  p.append_attribute("value") = value.c_str();
}

}  // namespace

bool write_junit(const char* path, const JunitRun& run, std::string* why) {
  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  int tests = 0, failures = 0;
  for (const JunitRobot& r : run.robots) {
    tests += 1 + (r.result.is_door ? 0 : (int)r.times.size());
    failures += r.result.passed ? 0 : 1;  // checkpoints' failures are counted as written
  }
  pugi::xml_node suites = doc.append_child("testsuites");
  pugi::xml_node suite = suites.append_child("testsuite");
  const std::string suite_name = run.scenario.empty() ? run.path : run.scenario;
  suite.append_attribute("name") = suite_name.c_str();
  pugi::xml_node props = suite.append_child("properties");
  property(props, "scenario", run.path);
  property(props, "seed", std::to_string(run.seed));
  property(props, "hash", hex(run.hash));
  property(props, "simulated_seconds", num(run.time));
  for (const JunitRobot& r : run.robots) {
    const iwh_robot_result& res = r.result;
    const std::string cls = suite_name + ".robot" + std::to_string(res.robot_id);
    const std::string who = "robot " + std::to_string(res.robot_id) + " " + r.name;
    pugi::xml_node tc = suite.append_child("testcase");
    tc.append_attribute("classname") = cls.c_str();
    tc.append_attribute("name") = (who + ": pass rule").c_str();
    tc.append_attribute("time") = num(run.time).c_str();
    if (!res.passed) {
      pugi::xml_node f = tc.append_child("failure");
      f.append_attribute("type") = "pass-rule";
      f.append_attribute("message") = res.reason;
      f.text() = (who + ": " + res.reason).c_str();
    }
    if (res.is_door) continue;  // a door has no route
    for (size_t k = 0; k < r.times.size(); ++k) {
      pugi::xml_node c = suite.append_child("testcase");
      c.append_attribute("classname") = cls.c_str();
      c.append_attribute("name") = (who + ": checkpoint " + std::to_string(k + 1)).c_str();
      const double t = r.times[k];
      c.append_attribute("time") = num(t >= 0 ? t : run.time).c_str();
      if (t < 0 || t > r.within) {
        ++failures;
        pugi::xml_node f = c.append_child("failure");
        f.append_attribute("type") = "checkpoint";
        const std::string msg = t < 0 ? "not reached in " + num(run.time) + " s"
                                      : "reached at " + num(t) + " s, after " + num(r.within) + " s";
        f.append_attribute("message") = msg.c_str();
      }
    }
  }
  suite.append_attribute("tests") = tests;
  suite.append_attribute("failures") = failures;
  suite.append_attribute("errors") = 0;
  suite.append_attribute("time") = num(run.time).c_str();
  suites.append_attribute("tests") = tests;
  suites.append_attribute("failures") = failures;
  if (!doc.save_file(path, "  ", pugi::format_default, pugi::encoding_utf8)) {
    *why = std::string("cannot write: ") + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace iwcli
