// The contact-physics backend: the same commanded profile, wheel controllers and motor models as
// the analytic backend, driving the URDF robot in Bullet; the motion comes out of wheel-floor
// contact. The energy ledger's robot side is measured from the contact impulses and slip
// velocities, not taken as a residual.
#pragma once

#include "sim/run_config.h"
#include "sim/run_result.h"

namespace amr {

BackendResult runPhysics(const RunConfig& cfg);

}  // namespace amr
