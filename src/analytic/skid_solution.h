// The quasi-static Coulomb solution of the four-wheel skid-steer on its own wheel loads: for a body
// twist (v, ω) and accelerations, the wheel rim speeds and the lateral velocity of the base at
// which the four friction forces (circle or ellipse, contact_law.h) supply what the body needs.
// Equivalently the body twist that minimises the dissipation Σ μN_i·|v_slip,i| for the rim
// speeds (a convex problem; its optimality conditions are ΣF = m·a, ΣM = I·dω/dt).
//
// Wheels at (±a, ±b) from the wheel-centre midpoint, in model/robot_model.h's order (front-left,
// rear-left, front-right, rear-right). The CoM at (c_x, c_y) from that midpoint and c_h above the
// floor. Normal loads: a rigid body on four equally stiff contacts, so the loads are a plane in
// the wheel positions, N_i = (m·g·cosθ/4)·(1 + p_x·x_i/a² + p_y·y_i/b²), with the centre of
// pressure p = c − c_h·e/(g·cosθ) where e is the specific force the friction supplies: the CoM's
// acceleration (forward, centripetal and yaw terms) less the slope's pull. A longitudinal
// acceleration moves load to the rear axle, a left turn to the right side, uphill to the rear.
//
// The drive decides the fourth and fifth equations:
//  - per_side: a side's two wheels chained, one rim speed (the chain carries their torque
//    difference);
//  - per_wheel: a motor a wheel, both of a side on one voltage from the side's controller: at one
//    voltage τ = Kt·(V − Ke·ω)/Ra − τf·sgn(ω), so the front and rear torques differ by
//    k_m·(ω_rear − ω_front), k_m = Kt·Ke/Ra, and the wheels turn at their own speeds. Each
//    wheel's torque is its friction force's R·F_x, its rolling resistance μr·R·N·sgn(ω) and its
//    bearing drag; a wheel the floor drives (torque against its speed) regenerates, where the
//    torque per current is Ke/η instead of η·Ke, and a wheel that stops is held by its motor's
//    friction τf. On a tight circle the inner side's front wheel brakes and the rear one stops:
//    without those terms the model there reversed it and gave a track 7-11 % too wide.
// The pyramid law sticks at the unicycle speeds (a = 0 slip along the wheel): v ∓ ω·b, v_y = 0.
// In a run the lateral velocity is the body's state (solve's lateral_dt_s): the friction supplies
// m·dv_y/dt as well, so on a clothoid the side slip builds up behind the turn as the chassis'
// does in physics (peaking ~0.2 s after the yaw rate on the smooth route). Taken as quasi-steady
// it was 55 % too large at the peak and jumped where the yaw acceleration changed sign; the
// per-wheel targets were then 40-70 % too far apart front to rear and the robot under-turned
// each 90° corner by 1.2°.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>

#include "analytic/dynamics.h"

namespace amr {

// The extended variant's wheel kinematics beyond the lumped track L_eff: the side rim speeds
// (means of a side's two wheels, what a side's speed controller measures) [m/s], the lateral
// velocity of the wheel-centre midpoint [m/s, +left] and each wheel's rim speed. Without
// accelerations and centripetal load, with equal loads it is L_eff exactly; in a yaw ramp the
// wheels must spin ahead of ω·b_eff for the friction to turn the robot, and on an arc the
// centripetal force takes friction from the turn (the chassis slips outwards; the sides'
// centres of rotation move in or out with a/b). Above some lateral acceleration no steady state
// exists (the robot spirals out): 9 % of μs·g for a = 0.2, b = 0.25 m at 2 rad/s, beyond 16 % for
// a = 0.10, b = 0.14 m (the rounded square's corners), found by continuation in v.
struct SideSlip {
  double u_left_m_s = 0, u_right_m_s = 0, v_lateral_m_s = 0;
  std::array<double, 4> u_wheel_m_s{};  // front-left, rear-left, front-right, rear-right
};
// Slip speeds [m/s] below which Coulomb's force direction is regularised (a stiff creep) in the
// wheel-speed targets: far below the slips of any turn (ω·a, 1 mm/s at 0.01 rad/s), far above the
// solve's rounding. It keeps the solution smooth where a wheel's slip passes zero (straight
// driving, the start of a turn).
constexpr double kSlipRegularisation_m_s = 1e-5;

// The unknowns and what the solution gives at them.
struct SkidSolution {
  SideSlip slip;                         // side means, lateral velocity, per-wheel rim speeds
  std::array<double, 4> Fx_N{}, Fy_N{};  // friction on the robot at each wheel, body axes
  std::array<double, 4> normal_N{};      // the wheel loads N_i
  double dissipation_W = 0;              // the friction's power Σ μN_i·|s_i| (circle)
  int iterations = 0;                    // Newton steps taken (0: the start solved it)
  bool converged = false;                // the balances met within kSkidTolerance
  double wheelTorque(int k, double R) const { return Fx_N[k] * R; }  // [N·m] at the axle
};

// Newton's stopping point: the residual's norm below this share of the friction budget Σμ·N_i.
// Newton converges quadratically near the root, so the answer is then right to rounding and
// smooth in the parameters (a fit's numeric derivatives see no iteration noise).
constexpr double kSkidTolerance = 1e-12;
// Where Newton stalls without descent below this share, it has met the balances to rounding: a
// wheel that rolls without sliding carries the creep's stiffness μN/ε (10⁶ N·s/m at ε = 10⁻⁵ m/s)
// into the Jacobian, which multiplies its speed's rounding (10⁻¹⁷ m/s) to residuals of 10⁻¹¹ N,
// just above kSkidTolerance; a demand beyond the friction stalls at shares of order one.
constexpr double kSkidRoundingFloor = 1e-9;

class SkidSolver {
 public:
  // eps_m_s: the slip speed over which Coulomb's force direction is regularised (0: exact, valid
  // while every wheel slides), in quadrature with the law's own p.slip_velocity_m_s
  // (analytic/slip_law.h: the same law, ε its v_s → 0 limit). quasi_static: drop the inertial terms
  // (the limit ω → 0 the lumped coefficients take), keeping the static loads.
  SkidSolver(const AnalyticParams& p, double eps_m_s, bool quasi_static = false);

