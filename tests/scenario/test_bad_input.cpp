// Bad input is refused at the boundary with the file, the line, the field and what was expected.
#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "../io/temp_dir.h"
#include "common/input_error.h"
#include "io/embedded.h"
#include "scenario/scenario.h"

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

// The 1-based line of the file at `path` that holds `text` (the last such line with `last`).
int lineIn(const std::string& path, const std::string& text, bool last = false) {
  std::ifstream in(path, std::ios::binary);  // as it is on disk, a NUL byte or a BOM included
  const std::string t{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const size_t at = last ? t.rfind(text) : t.find(text);
  if (at == std::string::npos)
    throw std::logic_error("test fixture: '" + text + "' not in " + path);
  return 1 + static_cast<int>(std::count(t.begin(), t.begin() + static_cast<long>(at), '\n'));
}

// The line a refusal must name: a number (0: the file as a whole), or the line holding `text` in
// the file it names, what the test edited: never a line number of a shipped file, which an edit of
// that file would move.
struct Line {
  Line(int n) : number(n) {}  // NOLINT: a plain number reads as one
  Line(std::string t, bool last_one = false) : text(std::move(t)), last(last_one) {}
  int number = 0;
  std::string text;
  bool last = false;
  int in(const std::string& file) const { return text.empty() ? number : lineIn(file, text, last); }
};

// Returns the error's message after checking where it points.
std::string refusal(const std::string& scenario_path, const std::string& file_suffix,
                    const Line& line, const std::string& field_part) {
  try {
    loadScenario(scenario_path);
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK(e.where().file.size() >= file_suffix.size());
    CHECK(e.where().file.substr(e.where().file.size() - file_suffix.size()) == file_suffix);
    CHECK(e.where().line == line.in(e.where().file));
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
  // The first </link> closes base_link.
  const std::string urdf = replaced(slurp("urdf/amr_skid4.urdf"), "</link>", "</lnk>");
  const std::string msg = refusal(scenarioWith(dir, urdf), "robot.urdf", Line("</lnk>"), "");
  CHECK(msg.find("well-formed XML") != std::string::npos);
}

TEST_CASE("a negative mass names the line of the <mass> element") {
  TempDir dir("negmass");
  const std::string urdf =
      replaced(slurp("urdf/amr_skid4.urdf"), "<mass value=\"6.4\"/>", "<mass value=\"-6.4\"/>");
  const std::string msg = refusal(scenarioWith(dir, urdf), "robot.urdf", Line("-6.4"), "mass");
  CHECK(msg.find("-6.4") != std::string::npos);
}

TEST_CASE("NaN in a URDF or a scenario is refused") {
  TempDir dir("nan");
  const std::string urdf =
      replaced(slurp("urdf/amr_skid4.urdf"), "izz=\"0.0904533\"", "izz=\"nan\"");
  refusal(scenarioWith(dir, urdf), "robot.urdf", Line("izz=\"nan\""), "izz");
  TempDir dir2("nan2");
  const std::string sc =
      scenarioWith(dir2, slurp("urdf/amr_skid4.urdf"), "v_max_m_s: 0.3", "v_max_m_s: .nan");
  const std::string msg = refusal(sc, "scenario.yaml", Line("v_max_m_s: .nan"), "limits.v_max_m_s");
  CHECK(msg.find("finite") != std::string::npos);
}

TEST_CASE("an unknown key names its line and the keys that are known") {
  TempDir dir("unknown");
  const std::string sc =
      scenarioWith(dir, slurp("urdf/amr_skid4.urdf"), "  v_max_m_s: 0.3", "  v_maxx_m_s: 0.3");
  const std::string msg = refusal(sc, "scenario.yaml", Line("v_maxx_m_s"), "limits.v_maxx_m_s");
  CHECK(msg.find("v_max_m_s") != std::string::npos);
}

TEST_CASE("a negative physical quantity in a scenario") {
  TempDir dir("negative");
  const std::string sc =
      scenarioWith(dir, slurp("urdf/amr_skid4.urdf"), "supply_V: 12", "supply_V: -12");
  refusal(sc, "scenario.yaml", Line("supply_V: -12"), "driver.supply_V");
}

TEST_CASE("picture settings a camera cannot take are refused") {
  TempDir dir("camera");
  const std::string sc = scenarioWith(dir, slurp("urdf/amr_skid4.urdf"), "sim:\n",
                                      "pictures:\n  camera_elevation_deg: 95\nsim:\n");
  refusal(sc, "scenario.yaml", Line("camera_elevation_deg: 95"), "pictures.camera_elevation_deg");
}

// --- Issue 9: nothing silently wrong ------------------------------------------------------------
namespace {
const std::string& robotUrdf() {
  static const std::string text = slurp("urdf/amr_skid4.urdf");
  return text;
}
// The default scenario with one line replaced.
std::string edited(const TempDir& dir, const std::string& from, const std::string& to) {
  return scenarioWith(dir, robotUrdf(), from, to);
}
// A scenario whose robot is the default URDF with one edit.
std::string withUrdfEdit(const TempDir& dir, const std::string& from, const std::string& to) {
  return scenarioWith(dir, replaced(robotUrdf(), from, to));
}
bool mentions(const std::string& msg, const std::string& part) {
  return msg.find(part) != std::string::npos;
}
}  // namespace

TEST_CASE("a time step too large for the contact stiffness names the limit it breaks") {
  TempDir dir("dt");
  const std::string msg = refusal(edited(dir, "dt_s: 0.001", "dt_s: 0.005"), "scenario.yaml",
                                  Line("dt_s: 0.005"), "sim.dt_s");
  CHECK(mentions(msg, "contact stiffness"));
  CHECK(mentions(msg, "0.001256637061"));  // 2π·√(0.4 kg / 1e5 N/m) / 10
  const std::string huge = refusal(edited(dir, "dt_s: 0.001", "dt_s: 0.5"), "scenario.yaml",
                                   Line("dt_s: 0.5"), "sim.dt_s");
  CHECK(mentions(huge, "[1e-06, 0.1] s"));
}

TEST_CASE("a time step too large for the wheel speed loop names its time constant") {
  TempDir dir("dt-drive");
  // Soft contacts allow a large step; the speed loop (Kp = 200 V per rad/s) does not.
  const std::string sc = edited(dir, "  Kp_V_per_rad_s: 2.0", "  Kp_V_per_rad_s: 200.0");
  const std::string msg = refusal(sc, "scenario.yaml", Line("dt_s: 0.001"), "sim.dt_s");
  CHECK(mentions(msg, "wheel speed loop"));
}

TEST_CASE("a turn shorter than a few steps is refused, naming the limits that make it short") {
  TempDir dir("short-turn");
  // A 0.6° corner turned at 1e4 rad/s² lasts 2 ms: two steps.
  const std::string sc = scenarioWith(dir, robotUrdf(), "[[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]",
                                      "[[0, 0], [1, 0], [2, 0.01]]");
  const std::string path =
      dir.write("scenario.yaml",
                replaced(readText(sc).text, "alpha_max_rad_s2: 6.0", "alpha_max_rad_s2: 10000"));
  const std::string msg =
      refusal(path, "scenario.yaml", Line("w_max_rad_s:"), "limits.w_max_rad_s");
  CHECK(mentions(msg, "alpha_max_rad_s2"));
  CHECK(mentions(msg, "a turn of"));
}

TEST_CASE("work beyond the stated bounds is refused before it starts") {
  TempDir dir("work");
  // 15 km at 0.3 m/s: 5e4 s, 5e7 steps of 1 ms.
  const std::string msg =
      refusal(edited(dir, "[[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]", "[[-7500, 0], [7500, 0]]"),
              "scenario.yaml", Line("dt_s: 0.001"), "sim.dt_s");
  CHECK(mentions(msg, "at most 40000000 steps"));
}

TEST_CASE("a waypoint list of one point is refused: it names no heading or action to do there") {
  TempDir dir("one-point");
  const std::string msg =
      refusal(edited(dir, "[[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]", "[[0, 0]]"), "scenario.yaml",
              Line("waypoints_m:"), "route.waypoints_m");
  CHECK(mentions(msg, "at least 2 waypoints"));
}

TEST_CASE("integer keys are read as integers") {
  TempDir dir("integer");
  const std::string half = edited(dir, "sim:\n", "physics:\n  solver_iterations: 0.5\nsim:\n");
  CHECK(mentions(
      refusal(half, "scenario.yaml", Line("solver_iterations: 0.5"), "physics.solver_iterations"),
      "an integer in [1, 1000]"));
  const std::string real = edited(dir, "sim:\n", "physics:\n  solver_iterations: 20.0\nsim:\n");
  CHECK(mentions(
      refusal(real, "scenario.yaml", Line("solver_iterations: 20.0"), "physics.solver_iterations"),
      "got '20.0'"));
  const std::string repeat = edited(dir, "sim:\n", "mission:\n  repeat: 2.5\nsim:\n");
  CHECK(mentions(refusal(repeat, "scenario.yaml", Line("repeat: 2.5"), "mission.repeat"),
                 "an integer in [1, "));
  const std::string huge = edited(dir, "sim:\n", "physics:\n  solver_iterations: 1e10\nsim:\n");
  refusal(huge, "scenario.yaml", Line("solver_iterations: 1e10"), "physics.solver_iterations");
  const std::string wide = edited(dir, "sim:\n", "pictures:\n  width_px: 1e10\nsim:\n");
  refusal(wide, "scenario.yaml", Line("width_px: 1e10"), "pictures.width_px");
}

TEST_CASE("physical ranges: an absurd value names the accepted range and its unit") {
  TempDir dir("ranges");
  CHECK(mentions(refusal(edited(dir, "supply_V: 12", "supply_V: 1e-300"), "scenario.yaml",
                         Line("supply_V: 1e-300"), "driver.supply_V"),
                 "[1, 1000] V"));
  refusal(edited(dir, "viscous_N_s_per_m: 0.2", "viscous_N_s_per_m: 1e6"), "scenario.yaml",
          Line("viscous_N_s_per_m: 1e6"), "robot.viscous_N_s_per_m");
  refusal(edited(dir, "rolling_friction_m: 0.0", "rolling_friction_m: 1"), "scenario.yaml",
          Line("rolling_friction_m: 1"), "floor.rolling_friction_m");
  refusal(edited(dir, "w_max_rad_s: 2.7", "w_max_rad_s: 1e6"), "scenario.yaml",
          Line("w_max_rad_s: 1e6"), "limits.w_max_rad_s");
  refusal(edited(dir, "sim:\n", "sim:\n  gravity_m_s2: 1e4\n"), "scenario.yaml",
          Line("gravity_m_s2: 1e4"), "sim.gravity_m_s2");
  refusal(edited(dir, "sim:\n", "pictures:\n  fov_deg: 1e-300\nsim:\n"), "scenario.yaml",
          Line("fov_deg: 1e-300"), "pictures.fov_deg");
}

TEST_CASE("a key or a section given twice is refused at the second") {
  TempDir dir("duplicate");
  const std::string key = edited(dir, "  v_max_m_s: 0.3\n", "  v_max_m_s: 0.3\n  v_max_m_s: 3\n");
  CHECK(mentions(refusal(key, "scenario.yaml", Line("v_max_m_s: 3"), "limits.v_max_m_s"),
                 "first given on line " + std::to_string(lineIn(key, "v_max_m_s: 0.3"))));
  const std::string section = edited(dir, "sim:\n", "floor:\n  lateral_friction: 2\nsim:\n");
  refusal(section, "scenario.yaml", Line("floor:", true), "floor");
  // ... in the motor datasheet too
  TempDir dir2("duplicate-motor");
  const std::string sc = scenarioWith(dir2, robotUrdf());
  dir2.write("motor.yaml", slurp("urdf/motors/pololu_37d_12v_50to1.yaml") + "gear_ratio: 30\n");
  refusal(sc, "motor.yaml", Line("gear_ratio: 30"), "gear_ratio");
}

TEST_CASE("a byte-order mark and a NUL byte are refused with their line") {
  TempDir dir("bytes");
  const std::string sc = edited(dir, "name:", "name:");
  const std::string text = readText(sc).text;
  const std::string bom = dir.write("bom.yaml", "\xEF\xBB\xBF" + text);
  CHECK(mentions(refusal(bom, "bom.yaml", 1, ""), "UTF-8 byte-order mark"));
  const std::string nul =
      dir.write("nul.yaml", replaced(text, "dt_s: 0.001", std::string("dt_s: 0\0.1", 10)));
  CHECK(mentions(refusal(nul, "nul.yaml", Line("dt_s: 0"), ""), "NUL byte"));
}

TEST_CASE("a name that would leave the output folder is refused") {
  TempDir dir("name");
  for (const std::string bad : {"../escaped", "/abs/name", "\"\"", ".hidden", "a/b"})
    CHECK(mentions(refusal(edited(dir, "name: square_sharp_corners", "name: " + bad),
                           "scenario.yaml", Line("name: " + bad), "name"),
                   "[A-Za-z0-9][A-Za-z0-9._-]*"));
  CHECK_NOTHROW(loadScenario(edited(dir, "name: square_sharp_corners", "name: run-2.b_1")));
}

TEST_CASE("a device or FIFO named as a robot is refused at the scenario's line") {
  TempDir dir("device");
  const std::string msg = refusal(edited(dir, "urdf: robot.urdf", "urdf: /dev/zero"),
                                  "scenario.yaml", Line("/dev/zero"), "robot.urdf");
  CHECK(mentions(msg, "a regular file"));
}

TEST_CASE(
    "URDF: a second <inertial>, a non-physical inertia, deep nesting, a mesh outside its folder") {
  TempDir dir("urdf");
  const std::string twice =
      withUrdfEdit(dir, "<inertial>", "<inertial><mass value=\"1\"/></inertial><inertial>");
  refusal(twice, "robot.urdf", Line("<inertial><mass value=\"1\"/>"), "<inertial>");
  const std::string tri = withUrdfEdit(dir, "izz=\"0.0904533\"", "izz=\"0.2\"");
  CHECK(mentions(refusal(tri, "robot.urdf", Line("izz=\"0.2\""), "<inertia>"),
                 "triangle inequality"));
  std::string deep;
  for (int i = 0; i < 50000; ++i) deep += "<a>";
  for (int i = 0; i < 50000; ++i) deep += "</a>";
  CHECK(mentions(
      refusal(withUrdfEdit(dir, "</robot>", deep + "</robot>"), "robot.urdf", Line("<a>"), "<a>"),
      "nested at most 32 deep"));
  const std::string mesh =
      withUrdfEdit(dir, "<sphere radius=\"0.06\"/>", "<mesh filename=\"../../../../etc/passwd\"/>");
  CHECK(mentions(refusal(mesh, "robot.urdf", Line("etc/passwd"), "<mesh filename"),
                 "inside the URDF's folder tree"));
  const std::string zero = withUrdfEdit(dir, "<mass value=\"0.4\"/>", "<mass value=\"0\"/>");
  refusal(zero, "robot.urdf", Line("<mass value=\"0\"/>"), "<mass");
}

TEST_CASE("URDF: robot-model errors name the line of the element") {
  TempDir dir("urdf-line");
  const std::string axis = withUrdfEdit(dir, "<axis xyz=\"0 1 0\"/>", "<axis xyz=\"1 0 0\"/>");
  CHECK(mentions(refusal(axis, "robot.urdf", Line("<axis xyz=\"1 0 0\"/>"), "wheel_fl_joint"),
                 "axle along +y"));
}

TEST_CASE("a datasheet whose gearbox would output more than it takes is refused by run") {
  TempDir dir("efficiency");
  const std::string sc = scenarioWith(dir, robotUrdf());
  dir.write("motor.yaml", replaced(slurp("urdf/motors/pololu_37d_12v_50to1.yaml"),
                                   "stall_torque_kgcm: 21 ", "stall_torque_kgcm: 70 "));
  CHECK(mentions(refusal(sc, "motor.yaml", 0, "gearbox efficiency"), "(0, 1]"));
  dir.write("motor.yaml", replaced(slurp("urdf/motors/pololu_37d_12v_50to1.yaml"),
                                   "no_load_speed_rpm: 200", "no_load_speed_rpm: 1e-300"));
  CHECK(mentions(refusal(sc, "motor.yaml", Line("no_load_speed_rpm: 1e-300"), "no_load_speed_rpm"),
                 "rpm"));
}
