// Cameras framed to the robot and its paths: the robot's bounding radius by hand arithmetic, the
// framing distance's closed form, and an overview that holds every point and is as close as that.
#include <catch2/catch.hpp>
#include <cmath>

#include "render/camera.h"
#include "scenario/scenario.h"

using namespace amr;

namespace {
// The bounding radius is taken from the URDF's visuals, written to 2-3 digits and read as
// doubles: it is the hand value to rounding, far inside 1e-6.
constexpr double kUrdfArithmetic = 1e-6;
// The framing distance is a closed form inverted exactly: rounding only.
constexpr double kClosedForm = 1e-12;
// The overview is found by 40 halvings of the distance (to 1e-12 of it): the extreme point lands
// on the margin far closer than 1e-6 in NDC, and outside it by no more than rounding.
constexpr double kBisectionNdc = 1e-6;
constexpr double kRoundingNdc = 1e-9;
}  // namespace

TEST_CASE("the default robot's bounding radius: its wheels' outer corners") {
  const Scenario sc = loadScenario(kDefaultScenario);
  // The wheel visual, a cylinder r = 0.06, length 0.04 turned onto y, at (±0.10, ±0.14, 0): its
  // bounding box corner (0.16, 0.16, 0.06) reaches farther than the chassis box (0.18, 0.10,
  // 0.08) and the sphere collisions (|(0.10, 0.14)| + 0.06 = 0.232).
  CHECK(robotBoundingRadius(sc.run.robot.description) ==
        Approx(std::sqrt(0.16 * 0.16 + 0.16 * 0.16 + 0.06 * 0.06)).epsilon(kUrdfArithmetic));
}

TEST_CASE("a sphere at its framing distance spans the asked fraction of the image") {
  for (double aspect : {4.0 / 3.0, 0.5}) {
    const int w = static_cast<int>(480 * aspect), h = 480;
    const double r = 0.3, fill = 0.5;
    const double d = framingDistance(r, 45.0, aspect, fill);
    const Camera c = obliqueView({0, 0, 0}, d, w, h, 31.0, -130.0, 45.0);
    // The sphere's silhouette from d has angular radius asin(r/d), its image radius is
    // tan(asin(r/d))/tan(half) of the half-side along the narrower field of view.
    const double half_y = 22.5 * M_PI / 180,
                 half = std::min(half_y, std::atan(std::tan(half_y) * aspect));
    CHECK(std::tan(std::asin(r / d)) / std::tan(half) == Approx(fill).epsilon(kClosedForm));
    CHECK((c.eye_m - c.target_m).norm() == Approx(d).epsilon(kClosedForm));
  }
}

TEST_CASE("an overview holds every framed point, and closer it would not") {
  const std::vector<Eigen::Vector3d> pts = {{0, 0, 0},     {4.5, 0, 0},    {4.5, 4.8, 0},
                                            {0.8, 4.8, 0}, {-3.0, 1.0, 0}, {4.6, 4.9, 0.23}};
  const double margin = 0.08;
  const Camera c = obliqueFraming(pts, 640, 480, 31.0, -130.0, 45.0, margin);
  double worst = 0;  // the largest |NDC| coordinate of any point
  for (const auto& p : pts) {
    double x = 0, y = 0;
    REQUIRE(c.project(p, x, y));
    worst = std::max({worst, std::abs(2 * x / 640 - 1), std::abs(2 * y / 480 - 1)});
  }
  CHECK(worst <= 1 - margin + kRoundingNdc);
  CHECK(worst >= 1 - margin - kBisectionNdc);  // tight: one point sits on the margin
  // Every point in front of the camera, and inside its far plane.
  for (const auto& p : pts) CHECK((c.view() * p.homogeneous()).z() < -c.near_m);
  for (const auto& p : pts) CHECK((c.view() * p.homogeneous()).z() > -c.far_m);
}
