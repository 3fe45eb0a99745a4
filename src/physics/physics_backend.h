// The contact-physics backend: the closed loop (sim/closed_loop.h) on the URDF robot in Bullet
// (physics/bullet_robot.h); the motion comes out of wheel-floor contact. The energy ledger's robot
// side is measured from the contact impulses and slip velocities, not taken as a residual.
// No Bullet type crosses this header.
#pragma once

#include "sim/closed_loop.h"
#include "sim/run_config.h"
#include "sim/run_result.h"

namespace amr {

BackendResult runPhysics(const RunConfig& cfg, const StepObserver& observe = nullptr);

}  // namespace amr
