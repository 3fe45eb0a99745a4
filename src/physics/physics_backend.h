// The contact-physics backend: the same commanded profile, wheel controllers and motor models as
// the analytic backend, driving the URDF robot in Bullet; the motion comes out of wheel-floor
// contact. The energy ledger's robot side is measured from the contact impulses and slip
// velocities, not taken as a residual.
#pragma once

#include <array>
#include <functional>

#include "sim/run_config.h"
#include "sim/run_result.h"

namespace amr {

// The state at the end of one profile step, for measurements the run's figures do not hold
// (the skidpad's steady circles, sim/skidpad.h).
struct PhysicsSample {
  double t_s;
  double v_m_s, v_lateral_m_s,
      w_rad_s;  // base-link origin in the body's axes (+x forward, +y left)
  // Per wheel: its speed, the motor torque at its axle and its motor's V·i over the step, a
  // per-side motor's torque and power split half to each wheel (sums over wheels hold).
  std::array<double, kWheels> wheel_speed_rad_s, motor_torque_Nm;  // [rad/s], [N·m]
  std::array<double, kWheels> electrical_W;                        // [W]
};
using PhysicsObserver = std::function<void(const PhysicsSample&)>;

BackendResult runPhysics(const RunConfig& cfg, const PhysicsObserver& observe = nullptr);

}  // namespace amr
