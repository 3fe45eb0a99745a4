// The skidpad: the robot driven on steady circles (contact physics, the scenario's contact law)
// and measured as a diff-drive model sees it, beside the extended analytic model's prediction.
// Per circle: the yaw rate against the command, the sides' rim speeds, the effective track
// L_eff = (u_R − u_L)/ω (its ratio to the geometric track is ROS diff_drive_controller's
// wheel_separation_multiplier), the instantaneous centres of rotation of the two sides' contact
// lines (ICR-based skid-steer odometry: y_L = (v − u_L)/ω, y_R = (v − u_R)/ω across the robot,
// x = −v_y/ω along it), side torques, wheel and bus power, and the resistance moment
// b·(F_R − F_L), the sides' drive forces about the centre on the geometric half-track b.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "config/run_config.h"

namespace amr {

struct SkidpadOptions {
  std::vector<double> radii_m = {0.1, 0.2, 0.5, 1, 2, 5};  // arcs, left turns; in place is added
  double speed_m_s = 0.2;                                  // on every arc
  double in_place_yaw_rate_rad_s = 1.0;
  double accel_m_s2 = 0.5, yaw_accel_rad_s2 = 4.0;  // the ramps onto the circle
  double hold_s = 3.0;    // time on the circle: the steady window is found in it
  double window_s = 0.5;  // averaging window
};

// One circle's figures, measured or modelled. Side quantities are totals of the side's two wheels.
struct CircleFigures {
  double v_m_s = 0, v_lateral_m_s = 0, w_rad_s = 0;
  double u_left_m_s = 0, u_right_m_s = 0;  // rim speeds R·ω_wheel, side means
  double track_m = 0, track_ratio = 0;     // effective track and its ratio to 2b
  double icr_left_m = 0, icr_right_m = 0, icr_x_m = 0;
  double tau_left_Nm = 0, tau_right_Nm = 0;  // motor torques at the axles
  double wheel_power_W = 0, bus_power_W = 0;
  double resistance_moment_Nm = 0;
  // The model's: its per-wheel balances were met (SkidSolver converged); when not, the figures
  // are its best iterate and say nothing (the floor cannot give what the circle asks). Measured
  // figures: true.
  bool solved = true;
};

// Half the commanded yaw rate: a robot that turns slower than that on a steady circle is not
// described by a track ratio (the default robot's circles turn at 0.996-1.012 of the command; a
// floor of friction 1e-9 gives 6e-8).
constexpr double kMinYawFollowed = 0.5;

struct SkidpadCircle {
  double radius_m = 0;  // 0: in place
  double v_cmd_m_s = 0, w_cmd_rad_s = 0;
  bool steady = false;        // two successive windows agreed (kSteadyChange)
  bool saturated = false;     // a motor was at its voltage or current limit in the window
  double window_start_s = 0;  // the window measured, in the profile's time
  CircleFigures measured, model;

  // The robot turned at least kMinYawFollowed of the commanded yaw rate: else its wheels spun on
  // the floor (no grip, a stalled motor) and the figures divided by ω (the track, its ratio, the
  // ICRs) are the wheels' speeds over next to nothing.
  bool turned() const {
    return std::abs(measured.w_rad_s) >= kMinYawFollowed * std::abs(w_cmd_rad_s);
  }
  // Its measured figures describe the robot on the circle: steady, within the motors' reach and
  // turning (a saturated or unsettled window measures the motors' limit or a transient).
  bool usable() const { return steady && !saturated && turned(); }
  // Why it is not usable ("not steady", "saturated", "not turning", joined by ", "); "" when
  // usable.
  std::string whyNotUsable() const;
};

struct SkidpadResult {
  std::string contact_law;
  double track_m = 0, wheel_radius_m = 0, half_wheelbase_m = 0;
  std::vector<SkidpadCircle> circles;  // in place first, then the radii as given
};

// Steady state: successive windows whose means of ω, rim speeds and side torques differ by less
// than this fraction of their scale. The wheel loops settle within ~0.3 s; what remains is the
// soft contacts' ripple, far below it.
constexpr double kSteadyChange = 2e-3;

SkidpadResult runSkidpad(const RunConfig& base, const SkidpadOptions& o);

// The circle of `radius` (0: in place) as a run of the robot of `base`: its commanded profile, the
// ramps onto the circle and the hold (what motor sizing checks before the circles are driven).
RunConfig circleRun(const RunConfig& base, const SkidpadOptions& o, double radius);

// The extended model's steady figures on a circle at v, ω from its per-wheel quasi-static Coulomb
// solution on the robot's own wheel loads (SkidSolver: the rim speeds, the side slip and each
// wheel's axle torque, the side torques their sums, as physics' are), the bus power from the motor
// law at each motor's torque and speed. Under the pyramid law the torques are the inverse
// dynamics'.
CircleFigures modelCircle(const RunConfig& cfg, double v, double w);

}  // namespace amr
