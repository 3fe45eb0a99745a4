// A twin built in code, with round numbers, for the core's tests: no URDF, no scenario file, so
// a test of the loop or the ledger can work its figures out by hand in a comment.
#pragma once

#include "config/run_config.h"

namespace amr::test {

// A 10 kg box on four 0.1 m wheels at (±0.2, ±0.25) m, its CoM at the wheel centres' midpoint.
// The motor: Ra 1 Ω, no inductance (the current is V−Ke·ω over Ra at once: i_end = i_mean), Ke
// 0.5 V·s/rad, a lossless gearbox without friction, so τ = 0.5·i both ways. The controller: P
// only (Kp 2 V per rad/s), no feed-forward torque, so V = Ke·ω* + 2·(ω* − ω). A 12 V ideal bus.
// The profile: 0.5 m/s for 0.1 s (ω* = 5 rad/s on every wheel), 10 steps of 10 ms, a log row
// every 5 steps.
inline RunConfig handTwin() {
  RunConfig c;
  RobotModel& r = c.robot;
  r.mass_kg = 10;
  r.Iz_kgm2 = 0.2;
  r.wheel_radius_m = 0.1;
  r.track_m = 0.5;
  r.wheelbase_m = 0.4;
  r.wheel_spin_inertia_kgm2 = 0.001;
  const double x[kWheels] = {0.2, -0.2, 0.2, -0.2}, y[kWheels] = {0.25, 0.25, -0.25, -0.25};
  for (int k = 0; k < kWheels; ++k) {
    r.wheels[k].p_B_m = {x[k], y[k], 0};
    r.wheels[k].radius_m = 0.1;
    r.wheels[k].mass_kg = 0.5;
  }
  c.motor.Ra_ohm = 1;
  c.motor.La_H = 0;
  c.motor.Ke_V_s_per_rad = 0.5;
  c.motor.efficiency = 1;
  c.motor.friction_torque_Nm = 0;
  c.driver.supply_V = 12;
  c.gains = {2.0, 0.0};
  c.use_feedforward = false;
  c.dt_s = 0.01;
  c.log_interval_s = 0.05;
  c.profile.append(0.1, 0.5, 0, 0, 0);
  return c;
}

}  // namespace amr::test
