// DC gearmotor, eqs (12)-(13), referred to the output shaft (the wheel axle).
//   (13)  V = Ra·i + La·di/dt + Ke·ω
//   (12)  τ = Kt·i, extended with gearbox efficiency and brush/gear friction:
//         τ = η·Ke·i − τf·sgn(ω)   when the motor drives the load (i·ω >= 0),
//         τ = (Ke/η)·i − τf·sgn(ω) when the load drives the motor (regeneration, i·ω < 0),
//   so the gearbox loses power in both directions. Kt = η·Ke is the datasheet's torque constant.
// sgn is regularised over |ω| < friction_speed_eps so the friction torque is continuous at rest.
#pragma once

namespace amr {

struct MotorParams {
  double Ra_ohm = 2.18;               // armature (terminal) resistance
  double La_H = 1.0e-3;               // armature inductance (assumed: not on the datasheet)
  double Ke_V_s_per_rad = 0.552;      // back-EMF constant at the output shaft
  double efficiency = 0.705;          // η, gearbox efficiency = Kt/Ke
  double friction_torque_Nm = 0.078;  // τf, no-load friction at the output shaft = Kt·I0
  double rotor_inertia_kgm2 = 0.0;    // rotor inertia reflected to the output (ratio² · J_rotor)
  double friction_speed_eps_rad_s = 0.01;  // regularisation width of sgn(ω)

  double Kt_Nm_per_A() const { return efficiency * Ke_V_s_per_rad; }
};

// What the motor driver (H-bridge) allows: the supply bounds |V|, the driver may bound |i|.
struct DriverLimits {
  double supply_V = 12.0;
  double current_limit_A = 1e300;  // "none" unless the scenario sets one
};

// The torque law above with its constants computed once (η·Ke, Ke/η, 1/ε): it is evaluated
// several times a step.
class TorqueLaw {
 public:
  explicit TorqueLaw(const MotorParams& p);
  // Regularised sign of ω, in [−1, 1].
  double frictionSign(double omega_rad_s) const;
  // Output torque [N·m] at current i [A] and shaft speed ω [rad/s].
  double torque(double i_A, double omega_rad_s) const;
  // The current [A] that produces output torque τ at speed ω (the law inverted).
  double current(double torque_Nm, double omega_rad_s) const;

 private:
  double k_drive_, k_regen_;  // η·Ke, Ke/η  [N·m/A]
  double tau_f_, inv_eps_;
};

inline double motorTorque(const MotorParams& p, double i_A, double omega_rad_s) {
  return TorqueLaw(p).torque(i_A, omega_rad_s);
}
inline double currentForTorque(const MotorParams& p, double torque_Nm, double omega_rad_s) {
  return TorqueLaw(p).current(torque_Nm, omega_rad_s);
}

// The exact solution of (13) over one step with V and ω held constant:
//   i(t) = i_ss + (i0 − i_ss)·exp(−t·Ra/La),  i_ss = (V − Ke·ω)/Ra.
// Explicit Euler is unstable here: La/Ra ≈ 0.46 ms is below a 1 ms physics step.
class MotorIntegrator {
 public:
  MotorIntegrator(const MotorParams& p, double dt_s);

  struct Step {
    double i_end_A;     // current at the end of the step
    double i_mean_A;    // (1/dt)∫i dt: the current the torque and charge use over the step
    double i2_mean_A2;  // (1/dt)∫i² dt: for the copper loss Ra·i², exact
    double torque_Nm;   // output torque over the step, from i_mean
  };
  Step step(double i0_A, double V, double omega_rad_s) const;
  const MotorParams& params() const { return p_; }
  const TorqueLaw& law() const { return law_; }

 private:
  MotorParams p_;
  TorqueLaw law_;
  double dt_;
  double decay_;  // exp(−dt·Ra/La)
  double f1_;     // (τe/dt)·(1 − decay): weight of (i0 − i_ss) in the mean current
  double f2_;     // (τe/(2dt))·(1 − decay²): weight of (i0 − i_ss)² in the mean square
};

struct VoltageCommand {
  double V = 0;  // what the driver applies
  bool voltage_saturated = false;
  bool current_limited = false;
};

// Clamps a requested voltage to the supply and to the window that keeps the steady-state current
// within the driver's limit at the present speed.
VoltageCommand limitVoltage(const MotorParams& p, const DriverLimits& d, double V_request,
                            double omega_rad_s);

}  // namespace amr
