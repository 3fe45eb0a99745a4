// amrtwin's diff_drive_controller.yaml against the controller's own parameter definition
// (tests/data/ros2_controllers/diff_drive_controller_parameter.yaml, copied from ros2_controllers):
// every parameter it writes is one the controller declares, with the declared type as ROS 2 reads
// a YAML scalar (a double must not read as an integer) and within the declared validation; the
// parameters the controller refuses to configure without are there; the controller manager is
// told the controller's type. No physics: the skidpad figures are given.
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>

#include "report/diff_drive_yaml.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {

const YAML::Node& definition() {
  static const YAML::Node d = YAML::LoadFile(
      AMRTWIN_SOURCE_DIR "/tests/data/ros2_controllers/diff_drive_controller_parameter.yaml");
  return d;
}

bool readsAsInteger(const std::string& s) {
  char* end = nullptr;
  std::strtoll(s.c_str(), &end, 10);
  return !s.empty() && *end == '\0';
}

bool readsAsDouble(const std::string& s, double& x) {
  char* end = nullptr;
  x = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0';
}

// The value against the declaration's numeric validation (gt<>, gt_eq_or_nan<>, lt_eq_or_nan<>).
void checkValidation(const std::string& name, double x, const YAML::Node& validation) {
  if (!validation) return;
  for (const auto& rule : validation) {
    const std::string kind = rule.first.as<std::string>();
    if (kind.find("not_empty") != std::string::npos) continue;
    const double bound = rule.second[0].as<double>();
    INFO(name << " = " << x << ", rule " << kind << " " << bound);
    if (kind.rfind("gt<>") != std::string::npos && kind.find("gt_eq") == std::string::npos)
      CHECK(x > bound);
    else if (kind.find("gt_eq") != std::string::npos)
      CHECK(x >= bound);
    else if (kind.find("lt_eq") != std::string::npos)
      CHECK(x <= bound);
    else
      FAIL("a validation rule this test does not know: " << kind);
  }
}

// Every leaf of `written` (under `path`) against the declaration at the same path; returns the
// number of parameters checked.
int checkAgainstDefinition(const YAML::Node& written, const YAML::Node& declared,
                           const std::string& path) {
  int n = 0;
  for (const auto& entry : written) {
    const std::string key = entry.first.as<std::string>(), name = path + key;
    INFO("parameter " << name);
    const YAML::Node decl = declared[key];
    REQUIRE(decl.IsDefined());  // a name the controller does not declare
    if (entry.second.IsMap()) {
      n += checkAgainstDefinition(entry.second, decl, name + ".");
      continue;
    }
    REQUIRE(decl["type"]);
    const std::string type = decl["type"].as<std::string>();
    const YAML::Node& v = entry.second;
    if (type == "string_array") {
      REQUIRE(v.IsSequence());
      if (decl["validation"] && decl["validation"]["not_empty<>"]) CHECK(v.size() > 0);
      for (const auto& item : v) CHECK(item.IsScalar());
    } else {
      REQUIRE(v.IsScalar());
      const std::string s = v.Scalar();
      if (type == "double") {
        double x = 0;
        CHECK_FALSE(readsAsInteger(s));
        REQUIRE(readsAsDouble(s, x));
        checkValidation(name, x, decl["validation"]);
      } else if (type == "int") {
        CHECK(readsAsInteger(s));
      } else if (type == "bool") {
        CHECK((s == "true" || s == "false"));
      } else {
        CHECK(type == "string");
      }
    }
    ++n;
  }
  return n;
}

SkidpadResult skidpad(const RunConfig& c, bool in_place_usable) {
  SkidpadResult r;
  r.contact_law = "circle";
  r.track_m = c.robot.track_m;
  r.wheel_radius_m = c.robot.wheel_radius_m;
  SkidpadCircle in_place;
  in_place.w_cmd_rad_s = 1.0;
  in_place.steady = true;
  in_place.saturated = !in_place_usable;
  in_place.measured.track_ratio = 1.51;
  in_place.measured.w_rad_s = 1.0;  // it turned as commanded
  SkidpadCircle arc = in_place;
  arc.radius_m = 1.0;
  arc.saturated = false;
  r.circles = {in_place, arc};
  return r;
}

Feasibility feasibility() {
  Feasibility f;
  f.max_scale = 2.0;
  f.limits_at_max = {0.6, 1.0, 5.4, 12.0};
  return f;
}

}  // namespace

