// Wheel-speed PI gains derived from the motor and the inertia its loop drives, for scenarios that
// give none (controller.Kp_V_per_rad_s / Ki_V_per_rad), so that another motor or robot needs no
// hand-tuned gains. The rule (PI pole cancellation, then a bandwidth factor):
//   plant, voltage to wheel speed (La/Ra ≪ the loop: neglected):
//     ω(s)/V(s) = (1/Ke) / (τm·s + 1),   τm = J·Ra/(Kt·Ke)   the mechanical time constant,
//   PI V = Kp·e + Ki·∫e dt with its zero on the plant's pole, Kp/Ki = τm, leaves the open loop
//     Kp/(Ke·τm·s): a first-order closed loop of time constant τcl = Ke·τm/Kp.
//   Choosing τcl = τm/n:   Kp = n·Ke,   Ki = Kp/τm = n·Kt·Ke²/(J·Ra).
// J is the inertia one motor's loop drives: the lighter of the body's mass and yaw inertia as one
// wheel feels it (m·R²/4, Iz·R²/L²), plus the wheel's spin and reflected rotor inertia, for each
// wheel the motor drives (per side: both wheels of the side and the one rotor, twice a wheel's).
#pragma once

#include "analytic/dynamics.h"
#include "control/wheel_controller.h"
#include "model/drive_topology.h"
#include "motor/dc_motor.h"

namespace amr {

// n: the closed speed loop is this many times faster than the motor alone on its load. 4 keeps
// the loop well inside the voltage headroom the feed-forward leaves (the error voltage n·Ke·e is
// n times the back-EMF of the speed error), and gives the default robot Kp = 2.2 V·s/rad,
// Ki = 27.6 V/rad, near the hand-tuned 2.0 and 20 of the paper's experiments.
constexpr double kSpeedLoopBandwidthFactor = 4.0;

// [kg·m²] the inertia at one motor's output shaft its speed loop drives (see above).
double motorLoopInertia_kgm2(const AnalyticParams& a, DriveTopology drive);
// [s] τm = J·Ra/(Kt·Ke).
double mechanicalTimeConstant_s(const MotorParams& m, double J_kgm2);
// Kp = n·Ke, Ki = Kp/τm.
ControllerGains derivedGains(const MotorParams& m, double J_kgm2);

}  // namespace amr
