// What a body and the floor give together where they touch: the pair's Coulomb coefficient and its
// rolling and spinning friction lengths, from the body's URDF <contact> and the floor's values.
// The rule is the one URDF <contact> values are written for (pybullet's): coefficients multiply,
// and each length is scaled by the other side's coefficient. It is stated here once, as amrtwin's
// physics: the analytic model lumps it (config/run_config.cpp), and an engine adapter hands its
// engine these pair values whatever that engine's own combination rule is
// (physics/bullet_robot.cpp).
#pragma once

#include "model/floor.h"
#include "model/robot_description.h"

namespace amr {

struct FloorContact {
  double friction = 0;             // [-] μ of the pair
  double rolling_friction_m = 0;   // [m] rolling resistance: a torque c·N against the roll
  double spinning_friction_m = 0;  // [m] a torque c·N against spin about the contact normal
};

inline FloorContact floorContact(const ContactParams& body, const FloorParams& floor) {
  return {body.lateral_friction * floor.lateral_friction,
          body.rolling_friction_m * floor.lateral_friction +
              floor.rolling_friction_m * body.lateral_friction,
          body.spinning_friction_m * floor.lateral_friction};
}

}  // namespace amr
