// The checks a resolved run must pass before any work is done: every link's friction pair with the
// floor, the soft wheel contact able to carry the robot, the time step against the run's fastest
// dynamics, every motion long enough for the steps to sample it, and the work against the stated
// bounds. The scenario loader runs them with the YAML lines as the sites; a sweep runs them again
// for each case, whose values change the profile and the robot.
#pragma once

#include "common/input_error.h"
#include "config/run_config.h"

namespace amr {

// The wheel's static deflection m·g/(4k) on its soft contact, at most this fraction of its radius:
// the wheel then rolls on a radius short by about the deflection, so every distance the physics
// drives differs from the models' by that fraction (default contact: 0.2 mm, 0.3 % of 60 mm; at
// k = 100 N/m the chassis sat on the floor and drove 0.53 m of a 4 m square).
constexpr double kMaxStaticDeflection = 0.05;
// The contact's damping ratio c/(2·√(k·m/4)), at most this: far over critical the contact is a
// dashpot whose load split follows the wheels' vertical speeds (measured on the default robot:
// ζ = 11 ended 0.6 mm from the goal, ζ = 112 ended 0.17 m off, ζ = 1100 0.80 m and 0.76 rad off).
constexpr double kMaxContactDampingRatio = 20;

// Where each checked quantity was set: YAML lines for a scenario, the swept value for a case.
struct RunCheckSites {
  InputLocation dt, log_interval, leg_limits, turn_limits, contact_stiffness, contact_damping,
      floor_friction;
  bool dt_default = false;  // the file does not set sim.dt_s: the default is meant
};

// Throws InputError at the site of the first value that fails. `allow_large`: the work bounds are
// limits::kLargeWorkFactor times larger (--allow-large).
void checkRun(const RunConfig& run, const RunCheckSites& at, bool allow_large);

}  // namespace amr