  // Newton's method from the better of `guess` (e.g. the previous step's answer) and the
  // equal-load kinematics v ∓ ω·b_eff; the best iterate when the demand exceeds the friction.
  // heading_rad: in the floor's frame (the slope's pull and its load transfer).
  // lateral_dt_s > 0: the lateral velocity is the body's state, `guess` the answer that long ago,
  // and its change supplies m·dv_y/dt (backward Euler); 0: quasi-static, dv_y/dt = 0.
  SkidSolution solve(double v, double w, double dv_dt, double dw_dt, double heading_rad,
                     const SideSlip* guess, double lateral_dt_s = 0) const;

  // b_eff = (b² + k²a²)/b, k = μ_lat/μ_long: the sides' centres of rotation with equal loads
  // (b for the pyramid).
  double equalLoadHalfTrack() const { return b_eff_; }

  // Wheel k's torque at its axle over R [N] in solution s: its friction force, its rolling
  // resistance μr·N·sgn(ω) and its bearing drag, the motor's output torque over R that the
  // per_wheel rows balance (their `force`); a side's two sum to its motor's when chained.
  double axleForce(const SkidSolution& s, int k) const {
    const double u = s.slip.u_wheel_m_s[k];
    const double sg = std::clamp(u * inv_friction_eps_m_s_, -1.0, 1.0);
    return s.Fx_N[k] + mu_r_ * s.normal_N[k] * sg + bearing_N_s_m_ * u;
  }

 private:
  struct Eval;
  // What the body asks: its twist and accelerations, the slope's pull in body axes (gx, gy) and,
  // when the lateral velocity is a state, its previous value and 1/dt (0: quasi-static); the
  // regularisation μ_lat²·ε² of the friction's direction.
  struct Demand {
    double v, w, dv, dw, gx, gy, vy_prev, inv_dt, eps2;
  };
  using Vec5 = Eigen::Matrix<double, 5, 1>;
  // Newton from x with the line search; true when the balances are met (x, e: the best iterate).
  bool newton(Vec5& x, Eval& e, const Demand& d, int& iterations) const;
  // Newton from x, then a continuation in the regularisation from x where Newton fails; true
  // when the balances are met (x, e: the answer, or the better of the two best iterates).
  bool solveFrom(Vec5& x, Eval& e, const Demand& d, int& iterations) const;
  void evaluate(const double* x, const Demand& d, Eval& e) const;

  ContactLaw law_;
  double m_, Iz_, a_, b_, cx_, cy_, ch_;
  double N0_, gn_;            // m·g·cosθ/4 and g·cosθ
  double g_sin_, grade_dir_;  // g·sinθ, the uphill heading
  double mu_long2_, mu_lat2_, eps2_;
  bool chained_;
  double k_wheel_;  // k_m/R² [N·s/m]: per_wheel's torque difference per rim speed
  // per_wheel's wheel torques over R: τf/R [N], its sign's width in rim speed [m/s], μr, the
  // bearing drag per rim speed [N·s/m] and η², the regenerating wheel's force per drive force.
  double friction_N_, inv_friction_eps_m_s_, mu_r_, bearing_N_s_m_, regen_scale_;
  double inertia_;  // 1, or 0 when quasi-static
  double b_eff_;
  double budget_;  // Σμ·N_i [N], the residual's scale
};

// The wheel-speed targets: SkidSolver(p, kSlipRegularisation_m_s).solve(...).slip, warm-started
// from `guess`.
SideSlip sideSlip(const AnalyticParams& p, double v, double w, double dv_dt, double dw_dt,
                  const SideSlip& guess, double heading_rad = 0);

}  // namespace amr
