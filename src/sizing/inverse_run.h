// What the paper's Simulink block does: a sampled commanded profile (t, v, ω) through the inverse
// dynamics (16)-(21) into side torques, then through the motor model into currents and voltages.
// Derivatives of sampled signals follow numpy.gradient: second-order central differences on a
// non-uniform grid inside, first-order one-sided at the two ends. Integrals use the trapezoid rule.
// The samples stream through: each row goes to a sink as soon as its neighbours are known, and
// only a few samples are held, however long the profile.
// The motors follow the drive topology (model/drive_topology.h) as the closed loop does: per wheel,
// two motors a side share the side torque, each at its wheel's speed; per side, one motor a side
// carries the whole side torque at the side's wheel speed. Rotor inertia is in the analytic
// parameters' wheel_inertia_kgm2 (lumpedAnalytic: a rotor a wheel, or half a side's rotor on each
// of its wheels), which the extended variant's inverse dynamics counts; the paper's has none.
#pragma once

#include <functional>
#include <vector>

#include "analytic/dynamics.h"
#include "model/drive_topology.h"
#include "motor/dc_motor.h"
#include "sizing/gradient_window.h"
#include "trajectory/profile.h"

namespace amr {

struct SampledProfile {
  std::vector<double> t_s, v_m_s, w_rad_s;  // strictly increasing t
  std::vector<double> dv_m_s2, dw_rad_s2;   // exact derivatives if known; else numpy.gradient
};

struct InverseRow {
  double t_s, v_m_s, w_rad_s, dv_m_s2, dw_rad_s2;
  InverseResult dyn;  // (16)-(21); tau_left/right are side totals
  double wheel_left_rad_s, wheel_right_rad_s;
  double current_left_A, current_right_A;  // per motor (motorsPerSide(drive) a side)
  double voltage_left_V, voltage_right_V;  // per motor, eq (13) with La·di/dt
  double bus_power_W;                      // Σ V·i over the motorCount(drive) motors
};

struct InverseTotals {
  DriveTopology drive = DriveTopology::PerWheel;  // the motors the block drove the profile with
  double duration_s = 0;
  double paper_integrated_torque_Nms = 0;  // ∫(|τl| + |τr|) dt
  double paper_current_figure_As = 0;      // ÷ the paper's torque constant
  double charge_Ah = 0, energy_Wh = 0;     // drawn from the battery (positive bus power)
  double peak_motor_current_A = 0, peak_motor_voltage_V = 0;  // of any one motor
  bool within_supply = true;                                  // |V| <= supply everywhere
  bool within_current_limit = true;          // |i| <= the driver's current limit everywhere
  double supply_V = 0, current_limit_A = 0;  // the driver's, what the peaks are judged against
};

using InverseRowSink = std::function<void(const InverseRow&)>;

// The block fed one sample at a time, t strictly increasing: every sample with its exact
// derivatives (add) or every one without (addSampled, derivatives by numpy.gradient).
class InverseStream {
 public:
  InverseStream(const AnalyticParams& p, const MotorParams& motor, const DriverLimits& driver,
                DriveTopology drive, double paper_torque_constant_Nm_per_A,
                InverseRowSink sink = {});
  void add(double t, double v, double w, double dv, double dw);
  void addSampled(double t, double v, double w);
  // Emits the rows still held and returns the totals.
  InverseTotals finish();

 private:
  void withCurrents(InverseRow r);  // derivatives known: currents, then wait for di/dt
  void emit(InverseRow& r, const GradientWindow<2>::Values& di);

  AnalyticParams p_;
  AnalyticCoeffs coeffs_;
  MotorParams m_;
  DriverLimits d_;
  double motors_per_side_;  // [-] 2 per wheel, 1 per side
  double paper_Kt_;
  InverseRowSink sink_;
  GradientWindow<2> dvw_, di_;        // of (v, ω), of (iL, iR)
  InverseRow sampled_{}, pending_{};  // the sample awaiting its derivative, the row awaiting di/dt
  InverseTotals T_;
  double t_first_ = 0, t_last_ = 0, prev_abs_tau_Nm_ = 0, prev_drawn_W_ = 0, drawn_J_ = 0;
  long rows_ = 0;
};

// A sampled profile through the block.
InverseTotals runInverse(const SampledProfile& profile, const AnalyticParams& p,
                         const MotorParams& motor, const DriverLimits& driver, DriveTopology drive,
                         double paper_torque_constant_Nm_per_A, const InverseRowSink& sink = {});

// A piecewise profile sampled every dt from 0 to its end, with its exact derivatives, through the
// block: the paper's figures for a run's commanded motion.
InverseTotals inverseOfProfile(const Profile& profile, double dt_s, const AnalyticParams& p,
                               const MotorParams& motor, const DriverLimits& driver,
                               DriveTopology drive, double paper_torque_constant_Nm_per_A);

}  // namespace amr
