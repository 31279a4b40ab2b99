// SPDX-License-Identifier: MIT
// The Ciber-Rato corpus loads as what each file is; broken files give their specific error.
#include <dirent.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "support.hpp"

using namespace iwtest;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

void list_xml(const std::string& dir, std::vector<std::string>* out) {
  DIR* d = opendir(dir.c_str());
  if (!d) return;
  while (dirent* e = readdir(d)) {
    std::string name = e->d_name;
    if (name == "." || name == "..") continue;
    std::string path = dir + "/" + name;
    if (e->d_type == DT_DIR) list_xml(path, out);
    else if (name.size() > 4 && name.substr(name.size() - 4) == ".xml") out->push_back(path);
  }
  closedir(d);
}

}  // namespace

TEST_CASE("maps: every file of the Ciber-Rato corpus loads as what it is", "[map][corpus]") {
  std::vector<std::string> files;
  list_xml(data_dir() + "/ciberrato-labs", &files);
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() == 141);
  int labs = 0, grids = 0, params = 0, walls = 0, beacons = 0, targets = 0;
  for (const std::string& f : files) {
    INFO(f);
    iws_error err;
    err.message[0] = 0;
    iws_file_kind kind = iws_file_detect(f.c_str(), &err);
    INFO(err.message);
    if (kind == IWS_FILE_LAB) {
      iws_map* m = nullptr;
      REQUIRE(iws_map_load_lab(f.c_str(), &m, &err) == IWS_OK);
      CHECK(iws_map_width(m) > 0);
      walls += iws_map_wall_count(m);
      beacons += iws_map_beacon_count(m);
      targets += iws_map_target_count(m);
      iws_map_destroy(m);
      ++labs;
    } else if (kind == IWS_FILE_GRID) {
      iws_grid g;
      REQUIRE(iws_grid_load(f.c_str(), &g, &err) == IWS_OK);
      CHECK(g.count >= 1);
      CHECK(g.count <= 5);
      ++grids;
    } else {
      REQUIRE(kind == IWS_FILE_PARAMS);
      iws_params p = iws_params_default();
      REQUIRE(iws_params_load(f.c_str(), &p, &err) == IWS_OK);
      ++params;
    }
  }
  // The inventory of CIBERRATO-PROTOCOL.md section 12.
  CHECK(labs == 69);
  CHECK(grids == 62);
  CHECK(params == 10);
  CHECK(beacons == 92);
  CHECK(targets == 99);
  CHECK(walls > 500);  // 500 polygon walls plus the Row-format labs' walls
}

TEST_CASE("maps: the seed's maps load with their walls, beacon and target", "[map]") {
  MapPtr ex = load_map(maps_dir() + "/ThesisExampleMap.xml");
  CHECK(std::string(iws_map_name(ex.get())) == "ThesisExampleMap");
  CHECK(iws_map_width(ex.get()) == 28);
  CHECK(iws_map_height(ex.get()) == 14);
  CHECK(iws_map_wall_count(ex.get()) == 2);
  double h = 0;
  iws_vec2 c[8];
  CHECK(iws_map_wall(ex.get(), 1, &h, c, 8) == 6);  // the concave L
  CHECK(h == 1.0);
  CHECK(iws_map_beacon(ex.get(), 0).height == 30);
  CHECK(iws_map_target(ex.get(), 0).radius == 1.5);
  MapPtr liacc = load_map(maps_dir() + "/IW_LIACC.xml");
  CHECK(iws_map_width(liacc.get()) == 44);
  CHECK(iws_map_height(liacc.get()) == 17.75);
}

