#include "analytic/dynamics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace amr {

const char* variantName(Variant v) { return v == Variant::Paper ? "paper" : "extended"; }

double sgn(double x) { return (x > 0) - (x < 0); }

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
    // k = μ_lat/μ_long; the sides' centres of rotation b_eff = (b² + k²a²)/b from the centre line.
    const double k =
        p.contact_law == ContactLaw::Ellipse ? 1.0 / p.longitudinal_friction_ratio : 1.0;
    const double h = std::hypot(b, k * p.a_m);
    const bool pyramid = p.contact_law == ContactLaw::Pyramid;
    const double b_eff = pyramid ? b : h * h / b;
    c.L_m = 2.0 * b_eff;
    c.m_eff_kg = p.m_kg + J4;
    c.Iz_eff_kgm2 = p.Iz_kgm2 + J4 * b_eff * b_eff;
    c.M_slide_Nm = p.mu_s * mg * p.a_m * (pyramid ? 1.0 : h / b);
    c.c_rot_Nm_s = p.mu_v * b_eff * b_eff;
    c.roll_per_side = true;
    c.F_grade_N = p.m_kg * p.g_m_s2 * std::sin(p.grade_rad);
    c.grade_heading_rad = p.grade_heading_rad;
  }
  return c;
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
  r.tau_total_Nm =
      c.Iz_eff_kgm2 * dw + c.M_slide_Nm * sgn(w) + roll.M_Nm + c.c_rot_Nm_s * w;  // (17)
  r.F_right_N = 0.5 * r.F_total_N + r.tau_total_Nm / c.L_m;                       // (18)
  r.F_left_N = 0.5 * r.F_total_N - r.tau_total_Nm / c.L_m;                        // (19)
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
      turn_arm_(0.5 * c.L_m / c.R_m) {}

BodyVelocity ForwardStepper::step(const BodyVelocity& s, double tl, double tr,
                                  double heading) const {
  BodyVelocity n;
  const RollingLoad roll = rollingLoad(c_, s.v_m_s, s.w_rad_s, kRollingSignEps_m_s);
  const double push = (tl + tr) * inv_R_ - gradeForce(c_, heading);  // (14): (τl + τr)/R
  n.v_m_s = coulombAxisStep(s.v_m_s, v_.gain, v_.decay, push - roll.F_N, 0.0);
  const double turn = turn_arm_ * (tr - tl);  // (15): (L/2R)(τr − τl)
  n.w_rad_s = coulombAxisStep(s.w_rad_s, w_.gain, w_.decay, turn - roll.M_Nm, c_.M_slide_Nm);
  return n;
}

namespace {
SideSlip lumpedSideSlip(const AnalyticCoeffs& c, double v, double w) {
  return {v - 0.5 * w * c.L_m, v + 0.5 * w * c.L_m, 0.0};
}

// The residual of the three balances at x = (u_left, u_right, v_y): friction minus demand.
Eigen::Vector3d slipResidual(const AnalyticParams& p, const Eigen::Vector3d& x, double v, double w,
                             double dv, double dw, double F_grade) {
  const double b = 0.5 * p.L_m, N = 0.25 * p.m_kg * p.g_m_s2 * std::cos(p.grade_rad),
               eps = kSlipRegularisation_m_s;
  const double mu_lat = p.mu_s, mu_long = p.contact_law == ContactLaw::Ellipse
                                              ? p.longitudinal_friction_ratio * p.mu_s
                                              : p.mu_s;
  Eigen::Vector3d r(-p.m_kg * (dv - w * x[2]) - F_grade, -p.m_kg * v * w, -p.Iz_kgm2 * dw);
  for (const double xi : {p.a_m, -p.a_m})
    for (const double yi : {b, -b}) {
      const double u = yi > 0 ? x[0] : x[1];
      // Slip of the contact over the floor, and the force on the robot normal to the friction
      // ellipse against it (the circle when μ_long = μ_lat).
      const double sx = v - w * yi - u, sy = x[2] + w * xi;
      const double gx = mu_long * mu_long * sx, gy = mu_lat * mu_lat * sy;
      const double n = std::sqrt(mu_long * mu_long * sx * sx + mu_lat * mu_lat * sy * sy +
                                 mu_lat * mu_lat * eps * eps);
      const double fx = -N * gx / n, fy = -N * gy / n;
      r += Eigen::Vector3d(fx, fy, xi * fy - yi * fx);
    }
  return r;
}
}  // namespace

SideSlip sideSlip(const AnalyticParams& p, double v, double w, double dv, double dw,
                  const SideSlip& guess, double heading) {
  const AnalyticCoeffs c = coefficients(p);
  const SideSlip lumped = lumpedSideSlip(c, v, w);
  const double F_grade = gradeForce(c, heading);
  if (p.contact_law == ContactLaw::Pyramid) return lumped;
  // Start from the better of the guess and the lumped kinematics.
  Eigen::Vector3d x(guess.u_left_m_s, guess.u_right_m_s, guess.v_lateral_m_s);
  Eigen::Vector3d r = slipResidual(p, x, v, w, dv, dw, F_grade);
  const Eigen::Vector3d x_lumped(lumped.u_left_m_s, lumped.u_right_m_s, 0.0);
  const Eigen::Vector3d r_lumped = slipResidual(p, x_lumped, v, w, dv, dw, F_grade);
  if (r_lumped.norm() < r.norm()) {
    x = x_lumped;
    r = r_lumped;
  }
  const double scale = p.mu_s * p.m_kg * p.g_m_s2;  // the friction budget [N]
  for (int it = 0; it < 30 && r.norm() > 1e-12 * scale; ++it) {
    Eigen::Matrix3d J;
    const double h = 1e-3 * kSlipRegularisation_m_s;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d xh = x;
      xh[j] += h;
      J.col(j) = (slipResidual(p, xh, v, w, dv, dw, F_grade) - r) / h;
    }
    const Eigen::Vector3d step = J.fullPivLu().solve(-r);
    double t = 1;  // halve the step until the residual falls
    for (; t > 1e-6; t *= 0.5) {
      const Eigen::Vector3d r_t = slipResidual(p, x + t * step, v, w, dv, dw, F_grade);
      if (r_t.norm() < r.norm()) {
        x += t * step;
        r = r_t;
        break;
      }
    }
    if (t <= 1e-6) break;  // no descent: the demand exceeds the friction
  }
  return {x[0], x[1], x[2]};
}

}  // namespace amr
