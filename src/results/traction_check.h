// Can the floor carry what a profile commands? The analytic backends drive a commanded profile on
// wheels whose floor they do not limit (the paper's model rolls without slip, and the extended
// model's Coulomb solution returns its best iterate when the demand exceeds the friction), so on a
// slippery floor they report a route that contact physics never drives. This check bounds the
// commanded motion by what Coulomb friction can give at all, whatever the wheels do:
//  - the force: the specific force the friction must supply, f = (dv/dt, v·ω) plus the slope's
//    pull g·sinθ along the floor, against μ·g·cosθ (along the wheels μ_long, across μ_lat: the
//    ellipse's ratio; the pyramid's is 1, so the check is the circle's for it);
//  - the yaw moment Iz·|dω/dt|: the wheels' forces give the body at most μ_long·m·g·cosθ·b about
//    its centre, reached when every wheel slides along its own axis (at a stand-still, a turn's
//    start); the skid's resistance moment only takes from it.
// The two share each wheel's μ·N (for forces along the wheels the set the four can give is
// exactly |F|/(μ m g) + |M|/(μ m g b) <= 1), so the demand is their sum: above 1 no wheel speeds
// of any motors can make the robot follow the profile.
#pragma once

#include "analytic/dynamics.h"
#include "analytic/kinematics.h"
#include "trajectory/profile.h"

namespace amr {

struct TractionCheck {
  double peak_demand = 0;        // the largest share of the floor's grip the profile asks [-]
  double peak_t_s = 0;           // when
  double first_excess_t_s = -1;  // the first time it asks more than the floor gives; -1: never
  Command first_excess;          // what it asked then
  bool exceeded() const { return first_excess_t_s >= 0; }
};

// The floor's grip as limits for one axis at a time: μ_long·g·cosθ on flat ground [m/s²] (less
// the slope's pull) and μ_long·m·g·cosθ·b/Iz [rad/s²].
struct TractionLimits {
  double accel_m_s2 = 0, yaw_accel_rad_s2 = 0;
};
TractionLimits tractionLimits(const AnalyticParams& p);

// The profile sampled at steps of at most dt_s within each of its pieces (every piece at least
// once), its heading integrated from `start` for the slope's pull.
TractionCheck checkTraction(const AnalyticParams& p, const Profile& profile, const Pose2& start,
                            double dt_s);

}  // namespace amr
