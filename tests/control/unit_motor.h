// A motor of numbers worked by hand for the control tests: Ra = 1 Ω, Ke = 1 V·s/rad, no gearbox
// loss and no friction (so Kt = Ke, i_ff = τ_ff/Ke and τm = J).
#pragma once

#include "motor/dc_motor.h"

namespace amr::test {

inline MotorParams unitMotor() {
  MotorParams m;
  m.Ra_ohm = 1.0;
  m.Ke_V_s_per_rad = 1.0;
  m.efficiency = 1.0;
  m.friction_torque_Nm = 0.0;
  return m;
}

}  // namespace amr::test
