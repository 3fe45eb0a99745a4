// URDF trees as robot description packages export them (issue 12): each structure loads, or is
// refused with its line, and lumps to the figures worked out by hand in the comments.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "../io/temp_dir.h"
#include "../render/unit_cube_stl.h"
#include "common/input_error.h"
#include "io/embedded.h"
#include "loop/analytic_plant.h"
#include "model/robot_model.h"
#include "physics/physics_backend.h"
#include "scenario/scenario.h"
#include "urdf/urdf_loader.h"

using namespace amr;

namespace {

const std::string kDir = AMRTWIN_SOURCE_DIR "/tests/urdf/";

std::string text(const std::string& name) { return readText(kDir + name).text; }

RobotModel model(const std::string& xml, const std::string& path, const UrdfOptions& o = {}) {
  return buildRobotModel(loadUrdf(xml, path, o));
}

// A run configuration of robot `m` (the analytic parameters lumped from it), the rest defaults:
// g 9.81 m/s², dt 1 ms, start at the origin, no rotor inertia, a motor a wheel.
RunConfig configOf(const RobotModel& m) {
  RunConfig c;
  c.robot = m;
  return c;
}

bool mentions(const std::vector<std::string>& lines, const std::string& what) {
  for (const auto& l : lines)
    if (l.find(what) != std::string::npos) return true;
  return false;
}

// The refusal of loading `xml` (written as robot.urdf in `dir`).
InputError refusal(const test::TempDir& dir, const std::string& xml, const UrdfOptions& o = {}) {
  const std::string path = dir.write("robot.urdf", xml);
  try {
    loadUrdf(xml, path, o);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("accepted");
  throw;
}

// Lumped figures are sums of a few products of the file's decimals: 1e-6 relative is rounding.
constexpr double kHandArithmetic = 1e-6;
// [m] A value that is zero by symmetry, summed from terms of order 0.1 m: rounding only.
constexpr double kSymmetricZero_m = 1e-12;

}  // namespace

TEST_CASE("urdf: massless root frames (base_footprint, an empty base_link) load") {
  const RobotModel m = model(text("massless_root.urdf"), kDir + "massless_root.urdf");
  CHECK(m.description.root_link == "base_footprint");
  CHECK(m.mass_kg == Approx(14.0).epsilon(kHandArithmetic));  // chassis 10 + wheels 4 x 1
  // CoM in base_footprint: x = 10 * 0.05 / 14; z = (10 * (0.1 + 0.05) + 4 * 0.1) / 14 = 1.9 / 14.
  CHECK(m.com_B_m.x() == Approx(0.5 / 14).epsilon(kHandArithmetic));
  CHECK(m.com_B_m.z() == Approx(1.9 / 14).epsilon(kHandArithmetic));
  // Iz about the CoM: about the origin, chassis 0.2083333 + 10 * 0.05^2, wheels 4 * (0.00270833 +
  // 0.2^2 + 0.25^2); minus m * xc^2 (parallel axis back to the CoM).
  const double xc = 0.5 / 14;
  CHECK(m.Iz_kgm2 ==
        Approx(0.2083333 + 10 * 0.0025 + 4 * (0.00270833 + 0.04 + 0.0625) - 14 * xc * xc)
            .epsilon(kHandArithmetic));
  CHECK(m.track_m == Approx(0.5));
  CHECK(m.wheelbase_m == Approx(0.4));
  CHECK(m.wheel_radius_m == Approx(0.1));
  CHECK(m.wheel_spin_inertia_kgm2 == Approx(0.005));  // r^2/2 about the axle
  CHECK(m.wheels[kFrontLeft].joint == "front_left_wheel_joint");
  CHECK(m.wheels[kRearRight].joint == "rear_right_wheel_joint");
  CHECK(m.wheels[kFrontLeft].p_B_m.z() == Approx(0.1));  // the axle 0.1 m above base_footprint
  CHECK(mentions(m.description.notes, "merged into the body 'base_footprint'"));
  // Cylinder wheels become spheres of their radius, with a note.
  CHECK(mentions(m.description.notes, "cylinder collisions replaced by spheres"));
  for (const auto& w : m.wheels)
    CHECK(m.description.link(w.link)->collisions.at(0).type == ShapeType::Sphere);
  CHECK(m.warnings.empty());
  CHECK(m.description.warnings.empty());
}

TEST_CASE("urdf: wheels under fixed chains in rotated frames (axle -> hub -> tyre)") {
  const RobotModel m = model(text("fixed_chains.urdf"), kDir + "fixed_chains.urdf");
  // 8 body + 0.5 lidar + 0.1 rotor + 4 x (0.2 axle + 0.3 hub + 1.0 tyre).
  CHECK(m.mass_kg == Approx(14.6).epsilon(kHandArithmetic));
  // Spin inertia about the joint axis: the parts' moments about the axle (their ixx in the
  // mount's axes), 0.0001 + 0.0006 + 0.0032 - not the tyre's iyy 0.0017333.
  CHECK(m.wheel_spin_inertia_kgm2 == Approx(0.0039).epsilon(kHandArithmetic));
  // Track between the tyres' spheres: 0.2 + 0.05 + 0.01 + 0.01 = 0.27 each side.
  CHECK(m.track_m == Approx(0.54).epsilon(kHandArithmetic));
  CHECK(m.wheelbase_m == Approx(0.30).epsilon(kHandArithmetic));
  CHECK(m.wheel_radius_m == Approx(0.08));
  CHECK(m.wheels[kFrontLeft].joint == "wheel_fl_joint");
  CHECK(m.wheels[kFrontRight].joint == "wheel_fr_joint");  // its axis is the body's -y
  CHECK(m.wheels[kRearLeft].p_B_m.x() == Approx(-0.15));
  CHECK(m.wheels[kFrontLeft].mass_kg == Approx(1.5));
  // CoM: x = (0.5 * 0.1 + 0.1 * 0.1) / 14.6, y = 0 by symmetry.
  const double xc = 0.06 / 14.6;
  CHECK(m.com_B_m.x() == Approx(xc).epsilon(kHandArithmetic));
  CHECK(m.com_B_m.y() == Approx(0).margin(kSymmetricZero_m));
  // Iz about the origin: body 0.2; lidar 0.0005 + 0.5 * 0.1^2; rotor 0.0001 + 0.1 * 0.1^2; each
  // corner: axle 0.0002 + 0.2 (0.15^2 + 0.25^2), hub 0.0004 + 0.3 (0.15^2 + 0.26^2), tyre
  // 0.0017333 + 1.0 (0.15^2 + 0.27^2) (their izz is about the mount's z = the body's z); then
  // minus m * xc^2.
  const double corner = 0.0002 + 0.2 * (0.0225 + 0.0625) + 0.0004 + 0.3 * (0.0225 + 0.0676) +
                        0.0017333 + 1.0 * (0.0225 + 0.0729);
  CHECK(m.Iz_kgm2 == Approx(0.2 + 0.0005 + 0.005 + 0.0001 + 0.001 + 4 * corner - 14.6 * xc * xc)
                         .epsilon(kHandArithmetic));
  CHECK(mentions(m.description.notes, "joint 'lidar_spin'"));  // a continuous joint held fixed
  CHECK(mentions(m.description.notes, "merged into the wheel 'axle_fl': hub_fl, tyre_fl"));
  CHECK(m.description.links.size() == 5);  // the body and four wheels

  SECTION("the same wheels named in the scenario") {
    UrdfOptions o;
    o.wheel_joints = {"wheel_fl_joint", "wheel_rl_joint", "wheel_fr_joint", "wheel_rr_joint"};
    const RobotModel named = model(text("fixed_chains.urdf"), kDir + "fixed_chains.urdf", o);
    CHECK(named.Iz_kgm2 == m.Iz_kgm2);
    o.wheel_joints[3] = "lidar_spin";  // a movable joint with no round collision
    CHECK_THROWS_AS(model(text("fixed_chains.urdf"), kDir + "fixed_chains.urdf", o), InputError);
  }
}

TEST_CASE("urdf: three wheels are refused with the count and the joints found") {
  test::TempDir dir("urdf_three");
  const std::string xml = test::replaced(
      text("massless_root.urdf"),
      "<collision><origin rpy=\"1.5707963 0 0\"/><geometry><cylinder radius=\"0.1\" "
      "length=\"0.05\"/></geometry></collision>\n  </link>\n  <link name=\"rear_left_wheel\">",
      "</link>\n  <link name=\"rear_left_wheel\">");
  const InputError e = refusal(dir, xml);
  CHECK(std::string(e.what()).find("4 wheel joints") != std::string::npos);
  CHECK(std::string(e.what()).find("3 (rear_left_wheel_joint") != std::string::npos);
}

TEST_CASE("urdf: an off-diagonal chassis inertia loads and stays level in Bullet") {
  const RobotModel m = model(text("off_diagonal.urdf"), kDir + "off_diagonal.urdf");
  CHECK(m.mass_kg == Approx(24));
  // izz 2.0 (ixz does not enter the yaw moment) + 4 x (0.003 + 0.25^2 + 0.3^2).
  CHECK(m.Iz_kgm2 == Approx(2.0 + 4 * (0.003 + 0.0625 + 0.09)).epsilon(kHandArithmetic));
  const RunConfig c = configOf(m);
  const std::unique_ptr<Plant> robot = makeBulletPlant(c);
  for (int s = 0; s < 300; ++s) robot->step({0, 0, 0, 0});
  // Resting on four equal springs, the chassis is level: a base frame mistaken for the tensor's
  // principal axes would tilt it by their angle, atan(2 * 0.12 / (2.0 - 0.6)) / 2 = 4.9 deg.
  constexpr double kLevel_rad = 1e-4;  // the springs' unequal deflection is ~1e-7 m over 0.5 m
  const BodyState b = robot->body();
  CHECK(std::abs(b.R_FB(2, 0)) < kLevel_rad);
  CHECK(std::abs(b.R_FB(2, 1)) < kLevel_rad);
  CHECK(std::abs(b.R_FB(0, 1)) < kLevel_rad);
  // The CoM where the description puts it, 0.1 m above the axle at wheel radius.
  // [m] 1 mm: the contact springs' static deflection m·g/4k is 0.6 mm.
  constexpr double kRestHeight_m = 1e-3;
  CHECK(b.com_m.z() == Approx(0.2).margin(kRestHeight_m));
  // The analytic model's rigid wheels hold it there exactly: the same description read alike.
  CHECK(AnalyticPlant(c).body().com_m.z() == Approx(0.2).epsilon(kHandArithmetic));
  // Equal torques drive it straight: ixz couples pitch with roll, not with yaw.
  for (int s = 0; s < 1000; ++s) robot->step({0.5, 0.5, 0.5, 0.5});
  // [m/s] 0.5 N·m a wheel for 1 s: well past 0.1 m/s, so the straightness below means something.
  constexpr double kMoving_m_s = 0.1;
  // [rad, m] A yaw coupling from ixz would turn it by degrees; the symmetric solve leaves rounding.
  constexpr double kStraight = 1e-6;
  CHECK(robot->twist().v_m_s > kMoving_m_s);
  CHECK(std::abs(robot->pose().theta_rad) < kStraight);
  CHECK(std::abs(robot->pose().y_m) < kStraight);
}

TEST_CASE("urdf: package:// visuals with and without the package") {
  test::TempDir dir("urdf_pkg");
  std::filesystem::create_directories(dir.path("pkgs/testpkg/meshes"));
  std::filesystem::create_directories(dir.path("robot"));
  dir.write("pkgs/testpkg/meshes/cube.stl", test::unitCubeStl());
  const std::string xml = test::replaced(
      test::replaced(text("massless_root.urdf"),
                     "<visual><geometry><box size=\"0.4 0.3 0.1\"/></geometry></visual>",
                     "<visual><geometry><mesh filename=\"package://testpkg/meshes/cube.stl\" "
                     "scale=\"0.4 0.3 0.1\"/></geometry></visual>\n"
                     "    <visual><geometry><mesh filename=\"package://testpkg/meshes/lid.stl\"/>"
                     "</geometry></visual>"),
      "<link name=\"base_link\"/>",
      "<link name=\"base_link\"><visual><geometry><mesh "
      "filename=\"package://otherpkg/meshes/x.stl\"/></geometry></visual></link>");
  const std::string path = dir.write("robot/robot.urdf", xml);

  SECTION("without: every visual a warning naming its line, drawn as a box where it can be") {
    const RobotDescription d = loadUrdf(xml, path);
    CHECK(d.warnings.size() == 3);
    CHECK(mentions(d.warnings, "line 8: 'package://otherpkg/meshes/x.stl'"));
    CHECK(mentions(d.warnings, "package 'testpkg' not found"));
    // The empty base_link has nothing to draw; the chassis' two meshes are its collision box.
    CHECK(
        mentions(d.warnings, "link 'base_link' has no collision geometry and no mass: not drawn"));
    CHECK(mentions(d.warnings,
                   "link 'chassis_link' drawn as the bounding box of its collision "
                   "geometry, 0.4 x 0.3 x 0.1 m"));
    const std::vector<Shape>& v = d.link("base_footprint")->visuals;
    REQUIRE(v.size() == 2);
    for (const Shape& box : v) {
      CHECK(box.type == ShapeType::Box);
      CHECK(box.box_size_m.isApprox(Eigen::Vector3d(0.4, 0.3, 0.1)));
    }
  }
  SECTION("given: the mesh found, the missing file still a warning") {
    UrdfOptions o;
    o.package_paths = {{"testpkg", dir.path("pkgs/testpkg")}};
    const RobotDescription d = loadUrdf(xml, path, o);
    REQUIRE(d.link("base_footprint")->visuals.size() == 2);  // the mesh, and lid.stl's box
    CHECK(d.link("base_footprint")->visuals[0].mesh_file ==
          std::filesystem::weakly_canonical(dir.path("pkgs/testpkg/meshes/cube.stl")).string());
    CHECK(d.warnings.size() == 2);
    CHECK(mentions(d.warnings, "lid.stl': no such file"));
  }
  SECTION("found through ROS_PACKAGE_PATH and as an ancestor folder") {
    ::setenv("ROS_PACKAGE_PATH", dir.path("pkgs").c_str(), 1);
    CHECK(loadUrdf(xml, path).warnings.size() == 2);
    ::unsetenv("ROS_PACKAGE_PATH");
    std::filesystem::create_directories(dir.path("pkgs/testpkg/urdf"));
    const std::string inside = dir.write("pkgs/testpkg/urdf/robot.urdf", xml);
    CHECK(loadUrdf(xml, inside).warnings.size() == 2);
  }
  SECTION("collision meshes missing: every one in one refusal; a path out of the package refused") {
    const std::string bad = test::replaced(
        test::replaced(xml,
                       "<collision><geometry><box size=\"0.4 0.3 0.1\"/></geometry></collision>",
                       "<collision><geometry><mesh filename=\"package://testpkg/meshes/a.stl\"/>"
                       "</geometry></collision>\n    <collision><geometry><mesh "
                       "filename=\"package://testpkg/../../../../../../../../etc/passwd\"/></"
                       "geometry></collision>"),
        "</robot>", "</robot>\n");
    UrdfOptions o;
    o.package_paths = {{"testpkg", dir.path("pkgs/testpkg")}};
    const std::string p2 = dir.write("robot/bad.urdf", bad);
    try {
      loadUrdf(bad, p2, o);
      FAIL("accepted");
    } catch (const InputError& e) {
      const std::string what = e.what();
      CHECK(e.where().line == 21);
      CHECK(what.find("line 21: 'package://testpkg/meshes/a.stl': no such file") !=
            std::string::npos);
      CHECK(what.find("line 22: 'package://testpkg/../../../../../../../../etc/passwd': outside") !=
            std::string::npos);
    }
  }
}

TEST_CASE("urdf: a mesh collision on the body becomes its convex hull", "[assimp]") {
  test::TempDir dir("urdf_hull");
  dir.write("cube.stl", test::unitCubeStl());
  const std::string xml =
      test::replaced(text("massless_root.urdf"),
                     "<collision><geometry><box size=\"0.4 0.3 0.1\"/></geometry></collision>",
                     "<collision><geometry><mesh filename=\"cube.stl\" scale=\"0.4 0.3 0.1\"/>"
                     "</geometry></collision>");
  const std::string path = dir.write("robot.urdf", xml);
  const RobotModel m = model(xml, path);
  const Shape& hull = m.description.link("base_footprint")->collisions.at(0);
  REQUIRE(hull.type == ShapeType::Mesh);
  REQUIRE(hull.hull_points_m.size() == 8);  // the cube's corners, each once
  for (const auto& p : hull.hull_points_m) {
    CHECK(std::abs(p.x()) == Approx(0.2));
    CHECK(std::abs(p.y()) == Approx(0.15));
    CHECK(std::abs(p.z()) == Approx(0.05));
  }
  CHECK(mentions(m.description.notes, "'cube.stl' taken as the convex hull of its 8 vertices"));
  const std::unique_ptr<Plant> robot = makeBulletPlant(configOf(m));
  for (int s = 0; s < 300; ++s) robot->step({0, 0, 0, 0});
  // On its wheels, the hull 0.1 + 0.05 - 0.05 = 0.1 m clear of the floor: at rest.
  // [m/s] Settled on its springs after 0.3 s; a hull through the floor would be thrown up at
  // metres per second.
  constexpr double kAtRest_m_s = 1e-4;
  CHECK(robot->body().v_m_s.norm() < kAtRest_m_s);
}

TEST_CASE("urdf: xacro leftovers resolved as xacro would, the rest refused with its line") {
  test::TempDir dir("urdf_xacro");
  const std::string base = text("massless_root.urdf");
  const std::string chassis = "<origin xyz=\"0.05 0 0.05\" rpy=\"0 0 0\"/>";
  auto with = [&](const std::string& origin) { return test::replaced(base, chassis, origin); };
  ::unsetenv("AMRTWIN_TEST_CHASSIS_X");
  const std::string opt = with("<origin xyz=\"$(optenv AMRTWIN_TEST_CHASSIS_X 0.05) 0 0.05\"/>");
  const RobotModel m = model(opt, dir.write("robot.urdf", opt));
  CHECK(m.com_B_m.x() == Approx(0.5 / 14));  // the default, 0.05
  CHECK(mentions(m.description.notes,
                 "line 24: xacro's $(optenv AMRTWIN_TEST_CHASSIS_X 0.05) "
                 "resolved to '0.05'"));
  ::setenv("AMRTWIN_TEST_CHASSIS_X", "0.19", 1);
  CHECK(model(opt, dir.write("robot.urdf", opt)).com_B_m.x() == Approx(1.9 / 14));  // 10 * 0.19
  const std::string env = with("<origin xyz=\"$(env AMRTWIN_TEST_CHASSIS_X) 0 0.05\"/>");
  CHECK(model(env, dir.write("robot.urdf", env)).com_B_m.x() == Approx(1.9 / 14));
  ::unsetenv("AMRTWIN_TEST_CHASSIS_X");
  CHECK(refusal(dir, env).where().line == 24);  // $(env) of an unset variable
  for (const std::string left : {"${chassis_x}", "$(arg chassis_x)", "$(eval 0.1 * 0.5)"}) {
    const InputError e = refusal(dir, with("<origin xyz=\"" + left + " 0 0.05\"/>"));
    CHECK(e.where().line == 24);
    CHECK(std::string(e.what()).find("this URDF still holds xacro: expand it with xacro first") !=
          std::string::npos);
  }
  SECTION("$(find PKG) through the package folders") {
    std::filesystem::create_directories(dir.path("testpkg/meshes"));
    dir.write("testpkg/meshes/cube.stl", test::unitCubeStl());
    const std::string find =
        test::replaced(base, "<visual><geometry><box size=\"0.4 0.3 0.1\"/></geometry></visual>",
                       "<visual><geometry><mesh filename=\"$(find "
                       "testpkg)/meshes/cube.stl\"/></geometry></visual>");
    CHECK(refusal(dir, find).where().line == 19);  // no package folder given
    UrdfOptions o;
    o.package_paths = {{"testpkg", dir.path("testpkg")}};
    const RobotDescription d = loadUrdf(find, dir.write("robot.urdf", find), o);
    CHECK(d.link("base_footprint")->visuals.at(0).type == ShapeType::Mesh);
    CHECK(d.warnings.empty());
  }
}

TEST_CASE("urdf: gazebo mu1/mu2 when no <contact>, and <contact> stiffness and damping") {
  test::TempDir dir("urdf_gazebo");
  std::string gz;
  for (const std::string w : {"front_left", "rear_left"})
    gz +=
        "<gazebo reference=\"" + w + "_wheel\"><mu1>0.9</mu1><mu2>0.6</mu2><kp>1e7</kp></gazebo>\n";
  for (const std::string w : {"front_right", "rear_right"})
    gz +=
        "<gazebo reference=\"" + w + "_wheel\"><mu1 value=\"0.9\"/><mu2 value=\"0.6\"/></gazebo>\n";
  const std::string xml = test::replaced(text("massless_root.urdf"), "</robot>", gz + "</robot>");
  const std::string urdf = dir.write("robot.urdf", xml);
  const RobotModel m = model(xml, urdf);
  CHECK(m.wheel_contact.lateral_friction == Approx(0.6));             // mu2: across the wheel
  CHECK(m.wheel_contact.longitudinal_friction_ratio == Approx(1.5));  // mu1 / mu2
  CHECK(mentions(m.description.assumptions, "wheel rolling friction not given: 0 m assumed"));
  CHECK(mentions(m.description.notes, "gazebo <kp>/<kd> of front_left_wheel, rear_left_wheel"));

  const std::string motor = AMRTWIN_SOURCE_DIR "/urdf/motors/pololu_37d_12v_50to1.yaml";
  auto scenario = [&](const std::string& urdf_file, const std::string& physics) {
    return loadScenario(dir.write("s.yaml", "name: g\nrobot: {urdf: " + urdf_file +
                                                ", motor: " + motor +
                                                "}\nfloor: {}\nroute: "
                                                "{waypoints_m: [[0, 0], [1, 0]]}\n" +
                                                physics));
  };
  const Scenario s = scenario(urdf, "");
  CHECK(s.run.physics.contact_law == ContactLaw::Ellipse);  // the robot file's ratio
  CHECK(s.run.physics.longitudinal_friction_ratio == Approx(1.5));
  CHECK(lumpedAnalytic(s.run, s.run.variant).mu_s == Approx(0.6));  // times the floor's 1
  CHECK(scenario(urdf, "physics: {contact_law: circle}\n").run.physics.contact_law ==
        ContactLaw::Circle);

  const std::string contact =
      test::replaced(text("massless_root.urdf"), "<link name=\"front_left_wheel\">",
                     "<link name=\"front_left_wheel\"><contact><lateral_friction value=\"0.7\"/>"
                     "<stiffness value=\"200000\"/><damping value=\"1500\"/></contact>");
  std::string all = contact;
  for (const std::string w : {"rear_left", "front_right", "rear_right"})
    all = test::replaced(all, "<link name=\"" + w + "_wheel\">",
                         "<link name=\"" + w +
                             "_wheel\"><contact><lateral_friction value=\"0.7\"/>"
                             "<stiffness value=\"200000\"/><damping value=\"1500\"/></contact>");
  const Scenario k = scenario(dir.write("k.urdf", all), "");
  CHECK(k.run.physics.contact_stiffness_N_per_m == Approx(2e5));
  CHECK(k.run.physics.contact_damping_N_s_per_m == Approx(1500));
  CHECK(k.run.robot.wheel_contact.lateral_friction == Approx(0.7));
  CHECK(scenario(dir.path("k.urdf"), "physics: {contact_stiffness_N_per_m: 150000}\n")
            .run.physics.contact_stiffness_N_per_m == Approx(1.5e5));
}

TEST_CASE(
    "urdf: placeholder inertias and odd densities are warned of, a CoM off the wheels refused") {
  test::TempDir dir("urdf_plausible");
  // Eleven 0.1 kg links of 1 kg*m^2, as exports leave sensor frames: radius of gyration
  // sqrt(1 / 0.1) = 3.2 m on a 0.6 m robot; Iz rises from 0.636 to about 11.7 kg*m^2.
  std::string extra;
  for (int i = 0; i < 11; ++i) {
    const std::string n = "sensor_" + std::to_string(i);
    extra += "<link name=\"" + n +
             "\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1\" ixy=\"0\" "
             "ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n<joint name=\"" +
             n + "_joint\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"" + n +
             "\"/></joint>\n";
  }
  const std::string xml =
      test::replaced(text("massless_root.urdf"), "</robot>", extra + "</robot>");
  const RobotModel m = model(xml, dir.write("robot.urdf", xml));
  // [kg·m²] 11 links of 1 kg·m² on top of the robot's 0.636: more than 11 whatever the rest.
  constexpr double kElevenPlaceholders_kgm2 = 11.0;
  CHECK(m.Iz_kgm2 > kElevenPlaceholders_kgm2);
  CHECK(mentions(m.description.warnings, "link 'sensor_0': ixx = iyy = izz = 1 kg*m^2 on 0.1 kg"));
  CHECK(mentions(m.description.warnings, "link 'sensor_10'"));
  CHECK(mentions(m.warnings, "yaw inertia Iz"));  // 15x the plate of the footprint

  // A 20 kg mass 0.1 m ahead: CoM x = (20 * 0.1 + 10 * 0.05) / 34 = 0.074 m, inside a = 0.2 m.
  // Its inertia, 0.001 kg*m^2 on 20 kg, is a box of 2.4 cm: a density of 1.4e6 kg/m^3.
  const auto ballast = [&](const char* x) {
    return test::replaced(
        text("massless_root.urdf"), "</robot>",
        "<link name=\"ballast\"><inertial><mass value=\"20\"/><inertia ixx=\"0.001\" ixy=\"0\" "
        "ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/></inertial></link><joint name=\"b\" "
        "type=\"fixed\"><parent link=\"base_link\"/><child link=\"ballast\"/><origin xyz=\"" +
            std::string(x) + " 0 0\"/></joint></robot>");
  };
  const std::string heavy = ballast("0.1");
  const RobotModel h = model(heavy, dir.write("robot.urdf", heavy));
  CHECK(mentions(h.description.warnings, "link 'ballast': mass 20 kg and its inertia imply"));
  // 0.5 m ahead: CoM x = (20 * 0.5 + 10 * 0.05) / 34 = 0.309 m > a = 0.2 m: the robot tips over,
  // which no backend models: refused.
  const std::string tipping = ballast("0.5");
  try {
    model(tipping, dir.write("robot.urdf", tipping));
    FAIL("a robot whose centre of mass lies outside its wheels was accepted");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("outside it the robot tips over") != std::string::npos);
  }

