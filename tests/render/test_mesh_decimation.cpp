// The video's lighter mesh copies (render/mesh_decimation.h): at most the budget's triangles, on
// the original's surface to about a cube's size, wound as the original, the same every time. The
// truth is a geometric one the clustering does not compute: a finely cut unit sphere, wound
// outwards, whose copy must stay a closed outward surface of about the sphere's area.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "render/mesh_decimation.h"

using namespace amr;

namespace {

constexpr double kPi = 3.14159265358979323846;
// The copy's vertices are means of the original's in a cube, so inside the (convex) sphere and no
// deeper than a cube's sag: at 300 triangles (~150 vertices 0.3 rad apart) the mean of a cap of
// that size lies (0.3/2)²/2 ≈ 1 % in; 5 % allows cubes that straddle two caps.
constexpr double kMaxSag = 0.05;
// Its area against the sphere's 4π: no more (every vertex inside the sphere), and no less than
// the sag allows: vertices up to kMaxSag inside scale the area by (1 - kMaxSag)², and the
// polyhedron of ~150 vertices has up to kPolyhedronDeficit less than its sphere's (a regular one
// of 150 vertices, 1.5 %; twice that for the clustering's uneven spacing).
constexpr double kPolyhedronDeficit = 0.03;

// A UV sphere of radius 1, `rings` × 2·`rings` quads, each triangle wound outwards.
TriangleMesh sphere(int rings) {
  TriangleMesh m;
  const auto at = [&](int i, int j) {
    const double th = kPi * i / rings, ph = kPi * j / rings;
    return Eigen::Vector3f(float(std::sin(th) * std::cos(ph)), float(std::sin(th) * std::sin(ph)),
                           float(std::cos(th)));
  };
  const auto tri = [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                       const Eigen::Vector3f& c) {
    const Eigen::Vector3f n = (b - a).cross(c - a);
    if (n.norm() < 1e-9f) return;  // the poles' slivers
    for (const auto* p : {&a, &b, &c}) {
      m.positions.push_back(*p);
      m.normals.push_back(n.normalized());
    }
  };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < 2 * rings; ++j) {
      tri(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      tri(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

}  // namespace

TEST_CASE("a decimated sphere keeps its surface and winding within the budget", "[render]") {
  const TriangleMesh full = sphere(60);  // ~14 000 triangles
  REQUIRE(full.positions.size() / 3 > 10000);
  const std::size_t budget = 300;
  const TriangleMesh lite = decimatedMesh(full, budget);
  const std::size_t n = lite.positions.size() / 3;
  CHECK(n <= budget);
  CHECK(n >= budget / 2);  // the finest grid that fits, not a coarse one
  double area = 0;
  for (std::size_t t = 0; t < n; ++t) {
    const Eigen::Vector3d a = lite.positions[3 * t].cast<double>(),
                          b = lite.positions[3 * t + 1].cast<double>(),
                          c = lite.positions[3 * t + 2].cast<double>();
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    area += 0.5 * cross.norm();
    const Eigen::Vector3d centre = (a + b + c) / 3;
    CHECK(cross.dot(centre) > 0);  // wound outwards, as the original
    CHECK(lite.normals[3 * t].cast<double>().dot(cross.normalized()) == Approx(1).margin(1e-5));
    for (const Eigen::Vector3d* p : {&a, &b, &c}) {
      CHECK(p->norm() <= 1 + 1e-6);
      CHECK(p->norm() >= 1 - kMaxSag);
    }
  }
  CHECK(area <= 4 * kPi);
  CHECK(area >= (1 - kMaxSag) * (1 - kMaxSag) * (1 - kPolyhedronDeficit) * 4 * kPi);
  const TriangleMesh again = decimatedMesh(full, budget);  // deterministic
  CHECK(again.positions == lite.positions);
}

TEST_CASE("a mesh within the budget is kept as it is", "[render]") {
  const TriangleMesh m = sphere(8);
  const TriangleMesh same = decimatedMesh(m, m.positions.size() / 3);
  CHECK(same.positions == m.positions);
  CHECK(same.normals == m.normals);
  CHECK_THROWS_AS(decimatedMesh(m, 0), std::invalid_argument);
}