TEST_CASE("diff_drive_controller.yaml: names, types and validation as the controller declares") {
  const RunConfig c = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml").run;
  const YAML::Node y =
      YAML::Load(diffDriveYaml(skidpad(c, true), c.robot, feasibility(), {"square_sharp_corners"}));
  const YAML::Node params = y[kDiffDriveControllerName]["ros__parameters"];
  REQUIRE(params.IsMap());
  const int n = checkAgainstDefinition(params, definition()["diff_drive_controller"], "");
  CHECK(n == 17);  // wheel names 2, separation and radius 2, multipliers 3, frames 2, limits 8
  // What on_configure refuses to start without, and what this robot has.
  CHECK(params["left_wheel_names"][0].as<std::string>() == c.robot.wheels[kFrontLeft].joint);
  CHECK(params["left_wheel_names"][1].as<std::string>() == c.robot.wheels[kRearLeft].joint);
  CHECK(params["right_wheel_names"][0].as<std::string>() == c.robot.wheels[kFrontRight].joint);
  CHECK(params["right_wheel_names"][1].as<std::string>() == c.robot.wheels[kRearRight].joint);
  CHECK(params["wheel_separation"].as<double>() == Approx(c.robot.track_m));
  CHECK(params["wheel_separation_multiplier"].as<double>() == Approx(1.51));
  CHECK(params["base_frame_id"].as<std::string>() == c.robot.description.root_link);
  CHECK(params["linear"]["x"]["max_velocity"].as<double>() == Approx(0.6));
  CHECK(params["angular"]["z"]["max_deceleration"].as<double>() == Approx(-12.0));
  const YAML::Node cm = y["controller_manager"]["ros__parameters"][kDiffDriveControllerName];
  REQUIRE(cm.IsMap());
  CHECK(cm["type"].as<std::string>() == "diff_drive_controller/DiffDriveController");
}

TEST_CASE("diff_drive_controller.yaml: no separation multiplier from a saturated in-place circle") {
  const RunConfig c = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml").run;
  const std::string text =
      diffDriveYaml(skidpad(c, false), c.robot, feasibility(), {"square_sharp_corners"});
  const YAML::Node params = YAML::Load(text)[kDiffDriveControllerName]["ros__parameters"];
  CHECK_FALSE(params["wheel_separation_multiplier"]);
  CHECK(text.find("the in-place circle was saturated") != std::string::npos);
  checkAgainstDefinition(params, definition()["diff_drive_controller"], "");
}

TEST_CASE("diff_drive_controller.yaml: limits rounded down, never past the one measured") {
  const RunConfig c = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml").run;
  Feasibility f = feasibility();
  // %.6g gives 1.40792 and 7.60272: each above the limit measured.
  f.limits_at_max = {0.6076769, 1.407915, 7.602716, 12.15359};
  f.bound_by = "the floor's friction";
  const std::string text = diffDriveYaml(skidpad(c, true), c.robot, f, {"square_sharp_corners"});
  const YAML::Node params = YAML::Load(text)[kDiffDriveControllerName]["ros__parameters"];
  CHECK(params["linear"]["x"]["max_acceleration"].as<std::string>() == "1.40791");
  CHECK(params["linear"]["x"]["max_deceleration"].as<std::string>() == "-1.40791");
  CHECK(params["angular"]["z"]["max_velocity"].as<std::string>() == "7.60271");
  CHECK(params["angular"]["z"]["min_velocity"].as<std::string>() == "-7.60271");
  CHECK(params["linear"]["x"]["max_velocity"].as<std::string>() == "0.607676");
  CHECK(text.find("Above it: the floor's friction") != std::string::npos);
  checkAgainstDefinition(params, definition()["diff_drive_controller"], "");
}

TEST_CASE("diff_drive_controller.yaml: no limits when nothing passes, and why") {
  const RunConfig c = loadScenario(AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml").run;
  Feasibility f;
  f.max_scale = 0;
  f.bound_by = "contact physics (goal_missed at every scale down to 0.05 x)";
  const std::string text = diffDriveYaml(skidpad(c, true), c.robot, f, {"square_sharp_corners"});
  const YAML::Node params = YAML::Load(text)[kDiffDriveControllerName]["ros__parameters"];
  CHECK_FALSE(params["linear"]);
  CHECK_FALSE(params["angular"]);
  CHECK(text.find("No velocity or acceleration limits: contact physics (goal_missed") !=
        std::string::npos);
}
