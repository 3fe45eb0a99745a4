// The contact-physics backend: the closed loop (loop/closed_loop.h) on the URDF robot in Bullet
// (physics/bullet_robot.h); the motion comes out of wheel-floor contact. The energy ledger's robot
// side is measured from the contact impulses and slip velocities, not taken as a residual.
// No Bullet type crosses this header.
#pragma once

#include <memory>

#include "config/run_config.h"
#include "loop/closed_loop.h"
#include "loop/plant.h"
#include "results/run_result.h"

namespace amr {

// The plant runPhysics drives: the robot of `cfg` in Bullet (its gravity, dt, floor, contact and
// solver settings, start pose, rotor inertia and drive), placed at cfg.start with its wheels
// touching the floor and not yet settled (runPhysics settles it under the controllers for
// physics.settle_s). For stepping it with motor torques of one's own; cfg is not validated here.
std::unique_ptr<Plant> makeBulletPlant(const RunConfig& cfg);

// How the closed loop drives that plant: the scenario's feed-forward variant, slip targets with
// the extended one, soft contacts settled for physics.settle_s.
LoopSetup physicsSetup(const RunConfig& cfg);

BackendResult runPhysics(const RunConfig& cfg, const StepObserver& observe = nullptr);

}  // namespace amr
