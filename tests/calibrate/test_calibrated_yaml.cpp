// calibrated.yaml: a scenario written again with fitted keys, loading from another folder with the
// values set (the new robot keys included) and the same files found. Milliseconds.
#include <catch2/catch.hpp>
#include <filesystem>

#include "../io/temp_dir.h"
#include "io/scenario_rewrite.h"
#include "scenario/scenario.h"

using namespace amr;

TEST_CASE("calibrate: a rewritten scenario loads from its folder with the fitted keys set",
          "[calibrate]") {
  const test::TempDir dir("calibrated-yaml");
  const std::string src = AMRTWIN_SOURCE_DIR "/worlds/square_sharp_corners.yaml";
  const std::string folder = dir.path("out/deeper");
  std::filesystem::create_directories(folder);
  const std::string text = rewrittenScenario(src,
                                             {{"physics.longitudinal_friction_ratio", "0.6"},
                                              {"physics.contact_law", "ellipse"},
                                              {"robot.wheel_radius_scale", "1.05"},
                                              {"robot.com_offset_x_m", "-0.01"},
                                              {"robot.motor_params.gear_efficiency", "0.65"}},
                                             folder, "fitted\nby a test");
  CHECK(text.rfind("# fitted\n# by a test\n", 0) == 0);
  const std::string path = folder + "/calibrated.yaml";
  std::ofstream(path) << text;
  const Scenario base = loadScenario(src), sc = loadScenario(path);
  CHECK(text.find("urdf: ../urdf/amr_skid4.urdf") == std::string::npos);  // rebased ...
  CHECK(std::filesystem::equivalent(sc.urdf_path, base.urdf_path));       // ... the same file
  CHECK(sc.run.physics.contact_law == ContactLaw::Ellipse);
  CHECK(sc.run.physics.longitudinal_friction_ratio == 0.6);
  CHECK(sc.run.robot.wheel_radius_m == Approx(1.05 * base.run.robot.wheel_radius_m).epsilon(1e-12));
  CHECK(sc.robot_adjustments.com_offset_x_m == -0.01);
  CHECK(sc.run.robot.com_B_m.x() < base.run.robot.com_B_m.x());
  CHECK(sc.run.motor.efficiency == 0.65);
  CHECK(sc.run.motor.Kt_Nm_per_A() == Approx(base.run.motor.Kt_Nm_per_A()).epsilon(1e-12));
  CHECK(sc.run.floor.lateral_friction == base.run.floor.lateral_friction);  // untouched
}

TEST_CASE("calibrate: an embedded scenario rewritten still names its embedded files",
          "[calibrate]") {
  const test::TempDir dir("calibrated-embedded");
  const std::string path = dir.write(
      "calibrated.yaml",
      rewrittenScenario(kDefaultScenario, {{"robot.payload_kg", "2.5"}}, dir.path(""), "embedded"));
  const Scenario base = loadScenario(kDefaultScenario), sc = loadScenario(path);
  CHECK(sc.urdf_path == base.urdf_path);
  CHECK(sc.run.robot.mass_kg == Approx(base.run.robot.mass_kg + 2.5).epsilon(1e-12));
}