  // Principal moments 0.01, 0.01, 0.021 break the triangle inequality by 5 %: loaded, warned.
  const std::string tri = test::replaced(text("massless_root.urdf"),
                                         "ixx=\"0.0833333\" ixy=\"0\" ixz=\"0\" iyy=\"0.1416667\" "
                                         "iyz=\"0\" izz=\"0.2083333\"",
                                         "ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" "
                                         "izz=\"0.21\"");
  CHECK(mentions(model(tri, dir.write("robot.urdf", tri)).description.warnings,
                 "break the triangle inequality"));
}

TEST_CASE("urdf: the default robot loads without a note or a warning") {
  const TextFile f = readText(AMRTWIN_SOURCE_DIR "/urdf/amr_skid4.urdf");
  const RobotModel m = model(f.text, f.name);
  CHECK(m.description.notes.empty());
  CHECK(m.description.warnings.empty());
  CHECK(m.warnings.empty());
}

TEST_CASE("urdf: the Husky-like export loads unedited given its package folder") {
  UrdfOptions o;
  o.package_paths = {{"husky_description", kDir + "husky_like/husky_description"}};
  const std::string path = kDir + "husky_like/husky_description/urdf/husky.urdf";
  const RobotModel m = model(readText(path).text, path, o);
  CHECK(m.mass_kg == Approx(46.034 + 4 * 2.637));
  CHECK(m.wheel_radius_m == Approx(0.1651));
  CHECK(m.track_m == Approx(0.5708));
  CHECK(m.wheelbase_m == Approx(0.512));
  CHECK(m.wheel_spin_inertia_kgm2 == Approx(0.04411));     // iyy: the joint axis is y here
  CHECK(m.wheel_contact.lateral_friction == Approx(1.0));  // gazebo mu2
  CHECK(m.description.warnings.empty());                   // every mesh found
  CHECK(m.warnings.empty());
  // Iz: inertial_link izz 2.0296 + 46.034 ((-0.00065 - xc)^2 + (-0.085 - yc)^2) + wheels
  // 4 x 0.02467 + 2.637 sum((x - xc)^2 + (y - yc)^2) = sum about the origin - m (xc^2 + yc^2).
  const double mass = 56.582, xc = 46.034 * -0.00065 / mass, yc = 46.034 * -0.085 / mass;
  const double about_origin = 2.0296 + 46.034 * (0.00065 * 0.00065 + 0.085 * 0.085) +
                              4 * (0.02467 + 2.637 * (0.256 * 0.256 + 0.2854 * 0.2854));
  CHECK(m.Iz_kgm2 == Approx(about_origin - mass * (xc * xc + yc * yc)).epsilon(kHandArithmetic));
}

