// URDF mesh visuals: read with Assimp and drawn where a box of the same size would be; a missing
// mesh file is refused with its line.
#include <catch2/catch.hpp>
#include <sstream>

#include "../io/temp_dir.h"
#include "common/input_error.h"
#include "io/embedded.h"
#include "model/robot_model.h"
#include "render/offscreen_renderer.h"
#include "urdf/urdf_loader.h"

using namespace amr;

namespace {
// A unit cube centred on the origin, as ASCII STL: 12 triangles.
std::string unitCubeStl() {
  const double v[8][3] = {{-.5, -.5, -.5}, {.5, -.5, -.5}, {.5, .5, -.5}, {-.5, .5, -.5},
                          {-.5, -.5, .5},  {.5, -.5, .5},  {.5, .5, .5},  {-.5, .5, .5}};
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {1, 2, 6, 5}, {3, 0, 4, 7}};
  std::ostringstream s;
  s << "solid cube\n";
  for (const auto& q : quads)
    for (const auto& tri :
         {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      s << " facet normal 0 0 0\n  outer loop\n";
      for (int k : tri) s << "   vertex " << v[k][0] << " " << v[k][1] << " " << v[k][2] << "\n";
      s << "  endloop\n endfacet\n";
    }
  s << "endsolid cube\n";
  return s.str();
}

std::string withChassisMesh(const std::string& file) {
  std::string u = readText(AMRTWIN_SOURCE_DIR "/urdf/amr_skid4.urdf").text;
  return test::replaced(u, "<geometry><box size=\"0.36 0.20 0.10\"/></geometry>\n      <material",
                        "<geometry><mesh filename=\"" + file +
                            "\" scale=\"0.36 0.20 0.10\"/></geometry>\n      <material");
}
}  // namespace

TEST_CASE("a mesh chassis is drawn where the box chassis is") {
  test::TempDir dir("mesh");
  dir.write("cube.stl", unitCubeStl());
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
    CHECK(std::abs(int(ia.at(int(x), int(y))[c]) - int(ib.at(int(x), int(y))[c])) <= 8);
  REQUIRE(cam.project({0.0, 0.45, 0.0}, x, y));  // the floor beside the robot is floor in both
  for (int c = 0; c < 3; ++c)
    CHECK(std::abs(int(ia.at(int(x), int(y))[c]) - int(ib.at(int(x), int(y))[c])) <= 8);
}

TEST_CASE("a missing mesh file, or a package:// one, names its line") {
  test::TempDir dir("mesh_missing");
  for (const std::string file : {"nope.stl", "package://amr/meshes/chassis.stl"}) {
    const std::string path = dir.write("robot.urdf", withChassisMesh(file));
    try {
      loadUrdf(readText(path).text, path);
      FAIL("accepted " << file);
    } catch (const InputError& e) {
      CHECK(e.where().line == 24);  // the chassis <mesh> element
      CHECK(std::string(e.what()).find(file) != std::string::npos);
    }
  }
}
