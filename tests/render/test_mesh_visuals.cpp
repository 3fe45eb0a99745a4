// URDF mesh visuals: read with Assimp and drawn where a box of the same size would be; a missing
// visual mesh is drawn as a box (its link's collision bounds, else its inertia's) with a warning.
#include <catch2/catch.hpp>
#include <sstream>

#include "../io/temp_dir.h"
#include "common/input_error.h"
#include "io/embedded.h"
#include "model/robot_model.h"
#include "render/offscreen_renderer.h"
#include "unit_cube_stl.h"
#include "urdf/urdf_loader.h"

using namespace amr;

namespace {
// Per channel, of 255: the mesh and the box are the same top face under the same light, but the
// mesh's triangulated normals and supersampled edges shade it a little differently.
constexpr int kSameShade = 8;

std::string withChassisMesh(const std::string& file) {
  std::string u = readText(AMRTWIN_SOURCE_DIR "/urdf/amr_skid4.urdf").text;
  return test::replaced(u, "<geometry><box size=\"0.36 0.20 0.10\"/></geometry>\n      <material",
                        "<geometry><mesh filename=\"" + file +
                            "\" scale=\"0.36 0.20 0.10\"/></geometry>\n      <material");
}
}  // namespace

TEST_CASE("a mesh chassis is drawn where the box chassis is") {
  test::TempDir dir("mesh");
  dir.write("cube.stl", test::unitCubeStl());
  const std::string path = dir.write("robot.urdf", withChassisMesh("cube.stl"));
  const RobotModel box = buildRobotModel(
      loadUrdf(readText(AMRTWIN_SOURCE_DIR "/urdf/amr_skid4.urdf").text, "box.urdf"));
  const RobotModel meshed = buildRobotModel(loadUrdf(readText(path).text, path));
  OffscreenRenderer r;
  const Camera cam = topDownFraming({-0.5, -0.5}, {0.5, 0.5}, 200, 200, 0.0);
  Scene a, b;
  a.robot = &box;
  b.robot = &meshed;
  a.robots = b.robots = {{0.0, 0.0, 0.0, {}}};
  const Image ia = r.render(a, cam), ib = r.render(b, cam);
  double x, y;
  REQUIRE(cam.project({0.1, 0.05, 0.14}, x, y));
  for (int c = 0; c < 3; ++c)
    CHECK(std::abs(int(ia.at(int(x), int(y))[c]) - int(ib.at(int(x), int(y))[c])) <= kSameShade);
  REQUIRE(cam.project({0.0, 0.45, 0.0}, x, y));  // the floor beside the robot is floor in both
  for (int c = 0; c < 3; ++c)
    CHECK(std::abs(int(ia.at(int(x), int(y))[c]) - int(ib.at(int(x), int(y))[c])) <= kSameShade);
}

namespace {
// The chassis' box visual (0.36 x 0.20 x 0.10 m at z 0.03) and the default robot drawn with it.
void checkDrawnAsTheBox(const RobotDescription& d) {
  const LinkDesc& base = *d.link("base_link");
  REQUIRE(base.visuals.size() == 1);
  const Shape& v = base.visuals[0];
  CHECK(v.type == ShapeType::Box);
  CHECK(v.box_size_m.x() == Approx(0.36).epsilon(1e-5));  // the URDF's inertia to 6 digits
  CHECK(v.box_size_m.y() == Approx(0.20).epsilon(1e-5));
  CHECK(v.box_size_m.z() == Approx(0.10).epsilon(1e-5));
  CHECK(v.origin.p.isApprox(Eigen::Vector3d(0, 0, 0.03)));
  CHECK(std::abs(v.origin.q.angularDistance(Eigen::Quaterniond::Identity())) < 1e-9);
  const RobotModel box = buildRobotModel(
      loadUrdf(readText(AMRTWIN_SOURCE_DIR "/urdf/amr_skid4.urdf").text, "box.urdf"));
  const RobotModel stand_in = buildRobotModel(d);
  OffscreenRenderer r;
  const Camera cam = topDownFraming({-0.5, -0.5}, {0.5, 0.5}, 200, 200, 0.0);
  Scene a, b;
  a.robot = &box;
  b.robot = &stand_in;
  a.robots = b.robots = {{0.0, 0.0, 0.0, {}}};
  const Image ia = r.render(a, cam), ib = r.render(b, cam);
  double x, y;
  REQUIRE(cam.project({0.1, 0.05, 0.08}, x, y));  // on the chassis' top
  for (int c = 0; c < 3; ++c) CHECK(ia.at(int(x), int(y))[c] == ib.at(int(x), int(y))[c]);
}
}  // namespace

TEST_CASE(
    "a missing visual mesh, or a package:// one without its package, is drawn as its link's "
    "collision bounding box, with its line") {
  test::TempDir dir("mesh_missing");
  for (const std::string file : {"nope.stl", "package://amr/meshes/chassis.stl"}) {
    const std::string path = dir.write("robot.urdf", withChassisMesh(file));
    const RobotDescription d = loadUrdf(readText(path).text, path);
    REQUIRE(d.warnings.size() == 1);
    CHECK(d.warnings[0].find("line 24") != std::string::npos);  // the chassis <mesh> element
    CHECK(d.warnings[0].find(file) != std::string::npos);
    CHECK(d.warnings[0].find("drawn as the bounding box of its collision geometry, 0.36 x 0.2 x "
                             "0.1 m") != std::string::npos);
    checkDrawnAsTheBox(d);
  }
}

TEST_CASE("a missing visual mesh on a link without collision is drawn as the box of its inertia") {
  // base_link's inertia is the solid box 0.36 x 0.20 x 0.10 m of 6.4 kg: x² = 6·(Iyy + Izz − Ixx)/m
  // = 6·(0.0744533 + 0.0904533 − 0.0266667)/6.4 = 0.1296 m², and so on.
  test::TempDir dir("mesh_inertia");
  const std::string path =
      dir.write("robot.urdf",
                test::replaced(withChassisMesh("nope.stl"),
                               "    <collision>\n      <origin xyz=\"0 0 0.03\" rpy=\"0 0 0\"/>\n"
                               "      <geometry><box size=\"0.36 0.20 0.10\"/></geometry>\n"
                               "    </collision>\n",
                               ""));
  const RobotDescription d = loadUrdf(readText(path).text, path);
  REQUIRE(d.warnings.size() == 1);
  CHECK(d.warnings[0].find("drawn as the solid box of its mass and principal moments of inertia "
                           "(no collision), 0.36 x 0.2 x 0.1 m") != std::string::npos);
  checkDrawnAsTheBox(d);
}