TEST_CASE("maps: a Row-format lab becomes 0.2 m thick walls on a 2 m cell grid", "[map][row]") {
  const char* lab =
      "<Lab Name=\"r\" Width=\"28\" Height=\"14\">\n"
      "<Row Pos=\"1\" Pattern=\"--+--+  +--\"/>\n"   // cells 0-1 and 3 at y = 2
      "<Row Pos=\"0\" Pattern=\"  |     |  \"/>\n"   // x = 2 and x = 6, y in [0, 2]
      "<Row Pos=\"2\" Pattern=\"\xC2\xB7 |\"/>\n"  // a UTF-8 dot counts as one column: x = 2
      "</Lab>";
  iws_map* m = nullptr;
  iws_error err;
  REQUIRE(iws_map_load_lab_buffer(lab, std::strlen(lab), "row.xml", &m, &err) == IWS_OK);
  MapPtr owned(m);
  REQUIRE(iws_map_wall_count(m) == 5);
  struct Box { double x0, y0, x1, y1; };
  const Box expect[5] = {{0, 1.9, 4, 2.1}, {6, 1.9, 8, 2.1}, {1.9, 0, 2.1, 2},
                         {5.9, 0, 6.1, 2}, {1.9, 2, 2.1, 4}};
  for (int i = 0; i < 5; ++i) {
    iws_vec2 c[4];
    double h;
    REQUIRE(iws_map_wall(m, i, &h, c, 4) == 4);
    INFO("wall " << i);
    CHECK(h == 4.0);
    CHECK_THAT(c[0].x, WithinAbs(expect[i].x0, 1e-12));
    CHECK_THAT(c[0].y, WithinAbs(expect[i].y0, 1e-12));
    CHECK_THAT(c[2].x, WithinAbs(expect[i].x1, 1e-12));
    CHECK_THAT(c[2].y, WithinAbs(expect[i].y1, 1e-12));
  }
}

TEST_CASE("maps: each broken file gives its specific FILE:LINE:COL error", "[map][broken]") {
  const std::string dir = data_dir() + "/broken";
  std::ifstream manifest(dir + "/EXPECTED.txt");
  REQUIRE(manifest);
  std::string line;
  int cases = 0;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string file, pos, text;
    std::getline(ss, file, '|');
    std::getline(ss, pos, '|');
    std::getline(ss, text);
    const std::string path = dir + "/" + file;
    INFO(path);
    iws_error err;
    err.message[0] = 0;
    iws_file_kind kind = iws_file_detect(path.c_str(), &err);
    iws_status st = IWS_ERR_PARSE;
    iws_map* m = nullptr;
    if (kind == IWS_FILE_LAB) st = iws_map_load_lab(path.c_str(), &m, &err);
    if (kind == IWS_FILE_GRID) {
      iws_grid g;
      st = iws_grid_load(path.c_str(), &g, &err);
    }
    if (kind == IWS_FILE_PARAMS) {
      iws_params p = iws_params_default();
      st = iws_params_load(path.c_str(), &p, &err);
    }
    INFO(err.message);
    CHECK(st != IWS_OK);
    CHECK(m == nullptr);
    CHECK_THAT(err.message, Contains(path + ":" + pos + ":"));
    CHECK_THAT(err.message, Contains(text));
    ++cases;
  }
  CHECK(cases == 21);
}

TEST_CASE("maps: a file over the size limit is refused unread", "[map][broken]") {
  const std::string path = std::string(IWSIM_TEST_TMP) + "/oversize.xml";
  {
    std::ofstream f(path);
    f << "<Lab Name=\"big\" Width=\"28\" Height=\"14\">\n";
    std::string pad(1024, ' ');
    for (unsigned i = 0; i <= IWS_MAX_FILE_BYTES / 1024; ++i) f << pad << "\n";
    f << "</Lab>\n";
  }
  iws_map* m = nullptr;
  iws_error err;
  CHECK(iws_map_load_lab(path.c_str(), &m, &err) == IWS_ERR_LIMIT);
  CHECK(m == nullptr);
  CHECK_THAT(err.message, Contains("over the limit of 4194304 bytes"));
  CHECK(iws_map_load_lab("/nonexistent/lab.xml", &m, &err) == IWS_ERR_IO);
  CHECK_THAT(err.message, Contains("/nonexistent/lab.xml: cannot open"));
}

