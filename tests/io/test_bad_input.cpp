// Bad input is refused at the boundary with the file, the line, the field and what was expected.
#include <catch2/catch.hpp>

#include "common/input_error.h"
#include "io/embedded.h"
#include "io/profile_csv.h"
#include "scenario/scenario.h"
#include "temp_dir.h"

using namespace amr;
using test::replaced;
using test::TempDir;

namespace {
std::string slurp(const std::string& rel) { return readText(AMRTWIN_SOURCE_DIR "/" + rel).text; }

// A scenario in `dir` whose robot is `urdf_text`, with `scenario_edit` applied to the default.
std::string scenarioWith(const TempDir& dir, const std::string& urdf_text,
                         const std::string& from = "", const std::string& to = "") {
  dir.write("robot.urdf", urdf_text);
  dir.write("motor.yaml", slurp("urdf/motors/pololu_37d_12v_50to1.yaml"));
  std::string sc = slurp("worlds/square_sharp_corners.yaml");
  sc = replaced(sc, "../urdf/amr_skid4.urdf", "robot.urdf");
  sc = replaced(sc, "../urdf/motors/pololu_37d_12v_50to1.yaml", "motor.yaml");
  if (!from.empty()) sc = replaced(sc, from, to);
  return dir.write("scenario.yaml", sc);
}

// Returns the error's message after checking where it points.
std::string refusal(const std::string& scenario_path, const std::string& file_suffix, int line,
                    const std::string& field_part) {
  try {
    loadScenario(scenario_path);
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK(e.where().file.size() >= file_suffix.size());
    CHECK(e.where().file.substr(e.where().file.size() - file_suffix.size()) == file_suffix);
    CHECK(e.where().line == line);
    CHECK(e.where().field.find(field_part) != std::string::npos);
    return e.what();
  }
  FAIL("no InputError for " << scenario_path);
  return "";
}
}  // namespace

TEST_CASE("a missing scenario file") {
  const std::string msg = refusal("/nonexistent/scenario.yaml", "scenario.yaml", 0, "");
  CHECK(msg.find("/nonexistent/scenario.yaml") != std::string::npos);
  CHECK(msg.find("an existing, readable file") != std::string::npos);
}

TEST_CASE("a malformed URDF names its XML line") {
  TempDir dir("malformed");
  // The first </link> closes base_link on line 31.
  const std::string urdf = replaced(slurp("urdf/amr_skid4.urdf"), "</link>", "</lnk>");
  const std::string msg = refusal(scenarioWith(dir, urdf), "robot.urdf", 31, "");
  CHECK(msg.find("well-formed XML") != std::string::npos);
}

TEST_CASE("a negative mass names the line of the <mass> element") {
  TempDir dir("negmass");
  const std::string urdf = replaced(slurp("urdf/amr_skid4.urdf"), "<mass value=\"6.4\"/>", "<mass value=\"-6.4\"/>");
  const std::string msg = refusal(scenarioWith(dir, urdf), "robot.urdf", 18, "mass");
  CHECK(msg.find("-6.4") != std::string::npos);
}

TEST_CASE("NaN in a URDF or a scenario is refused") {
  TempDir dir("nan");
  const std::string urdf = replaced(slurp("urdf/amr_skid4.urdf"), "izz=\"0.0904533\"", "izz=\"nan\"");
  refusal(scenarioWith(dir, urdf), "robot.urdf", 20, "izz");
  TempDir dir2("nan2");
  const std::string sc = scenarioWith(dir2, slurp("urdf/amr_skid4.urdf"), "v_max_m_s: 0.3", "v_max_m_s: .nan");
  const std::string msg = refusal(sc, "scenario.yaml", 16, "limits.v_max_m_s");
  CHECK(msg.find("finite") != std::string::npos);
}

TEST_CASE("an unknown key names its line and the keys that are known") {
  TempDir dir("unknown");
  const std::string sc = scenarioWith(dir, slurp("urdf/amr_skid4.urdf"), "  v_max_m_s: 0.3", "  v_maxx_m_s: 0.3");
  const std::string msg = refusal(sc, "scenario.yaml", 16, "limits.v_maxx_m_s");
  CHECK(msg.find("v_max_m_s") != std::string::npos);
}

TEST_CASE("a negative physical quantity in a scenario") {
  TempDir dir("negative");
  const std::string sc = scenarioWith(dir, slurp("urdf/amr_skid4.urdf"), "supply_V: 12", "supply_V: -12");
  refusal(sc, "scenario.yaml", 21, "driver.supply_V");
}

TEST_CASE("a profile whose time does not increase names the line") {
  TempDir dir("profile");
  const std::string p = dir.write("p.csv", "t,v,w\n0,0,0\n0.1,0.1,0\n0.1,0.2,0\n");
  try {
    readProfileCsv(p);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.where().line == 4);
    CHECK(e.where().field == "t");
    CHECK(std::string(e.what()).find("strictly increasing") != std::string::npos);
  }
  CHECK_THROWS_AS(readProfileCsv(dir.write("q.csv", "t,v\n0,0\n")), InputError);
  CHECK_THROWS_AS(readProfileCsv(dir.write("r.csv", "t,v,w\n0,nan,0\n1,0,0\n")), InputError);
  CHECK_THROWS_AS(readProfileCsv(dir.write("s.csv", "t,v,w\n0,abc,0\n1,0,0\n")), InputError);
}

TEST_CASE("picture settings a camera cannot take are refused") {
  TempDir dir("camera");
  const std::string sc = scenarioWith(dir, slurp("urdf/amr_skid4.urdf"), "sim:\n",
                                      "pictures:\n  camera_elevation_deg: 95\nsim:\n");
  refusal(sc, "scenario.yaml", 29, "pictures.camera_elevation_deg");  // the line after "pictures:" (28)
}
