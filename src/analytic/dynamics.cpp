#include "analytic/dynamics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "analytic/skid_solution.h"

namespace amr {

const char* variantName(Variant v) { return v == Variant::Paper ? "paper" : "extended"; }

Variant variantNamed(const std::string& name) {
  for (Variant v : {Variant::Paper, Variant::Extended})
    if (name == variantName(v)) return v;
  throw std::invalid_argument("'" + name + "': not an analytic variant (paper, extended)");
}

double sgn(double x) { return (x > 0) - (x < 0); }

namespace {
struct InPlace {
  double b_eff_m, M_Nm, D_Nm, icr_x_m, spread_left_m, spread_right_m;
};

// The quasi-static solution turning in place at ω: the sides' half effective track, the moment
// (L_eff/2R)(τr − τl) = b_eff·(ΣFx right − ΣFx left), the dissipation per radian, the pivot and
// the front–rear spreads, all per unit ω.
InPlace inPlace(const AnalyticParams& p, double w) {
  const SkidSolution s = SkidSolver(p, kLumpedSlipRegularisation * p.a_m * w, true)
                             .solve(0.0, w, 0.0, 0.0, 0.0, nullptr);
  if (!s.converged)
    throw std::runtime_error(
        "the extended model's in-place Coulomb solution did not converge (CoM " +
        std::to_string(p.com_x_m) + ", " + std::to_string(p.com_y_m) + " m, ω " +
        std::to_string(w) + " rad/s)");
  const double b_eff = 0.5 * (s.slip.u_right_m_s - s.slip.u_left_m_s) / w;
  const double* u = s.slip.u_wheel_m_s.data();
  return {b_eff,
          b_eff * (s.Fx_N[2] + s.Fx_N[3] - s.Fx_N[0] - s.Fx_N[1]),
          s.dissipation_W / w,
          -s.slip.v_lateral_m_s / w,
          (u[0] - u[1]) / w,
          (u[2] - u[3]) / w};
}

double tableRate(int j) {
  const double lo = kTurnTableMin_rad_s / (kTurnTableMin_rad_s + 1),
               hi = kTurnTableMax_rad_s / (kTurnTableMax_rad_s + 1);
  const double s = lo + (hi - lo) * j / (kTurnNodes - 1);
  return s / (1 - s);
}

// The reference of the closed forms: the CoM on the midline, Coulomb's law (v_s = 0).
AnalyticParams onMidline(AnalyticParams p) {
  p.com_x_m = p.com_y_m = 0;
  p.slip_velocity_m_s = 0;
  return p;
}

// The lumped figures' motors: the linear law τ = Kt·(V − Ke·ω)/Ra on torques of the friction
// alone. The figures are tabulated by yaw rate from the turn in place, where a side's wheels
// brake or stop as they do in place, not as on an arc; the motor's friction, regeneration and the
// wheels' rolling resistance there would carry the turn in place's pattern onto every arc
// (measured on the 1 m arc at 0.1 m/s, CoM +40 mm: turning torque 0.826 N·m with them, 0.835
// without, physics 0.852). The wheel-speed targets (sideSlip) solve the full law on each step.
AnalyticParams linearMotors(AnalyticParams p) {
  p.motor_friction_Nm = 0;
  p.motor_regen_torque_ratio = 1;
  p.mu_r = p.mu_v = 0;
  return p;
}
}  // namespace

AnalyticCoeffs coefficients(const AnalyticParams& p) {
  const double b = 0.5 * p.L_m, J4 = 4.0 * p.wheel_inertia_kgm2 / (p.R_m * p.R_m);
  // The extended variant loads the floor with m·g·cosθ; the paper's floor is level.
  const double mg =
      p.m_kg * p.g_m_s2 * (p.variant == Variant::Extended ? std::cos(p.grade_rad) : 1.0);
  AnalyticCoeffs c{};
  c.R_m = p.R_m;
  c.L_m = p.L_m;
  c.F_roll_N = p.mu_r * mg;
  c.c_lin_N_s_per_m = p.mu_v;
  if (p.variant == Variant::Paper) {
    c.m_eff_kg = p.m_kg;
    c.Iz_eff_kgm2 = p.Iz_kgm2;
    c.M_slide_Nm = b * p.mu_s * mg;
    c.c_rot_Nm_s = p.mu_v;
    c.roll_per_side = false;
  } else {
    // k = μ_lat/μ_long; with equal loads the sides' centres of rotation b_eff = (b² + k²a²)/b
    // from the centre line.
    const bool pyramid = p.contact_law == ContactLaw::Pyramid;
    const double k =
        p.contact_law == ContactLaw::Ellipse ? 1.0 / p.longitudinal_friction_ratio : 1.0;
    const double h = std::hypot(b, k * p.a_m);
    double b_eff = pyramid ? b : h * h / b;
    double M = p.mu_s * mg * p.a_m * (pyramid ? 1.0 : h / b), icr_x = 0;
    TurnTable table;
    if (!pyramid) {
      // The robot's loads move them by the quasi-static Coulomb solution in place, taken as its
      // ratio to the same solution with the CoM on the midline: exactly the closed form there,
      // and free of the regularisation's bias to first order elsewhere.
      const AnalyticParams lumped = linearMotors(p);
      const InPlace centred = inPlace(onMidline(lumped), 1.0);
      const double b_cf = b_eff, M_cf = M;
      auto figures = [&](const InPlace& x) {
        return TurnFigures{2.0 * (b_cf * (x.b_eff_m / centred.b_eff_m)),
                           M_cf * (x.M_Nm / centred.M_Nm),
                           M_cf * (x.D_Nm / centred.D_Nm),
                           x.icr_x_m - centred.icr_x_m,
                           x.spread_left_m - centred.spread_left_m,
                           x.spread_right_m - centred.spread_right_m};
      };
      const TurnFigures at1 = figures(inPlace(lumped, 1.0));
      b_eff = 0.5 * at1.L_m;
      M = at1.M_slide_Nm;
      icr_x = at1.icr_x_m;
      // A motor a wheel with unequal loads, or a friction that grows with the slip speed: the
      // figures by yaw rate.
      table.varies = (p.drive == DriveTopology::PerWheel && (p.com_x_m != 0 || p.com_y_m != 0)) ||
                     p.slip_velocity_m_s > 0;
      if (table.varies)
        for (int j = 0; j < kTurnNodes; ++j) table.node[j] = figures(inPlace(lumped, tableRate(j)));
    }
    c.L_m = 2.0 * b_eff;
    c.m_eff_kg = p.m_kg + J4;
    const double dx = p.com_x_m - icr_x;
    c.Iz_eff_kgm2 = p.Iz_kgm2 + J4 * b_eff * b_eff + p.m_kg * (dx * dx + p.com_y_m * p.com_y_m);
    c.M_slide_Nm = M;
    c.c_rot_Nm_s = p.mu_v * b_eff * b_eff;
    c.roll_per_side = true;
    c.F_grade_N = p.m_kg * p.g_m_s2 * std::sin(p.grade_rad);
    c.grade_heading_rad = p.grade_heading_rad;
    c.icr_x_m = icr_x;
    c.turn = table;
  }
  return c;
}

TurnFigures turnFigures(const AnalyticCoeffs& c, double w) {
  if (!c.turn.varies) return {c.L_m, c.M_slide_Nm, c.M_slide_Nm, c.icr_x_m, 0.0, 0.0};
  constexpr double lo = kTurnTableMin_rad_s / (kTurnTableMin_rad_s + 1),
                   hi = kTurnTableMax_rad_s / (kTurnTableMax_rad_s + 1);
  const double aw = std::abs(w), s = aw / (aw + 1.0);
  const double t = std::clamp((s - lo) * ((kTurnNodes - 1) / (hi - lo)), 0.0, kTurnNodes - 1.0);
  const int j = std::min(static_cast<int>(t), kTurnNodes - 2);
  const double f = t - j;
  const TurnFigures &a = c.turn.node[j], &b = c.turn.node[j + 1];
  auto mix = [f](double x, double y) { return x + f * (y - x); };
  return {mix(a.L_m, b.L_m),
          mix(a.M_slide_Nm, b.M_slide_Nm),
          mix(a.M_friction_Nm, b.M_friction_Nm),
          mix(a.icr_x_m, b.icr_x_m),
          mix(a.spread_left_m, b.spread_left_m),
          mix(a.spread_right_m, b.spread_right_m)};
}

double gradeForce(const AnalyticCoeffs& c, double heading) {
  return c.F_grade_N != 0 ? c.F_grade_N * std::cos(heading - c.grade_heading_rad) : 0.0;
}

RollingLoad rollingLoad(const AnalyticCoeffs& c, double v, double w, double eps) {
  if (!c.roll_per_side) return {c.F_roll_N, 0.0};
  const double b = 0.5 * c.L_m;
  const double inv_eps = eps > 0 ? 1.0 / eps : 0.0;  // folded when eps is the constant
  auto sign = [inv_eps](double x) {
    return inv_eps > 0 ? std::clamp(x * inv_eps, -1.0, 1.0) : sgn(x);
  };
  const double sr = sign(v + w * b), sl = sign(v - w * b), half = 0.5 * c.F_roll_N;
  return {half * (sr + sl), half * (sr - sl) * b};
}

InverseResult inverseDynamics(const AnalyticCoeffs& c, double v, double w, double dv, double dw,
                              double heading) {
  InverseResult r;
  const RollingLoad roll = rollingLoad(c, v, w, 0.0);
  r.F_total_N =
      c.m_eff_kg * dv + roll.F_N + c.c_lin_N_s_per_m * v + gradeForce(c, heading);  // (16)
  const TurnFigures t = turnFigures(c, w);  // the constants unless a per_wheel drive's vary
  r.tau_total_Nm =
      c.Iz_eff_kgm2 * dw + t.M_slide_Nm * sgn(w) + roll.M_Nm + c.c_rot_Nm_s * w;  // (17)
  r.F_right_N = 0.5 * r.F_total_N + r.tau_total_Nm / t.L_m;                       // (18)
  r.F_left_N = 0.5 * r.F_total_N - r.tau_total_Nm / t.L_m;                        // (19)
  r.tau_right_Nm = r.F_right_N * c.R_m;                                           // (20)
  r.tau_left_Nm = r.F_left_N * c.R_m;                                             // (21)
  return r;
}

namespace {
// M·dx/dt = drive − c·x − Fc·sgn(x), one step: implicit in the viscous term; the Coulomb term
// holds x at zero while |drive| <= Fc, and a step that would cross zero stops at zero.
double coulombAxisStep(double x, double gain, double decay, double drive, double Fc) {
  if (x == 0.0 && std::abs(drive) <= Fc) return 0.0;
  const double s = x != 0.0 ? sgn(x) : sgn(drive);
  const double next = (x + gain * (drive - Fc * s)) * decay;
  if (Fc > 0.0 && x != 0.0 && sgn(next) != sgn(x)) return 0.0;
  return next;
}
}  // namespace

ForwardStepper::ForwardStepper(const AnalyticCoeffs& c, double dt)
    : c_(c),
      v_{dt / c.m_eff_kg, 1.0 / (1.0 + dt * c.c_lin_N_s_per_m / c.m_eff_kg)},
      w_{dt / c.Iz_eff_kgm2, 1.0 / (1.0 + dt * c.c_rot_Nm_s / c.Iz_eff_kgm2)},
      inv_R_(1.0 / c.R_m),
      turn_arm_(0.5 * c.L_m / c.R_m),
      half_inv_R_(0.5 / c.R_m) {}

BodyVelocity ForwardStepper::step(const BodyVelocity& s, double tl, double tr,
                                  double heading) const {
  BodyVelocity n;
  const RollingLoad roll = rollingLoad(c_, s.v_m_s, s.w_rad_s, kRollingSignEps_m_s);
  const double push = (tl + tr) * inv_R_ - gradeForce(c_, heading);  // (14): (τl + τr)/R
  n.v_m_s = coulombAxisStep(s.v_m_s, v_.gain, v_.decay, push - roll.F_N, 0.0);
  if (!c_.turn.varies) {
    const double turn = turn_arm_ * (tr - tl);  // (15): (L/2R)(τr − τl)
    n.w_rad_s = coulombAxisStep(s.w_rad_s, w_.gain, w_.decay, turn - roll.M_Nm, c_.M_slide_Nm);
  } else {  // the track and moment at the step's yaw rate
    const TurnFigures t = turnFigures(c_, s.w_rad_s);
    const double turn = t.L_m * half_inv_R_ * (tr - tl);
    n.w_rad_s = coulombAxisStep(s.w_rad_s, w_.gain, w_.decay, turn - roll.M_Nm, t.M_slide_Nm);
  }
  return n;
}

}  // namespace amr
