// The robot's closed shapes are wound counter-clockwise seen from outside, so the renderer may cull
// their far sides; and the floor painted under the drawing shows the square a pixel looks at.
#include <catch2/catch.hpp>

#include "../io/temp_dir.h"
#include "io/embedded.h"
#include "model/robot_model.h"
#include "render/camera.h"
#include "render/floor_checker.h"
#include "render/robot_triangles.h"
#include "urdf/urdf_loader.h"

using namespace amr;

namespace {
// A triangle's area vector against its vertices' normals: a pole of a sphere has zero-area
// triangles (their two vertices at the pole coincide), below this [m²].
constexpr double kDegenerateArea_m2 = 1e-12;

// The default robot with a sphere on its chassis: every kind of closed shape.
RobotModel robotWithSphere() {
  const std::string u =
      test::replaced(readText(AMRTWIN_SOURCE_DIR "/urdf/amr_skid4.urdf").text,
                     "<geometry><box size=\"0.36 0.20 0.10\"/></geometry>\n      <material",
                     "<geometry><box size=\"0.36 0.20 0.10\"/></geometry>\n      "
                     "<material name=\"white\"><color rgba=\"1 1 1 1\"/></material></visual>"
                     "<visual><geometry><sphere radius=\"0.05\"/></geometry>\n      <material");
  return buildRobotModel(loadUrdf(u, "sphere.urdf"));
}

// Counts the triangles wound against their vertices' (outward) normals.
int inward(const TriangleBatch& b) {
  int wrong = 0;
  const auto v = [&](std::uint32_t i) {
    return Eigen::Vector3d(b.xyz[3 * i], b.xyz[3 * i + 1], b.xyz[3 * i + 2]);
  };
  const auto n = [&](std::uint32_t i) {
    return Eigen::Vector3d(b.normal[3 * i], b.normal[3 * i + 1], b.normal[3 * i + 2]);
  };
  for (size_t t = 0; t + 2 < b.index.size(); t += 3) {
    const std::uint32_t i = b.index[t], j = b.index[t + 1], k = b.index[t + 2];
    const Eigen::Vector3d area = (v(j) - v(i)).cross(v(k) - v(i));
    if (area.norm() < kDegenerateArea_m2) continue;
    if (area.dot(n(i) + n(j) + n(k)) <= 0) ++wrong;
  }
  return wrong;
}
}  // namespace

TEST_CASE("boxes, cylinders and spheres are wound facing out, at every circle count") {
  const RobotModel robot = robotWithSphere();
  MeshCache meshes;
  for (int segments : {4, 16, kCircleSegments}) {
    TriangleBatch b;
    const RobotPose pose{0.3, -0.2, 0.7, {0.1, 0.2, 0.3, 0.4}};
    appendRobot(b, robot, pose, meshes, nullptr, segments);
    CHECK(b.mesh_index.empty());
    // A box: 12; a cylinder: 4 × segments; a sphere: 16 stacks × 2 × segments.
    CHECK(b.index.size() == 3u * (12 + 4 * 4 * segments + 32 * segments));
    CHECK(inward(b) == 0);
  }
  TriangleBatch b;
  CHECK_THROWS_AS(appendRobot(b, robot, {}, meshes, nullptr, 12), std::invalid_argument);
}

TEST_CASE("the painted floor shows the square a pixel looks at, and the background beyond") {
  Scene scene;
  scene.floor_centre_m = Eigen::Vector2d(0.1, 0.1);
  scene.floor_extent_m = 1.0;  // the square [-1, 1] m about the square holding the centre
  const FloorSquare sq = floorSquare(scene);
  CHECK(sq.lo_m.x() == Approx(-1.0));
  CHECK(sq.hi_m.x() == Approx(1.0));
  const int w = 160, h = 120;
  const Camera cam = obliqueView({0.1, 0.1, 0.0}, 2.0, w, h);
  const FloorChecker floor(cam.projection() * cam.view(), w, h, sq);
  std::vector<std::uint8_t> row(3 * w);
  int floor_px = 0, background_px = 0;
  const Eigen::Matrix4d inv = (cam.projection() * cam.view()).inverse();
  for (int gy = 0; gy < h; ++gy) {
    floor.row(gy, row.data());
    for (int x = 0; x < w; ++x) {
      // The ray through the pixel's centre from the near plane to the far one, met with z = 0.
      const double u = 2 * (x + 0.5) / w - 1, v = 2 * (gy + 0.5) / h - 1;
      const Eigen::Vector4d n = inv * Eigen::Vector4d(u, v, -1, 1),
                            f = inv * Eigen::Vector4d(u, v, 1, 1);
      const Eigen::Vector3d a = n.head<3>() / n[3], b = f.head<3>() / f[3];
      const std::uint8_t* got = &row[3 * x];
      const double s = a.z() / (a.z() - b.z());
      const Eigen::Vector3d p = a + s * (b - a);
      const bool on_floor = s >= 0 && s <= 1 && p.x() >= sq.lo_m.x() && p.x() < sq.hi_m.x() &&
                            p.y() >= sq.lo_m.y() && p.y() < sq.hi_m.y();
      // Pixels within a thousandth of a square of an edge may fall either side in floating point.
      const double fx = p.x() / kFloorTile_m - std::floor(p.x() / kFloorTile_m),
                   fy = p.y() / kFloorTile_m - std::floor(p.y() / kFloorTile_m);
      if (std::min({fx, 1 - fx, fy, 1 - fy}) < 1e-3) continue;
      const std::uint8_t* want = kBackgroundRgb;
      if (on_floor) {
        const long parity =
            static_cast<long>(std::floor(p.x() / kFloorTile_m) + std::floor(p.y() / kFloorTile_m));
        want = (parity % 2 != 0) ? kFloorDarkRgb : kFloorLightRgb;
      }
      (on_floor ? floor_px : background_px)++;
      CHECK(std::equal(want, want + 3, got));
    }
  }
  CHECK(floor_px > w * h / 3);        // the view looks down at the floor
  CHECK(background_px > w * h / 20);  // and past its far edge
}