TEST_CASE("urdf: a base CoM off the origin, on a slope, in both plants' body state") {
  // The default robot with its base link's CoM 4 cm ahead of the origin (inside a = 0.10 m), so
  // that the CoM's velocity holds the yaw rate's ω × r; its origin at axle height, R = 0.06 m.
  const TextFile f = readText(AMRTWIN_SOURCE_DIR "/urdf/amr_skid4.urdf");
  const std::string inertial =
      "<origin xyz=\"0 0 0.03\" rpy=\"0 0 0\"/>\n      <mass value=\"6.4\"/>";
  const RobotModel m =
      model(test::replaced(f.text, inertial, test::replaced(inertial, "0 0 0.03", "0.04 0 0.03")),
            f.name);
  RunConfig c;
  c.floor.grade_rad = 0.1;        // [rad] uphill along +x: level and height are the floor's
  c.variant = Variant::Extended;  // the variant that models a slope
  c.robot = m;
  const std::array<double, kWheels> turn{-0.5, -0.5, 0.5, 0.5};  // [N·m] left back, right ahead
  // [rad/s] Turning faster than 1 rad/s, ω × r is over 4 cm/s of the CoM's velocity.
  constexpr double kTurning_rad_s = 1.0;
  // [m] 1 mm: the contact springs' static deflection m·g/4k is 0.2 mm.
  constexpr double kRestHeight_m = 1e-3;
  // [rad] The body tilts on its contact springs under the load transfer, m·h/((2a)²·k) = 1.7e-4
  // rad per m/s² of the slope's g·sinθ and the spin's ω²·r (0.7 mrad measured): 5 mrad is seven
  // times that, and a twentieth of the grade that a body read in the world's frame would show.
  constexpr double kOnItsSprings_rad = 5e-3;
  // [rad] Rounding of a heading of a few radians.
  constexpr double kRounding_rad = 1e-12;
  for (const bool bullet : {false, true}) {
    INFO((bullet ? "Bullet" : "analytic") << " plant");
    const std::unique_ptr<Plant> p =
        bullet ? makeBulletPlant(c) : std::unique_ptr<Plant>(std::make_unique<AnalyticPlant>(c));
    for (int s = 0; s < 300; ++s) p->step({0, 0, 0, 0});
    for (int s = 0; s < 700; ++s) p->step(turn);
    const BodyState b0 = p->body();
    p->step(turn);
    const BodyState b1 = p->body();
    REQUIRE(std::abs(p->twist().w_rad_s) > kTurning_rad_s);
    CHECK(b1.com_m.z() == Approx(0.06 + 0.03).margin(kRestHeight_m));
    CHECK(std::abs(b1.R_FB(2, 0)) < kOnItsSprings_rad);
    CHECK(std::abs(b1.R_FB(2, 1)) < kOnItsSprings_rad);
    // The body's heading is the pose's.
    const double yaw = std::atan2(b1.R_FB(1, 0), b1.R_FB(0, 0));
    CHECK(std::abs(std::remainder(yaw - p->pose().theta_rad, 2 * M_PI)) < kRounding_rad);
    // The CoM moved over the step at its velocity, within the step's change of it (Bullet moves
    // it at the step's end velocity, the analytic model at its middle one); without ω × r it would
    // be off by ω·r, over 4 cm/s.
    const Eigen::Vector3d moved_m_s = (b1.com_m - b0.com_m) / c.dt_s;
    CHECK((moved_m_s - b1.v_m_s).norm() <= (b1.v_m_s - b0.v_m_s).norm());
  }
}