TEST_CASE("maps: Parameters files keep unnamed values and read On/Off", "[map][params]") {
  const char* xml = "<Parameters SimTime=\"5000\" GPS=\"On\" CompassNoise=\"0\" collisionLatency=\"2\"/>";
  iws_params p = iws_params_default();
  REQUIRE(iws_params_load_buffer(xml, std::strlen(xml), "p.xml", &p, nullptr) == IWS_OK);
  CHECK(p.sim_time == 5000);
  CHECK(p.gps == 1);
  CHECK(p.compass_noise == 0);
  CHECK(p.collision_latency == 2);
  CHECK(p.cycle_time_ms == 50);  // not in the file: the default stays
  CHECK(p.beacon_noise == 2.0);
}

TEST_CASE("maps: robot registrations parse with the seed's aliases", "[map][robot]") {
  // Fig 4.13 (with its Heigth and COMass typos) and Fig 5.12.
  const char* fig413 =
      "<Robot Name=\"IntellWheels\" Id=\"1\" Width=\"1.0\" Heigth=\"1.0\" DIR=\"0.0\" "
      "COMass=\"0.5\" Type=\"Real\" X=\"13.0\" Y=\"7.0\" MaxSpeed=\"0.5\" "
      "AccelerationCurve=\"0.7\"></Robot>";
  iws_robot_def d;
  int has_pose = 0;
  iws_error err;
  REQUIRE(iws_robot_def_parse(fig413, std::strlen(fig413), "fig413", &d, &has_pose, &err) ==
          IWS_OK);
  CHECK(std::string(d.name) == "IntellWheels");
  CHECK(d.type == IWS_ROBOT_REAL);
  CHECK(d.acceleration_curve == 0.7);
  CHECK(d.x == 13.0);
  CHECK(has_pose == 1);
  const char* fig512 =
      "<Robot Name=\"WheelChair1\" Type=\"Simulated\" Height=\"0.66\" Width=\"1.04\" COM=\"0.81\" "
      "MaxSpeed=\"0.5\" AccelerationCurve=\"0.2\">"
      "<IRSensor Id=\"0\" X=\"0.72\" Y=\"0.24\" Angle=\"0.0\" Cone=\"60\"/>"
      "<IRSensor Id=\"3\" X=\"0.54\" Y=\"-0.24\" Angle=\"-90\" Cone=\"60\" Model=\"srf08\"/>"
      "</Robot>";
  REQUIRE(iws_robot_def_parse(fig512, std::strlen(fig512), "fig512", &d, &has_pose, &err) ==
          IWS_OK);
  CHECK(has_pose == 0);
  CHECK(d.height == 0.66);
  CHECK(d.com == 0.81);
  REQUIRE(d.sensor_count == 2);
  CHECK(d.sensors[1].id == 3);
  CHECK_THAT(d.sensors[1].angle, WithinAbs(deg(-90), 1e-15));
  CHECK(d.sensors[1].model.max_range == 6.0);
  const char* bad = "<Robot Name=\"x\" COM=\"1.5\"/>";
  CHECK(iws_robot_def_parse(bad, std::strlen(bad), "bad.xml", &d, nullptr, &err) == IWS_ERR_VALUE);
  CHECK_THAT(err.message, Contains("bad.xml:1:17: COM=1.5 is outside ]0, 1["));
  const char* dup = "<Robot><IRSensor Id=\"1\"/>\n<IRSensor Id=\"1\"/></Robot>";
  CHECK(iws_robot_def_parse(dup, std::strlen(dup), "dup.xml", &d, nullptr, &err) == IWS_ERR_VALUE);
  CHECK_THAT(err.message, Contains("dup.xml:2:11: <IRSensor> Id=1 is used twice"));
  const char* cone = "<Robot><IRSensor Id=\"1\" Cone=\"180\"/></Robot>";
  CHECK(iws_robot_def_parse(cone, std::strlen(cone), "c.xml", &d, nullptr, &err) == IWS_ERR_VALUE);
  CHECK_THAT(err.message, Contains("Cone=180 is outside ]0, 180["));
}
