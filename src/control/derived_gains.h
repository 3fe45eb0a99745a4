// Wheel-speed PI gains derived from the motor and the inertia its loop drives, for scenarios that
// give none (controller.Kp_V_per_rad_s / Ki_V_per_rad), so that another motor or robot needs no
// hand-tuned gains (docs/control.md: the design and what was measured).
//   plant, voltage to wheel speed (La/Ra ≪ the loop: neglected):
//     ω(s)/V(s) = (1/Ke) / (τm·s + 1),   τm = J·Ra/(Kt·Ke)   the mechanical time constant.
// J changes with the contact. A wheel that sticks to the floor drives its share of the chassis,
// J_stick: the lighter of the body's mass and yaw inertia as one wheel feels it (m·R²/4,
// Iz·R²/L²), plus the wheel's spin and reflected rotor inertia; one that slips drives only its
// spin and rotor, J_slip (on urdf/husky_like.urdf with a 48 V maxon a wheel: 0.074 against
// 0.414 kg·m², a loop gain 5.6 x higher slipping). Both times the wheels a motor drives (per
// side: both wheels of the side and the one rotor, twice a wheel's).
//   PI V = Kp·e + Ki·∫e dt with its zero on the sticking plant's pole, Kp/Ki = τm(J_stick),
//   leaves a first-order closed loop of time constant τcl = Ke·τm/Kp there; τcl = τm/n gives
//     Kp = n·Ke,   Ki = Kp/τm(J_stick) = n·Kt·Ke²/(J_stick·Ra).
//   Slipping, the zero lies below the plant's pole and the loop crosses over
//   τm(J_stick)/τm(J_slip) times faster; what bounds it there is the sampling: the voltage is
//   held over the run's step dt (zero-order hold), and at the Nyquist frequency, where the
//   sampled loop's phase is −180°, its gain is
//     |L(−1)| = (Kp + Ki·dt/2)·(1 − a)/(Ke·(1 + a)),   a = exp(−dt/τm(J_slip)).
//   Kp is lowered, if need be, until |L(−1)| ≤ 1/kMinSpeedLoopGainMargin on the slipping plant.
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
// The slipping plant's gain margin at least this (6 dB): the loop stays stable if the wheel is
// twice as light, or the step twice as long, as designed for. The Husky-like robot's derived
// gains at dt = 1 ms have 14.9 dB slipping and 29.8 dB sticking, phase margins 91° and 88°.
constexpr double kMinSpeedLoopGainMargin = 2.0;

// [kg·m²] the inertia at one motor's output shaft its speed loop drives with its wheels sticking
// (the chassis' share, see above), and with them slipping (their spin and rotor alone).
double motorLoopInertia_kgm2(const AnalyticParams& a, DriveTopology drive);
double slippingLoopInertia_kgm2(const AnalyticParams& a, DriveTopology drive);
// [s] τm = J·Ra/(Kt·Ke).
double mechanicalTimeConstant_s(const MotorParams& m, double J_kgm2);
// The sampled loop's gain at the Nyquist frequency on the plant of inertia J at step dt_s:
// |L(−1)| above; its inverse is the gain margin.
double nyquistLoopGain(const MotorParams& m, const ControllerGains& g, double J_kgm2, double dt_s);
// Kp = n·Ke, Ki = Kp/τm(J_stick), Kp (and Ki with it) lowered to keep kMinSpeedLoopGainMargin
// on J_slip at dt_s.
ControllerGains derivedGains(const MotorParams& m, double J_stick_kgm2, double J_slip_kgm2,
                             double dt_s);

}  // namespace amr
