// The one resolver (scenario/scenario.h): a scenario file read into its spec and resolved, a sweep
// case and a calibration trial as the spec edited and resolved again. Fixtures inline.
#include <catch2/catch.hpp>
#include <fstream>
#include <iterator>

#include "../io/temp_dir.h"
#include "scenario/param_registry.h"
#include "scenario/scenario.h"
#include "sweep/sweep.h"

using namespace amr;
using Catch::Matchers::Contains;

namespace {

const std::string kUrdf = AMRTWIN_SOURCE_DIR "/urdf/amr_skid4.urdf";
const std::string kMotor = AMRTWIN_SOURCE_DIR "/urdf/motors/pololu_37d_12v_50to1.yaml";

// A smooth square; `robot_extra` and `controller` go into their sections as written.
std::string squareYaml(const std::string& urdf, const std::string& robot_extra,
                       const std::string& controller, double corner_radius_m = 0.111) {
  return "name: resolved\n"
         "robot: {urdf: " +
         urdf + ", motor: " + kMotor + robot_extra +
         "}\n"
         "route:\n"
         "  strategy: smooth\n"
         "  corner_radius_m: " +
         std::to_string(corner_radius_m) +
         "\n"
         "  waypoints_m: [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]\n"
         "limits: {v_max_m_s: 0.3, a_max_m_s2: 0.5, w_max_rad_s: 2.7, alpha_max_rad_s2: 6.0}\n"
         "controller: {" +
         controller + "}\n";
}

Scenario loaded(const std::string& yaml) {
  return loadScenarioText({AMRTWIN_SOURCE_DIR "/worlds/inline.yaml", yaml});
}

Scenario swept(const Scenario& base, const char* param, double value) {
  const std::vector<SweepAxis> axes{{sweepParam(param), {value}}};
  return applyCase(base, axes, sweepCases(axes).front());
}

const char* kGains = "Kp_V_per_rad_s: 2.0, Ki_V_per_rad: 20.0";

}  // namespace

TEST_CASE("resolve: a sweep case is the scenario with the swept value written in it") {
  const Scenario base = loaded(squareYaml(kUrdf, "", kGains));
  const Scenario written = loaded(squareYaml(kUrdf, ", payload_kg: 5", kGains));
  const Scenario sc = swept(base, "payload", 5);
  CHECK(sc.run.robot.mass_kg == written.run.robot.mass_kg);
  CHECK(sc.run.robot.mass_kg == Approx(base.run.robot.mass_kg + 5));
  CHECK(sc.run.robot.Iz_kgm2 == written.run.robot.Iz_kgm2);
  const AnalyticParams a = lumpedAnalytic(sc.run, Variant::Extended),
                       b = lumpedAnalytic(written.run, Variant::Extended);
  CHECK(a.m_kg == b.m_kg);
  CHECK(a.com_x_m == b.com_x_m);
  CHECK(a.wheel_inertia_kgm2 == b.wheel_inertia_kgm2);
  CHECK(sc.run.profile.duration() == written.run.profile.duration());
  CHECK(sc.run.driver.supply_V == written.run.driver.supply_V);
  CHECK(sc.run.name == "resolved#0");
}

TEST_CASE("resolve: a case keeps the controller's gains the scenario resolved to") {
  // No gains in the file: derived from the motor and the robot's inertia (derived_gains.h).
  const Scenario base = loaded(squareYaml(kUrdf, "", ""));
  REQUIRE(base.derived_defaults.size() == 3);  // the supply and both gains
  const Scenario heavy = swept(base, "payload", 20);
  CHECK(heavy.run.gains.Kp_V_per_rad_s == base.run.gains.Kp_V_per_rad_s);
  CHECK(heavy.run.gains.Ki_V_per_rad == base.run.gains.Ki_V_per_rad);
  // Loaded on its own, the heavier robot derives a slower integral gain: the case did not.
  const Scenario written = loaded(squareYaml(kUrdf, ", payload_kg: 20", ""));
  CHECK(written.run.gains.Ki_V_per_rad < base.run.gains.Ki_V_per_rad);
}

TEST_CASE("resolve: a fitted friction ratio is the fit's, not the robot file's gazebo mu1/mu2") {
  const test::TempDir dir("resolve_gazebo");
  std::string gz;
  for (const char* w : {"front_left", "rear_left", "front_right", "rear_right"})
    gz += std::string("<gazebo reference=\"") + w +
          "_wheel\"><mu1>0.9</mu1><mu2>0.6</mu2></gazebo>\n";
  std::ifstream in(AMRTWIN_SOURCE_DIR "/tests/urdf/massless_root.urdf");
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string urdf =
      dir.write("robot.urdf", test::replaced(xml, "</robot>", gz + "</robot>"));
  const Scenario base = loaded(squareYaml(urdf, "", kGains));
  REQUIRE(base.run.physics.contact_law == ContactLaw::Ellipse);  // from the robot file
  REQUIRE(base.run.physics.longitudinal_friction_ratio == Approx(1.5));

  ScenarioSpec trial = caseSpec(base);
  findParam("physics.longitudinal_friction_ratio")->assign(trial, 0.7);
  const Scenario fitted = resolve(trial);
  CHECK(fitted.run.physics.contact_law == ContactLaw::Ellipse);
  CHECK(fitted.run.physics.longitudinal_friction_ratio == 0.7);
  CHECK(lumpedAnalytic(fitted.run, Variant::Extended).longitudinal_friction_ratio == 0.7);
}

TEST_CASE("resolve: a refusal points at the file's line, a case's at the swept values") {
  // A corner radius the 1 m legs cannot hold (two corners of 0.6 m on a leg).
  CHECK_THROWS_WITH(loaded(squareYaml(kUrdf, "", kGains, 0.6)),
                    Contains("inline.yaml:") && Contains("a route the limits can drive"));
  const Scenario base = loaded(squareYaml(kUrdf, "", kGains));
  CHECK_THROWS_WITH(swept(base, "corner_radius", 0.6),
                    Contains("--values") && Contains("corner_radius_m = 0.6") &&
                        Contains("a route the swept limits can drive"));
}
