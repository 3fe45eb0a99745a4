#include <catch2/catch.hpp>

#include "io/embedded.h"
#include "model/robot_model.h"
#include "urdf/urdf_loader.h"

using namespace amr;

namespace {
// The hand value of Iz is written with its terms to 6 significant digits.
constexpr double kSixDigits = 1e-6;
}  // namespace

TEST_CASE("the default URDF lumps to the documented robot") {
  const TextFile f = readText(AMRTWIN_SOURCE_DIR "/urdf/amr_skid4.urdf");
  const RobotModel m = buildRobotModel(loadUrdf(f.text, f.name));
  CHECK(m.mass_kg == Approx(8.0));
  // Iz: chassis 6.4(0.36² + 0.20²)/12 = 0.0904533; each wheel 0.000413333 + 0.4(0.10² + 0.14²).
  CHECK(m.Iz_kgm2 ==
        Approx(0.0904533 + 4 * (0.000413333 + 0.4 * (0.01 + 0.0196))).epsilon(kSixDigits));
  CHECK(m.wheel_radius_m == Approx(0.06));
  CHECK(m.track_m == Approx(0.28));
  CHECK(m.wheelbase_m == Approx(0.20));
  CHECK(m.wheel_spin_inertia_kgm2 == Approx(0.00072));
  CHECK(m.wheel_contact.lateral_friction == Approx(0.5));
  CHECK(m.wheel_contact.rolling_friction_m == Approx(0.0009));
  CHECK(m.wheels[kFrontLeft].p_B_m.y() > 0);
  CHECK(m.wheels[kRearRight].p_B_m.x() < 0);
}

TEST_CASE("the embedded copy is the repository's file") {
  CHECK(readText("<embedded>/urdf/amr_skid4.urdf").text ==
        readText(AMRTWIN_SOURCE_DIR "/urdf/amr_skid4.urdf").text);
}
