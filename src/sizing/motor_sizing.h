// Motor sizing before the run: the torque and speed each motor must give, in the four cases that
// load a skid-steer's drive, against what the motor gives at the supply voltage.
//
// Demand (the extended model's inverse dynamics (16)-(21) with its contact law's closed forms,
// analytic/dynamics.h; side torques split over the motors of the side, model/drive_topology.h:
// a per-side motor gives its side's whole torque at the wheels' speed):
//   in-place turn: v = 0 at the profile's peak in-place yaw rate and yaw acceleration: the
//                  sliding moment μs·m·g·a·√(a²+b²)/b (circle), Iz_eff·dω/dt, rolling and
//                  viscous; wheel speed ω·b_eff/R;
//   acceleration:  the profile's peak speed and peak acceleration, ω = 0;
//   grade:         the peak speed held on the slope (only on a sloped floor);
//   top speed:     driving (v ≠ 0), the commanded v and ω of the fastest wheel, held steady
//                  (on a smooth route: a corner's arc).
// Every case faces uphill on a sloped floor (the worst heading: a route may face any way). The
// peaks are those the commanded profile reaches, not the limits: a 90° turn at α_max may never
// reach ω_max, and a motor is not undersized for a speed the route never asks.
//
// Supply (dc_motor.h, the driving branch of the torque law): at a wheel speed ω the motor gives
// at most τ(ω) = η·Ke·i_max − τf with i_max = min((V − Ke·ω)/Ra, current limit); a torque τ
// holds at most the speed ω(τ) = (V − Ra·i(τ))/Ke, i(τ) = (τ + τf)/(η·Ke). Stall torque and
// no-load speed at V are τ(0) and ω(0).
#pragma once

#include <string>
#include <vector>

#include "config/run_config.h"

namespace amr {

enum class SizingCase { InPlaceTurn, Acceleration, Grade, TopSpeed };
const char* sizingCaseName(SizingCase c);  // "in-place turn", ...

struct SizingPoint {
  SizingCase kind;
  double v_m_s = 0, w_rad_s = 0, dv_m_s2 = 0, dw_rad_s2 = 0;  // the commanded motion
  double torque_needed_Nm = 0;       // [N·m] per motor, at its output shaft (the worst side)
  double speed_needed_rad_s = 0;     // [rad/s] that motor's speed
  double torque_available_Nm = 0;    // [N·m] τ(speed needed)
  double speed_available_rad_s = 0;  // [rad/s] ω(torque needed); 0 if beyond the stall torque
  bool ok = true;                    // torque needed <= torque available
};

struct MotorSizing {
  double supply_V = 0;             // [V] the voltage the motors are sized at
  double current_limit_A = 0;      // [A] the driver's, if any (1e300: none)
  int motors = 4;                  // how many motors drive the robot (robot.drive)
  int wheels_per_motor = 1;        // wheels one motor drives
  double stall_torque_Nm = 0;      // [N·m] at the supply, τ(0)
  double no_load_speed_rad_s = 0;  // [rad/s] at the supply, ω(0)
  std::vector<SizingPoint> cases;

  bool undersized() const;
};

// The voltage the sizing check assumes: the driver's supply (one place, so that a battery model
// can give its nominal voltage here).
double sizingSupply_V(const RunConfig& cfg);

MotorSizing sizeMotors(const RunConfig& cfg);

// The undersized cases, one line each with needed and available figures (N·m, rad/s and rpm),
// and what to do; empty when the motor suffices.
std::string sizingReport(const MotorSizing& s, const std::string& scenario,
                         const std::string& motor_file);

}  // namespace amr
