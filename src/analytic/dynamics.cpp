#include "analytic/dynamics.h"

#include <algorithm>
#include <cmath>

namespace amr {

const char* variantName(Variant v) { return v == Variant::Paper ? "paper" : "extended"; }

double sgn(double x) { return (x > 0) - (x < 0); }

AnalyticCoeffs coefficients(const AnalyticParams& p) {
  const double b = 0.5 * p.L_m, J4 = 4.0 * p.wheel_inertia_kgm2 / (p.R_m * p.R_m);
  const double mg = p.m_kg * p.g_m_s2;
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
    c.m_eff_kg = p.m_kg + J4;
    c.Iz_eff_kgm2 = p.Iz_kgm2 + J4 * b * b;
    c.M_slide_Nm = p.mu_s * mg * p.a_m;
    c.c_rot_Nm_s = p.mu_v * b * b;
    c.roll_per_side = true;
  }
  return c;
}

RollingLoad rollingLoad(const AnalyticCoeffs& c, double v, double w, double eps) {
  if (!c.roll_per_side) return {c.F_roll_N, 0.0};
  const double b = 0.5 * c.L_m;
  auto sign = [eps](double x) { return eps > 0 ? std::clamp(x / eps, -1.0, 1.0) : sgn(x); };
  const double sr = sign(v + w * b), sl = sign(v - w * b), half = 0.5 * c.F_roll_N;
  return {half * (sr + sl), half * (sr - sl) * b};
}

InverseResult inverseDynamics(const AnalyticCoeffs& c, double v, double w, double dv, double dw) {
  InverseResult r;
  const RollingLoad roll = rollingLoad(c, v, w, 0.0);
  r.F_total_N = c.m_eff_kg * dv + roll.F_N + c.c_lin_N_s_per_m * v;                            // (16)
  r.tau_total_Nm = c.Iz_eff_kgm2 * dw + c.M_slide_Nm * sgn(w) + roll.M_Nm + c.c_rot_Nm_s * w;  // (17)
  r.F_right_N = 0.5 * r.F_total_N + r.tau_total_Nm / c.L_m;  // (18)
  r.F_left_N = 0.5 * r.F_total_N - r.tau_total_Nm / c.L_m;   // (19)
  r.tau_right_Nm = r.F_right_N * c.R_m;                      // (20)
  r.tau_left_Nm = r.F_left_N * c.R_m;                        // (21)
  return r;
}

namespace {
// M·dx/dt = drive − c·x − Fc·sgn(x), one step: implicit in the viscous term; the Coulomb term
// holds x at zero while |drive| <= Fc, and a step that would cross zero stops at zero.
double coulombAxisStep(double x, double M, double drive, double c, double Fc, double dt) {
  if (x == 0.0 && std::abs(drive) <= Fc) return 0.0;
  const double s = x != 0.0 ? sgn(x) : sgn(drive);
  const double next = (x + dt * (drive - Fc * s) / M) / (1.0 + dt * c / M);
  if (Fc > 0.0 && x != 0.0 && sgn(next) != sgn(x)) return 0.0;
  return next;
}
}  // namespace

BodyVelocity forwardStep(const AnalyticCoeffs& c, const BodyVelocity& s, double tl, double tr,
                         double dt) {
  BodyVelocity n;
  const RollingLoad roll = rollingLoad(c, s.v_m_s, s.w_rad_s, kRollingSignEps_m_s);
  const double push = (tl + tr) / c.R_m;  // (14): (τl + τr)/R
  n.v_m_s = coulombAxisStep(s.v_m_s, c.m_eff_kg, push - roll.F_N, c.c_lin_N_s_per_m, 0.0, dt);
  const double turn = 0.5 * c.L_m / c.R_m * (tr - tl);  // (15): (L/2R)(τr − τl)
  n.w_rad_s = coulombAxisStep(s.w_rad_s, c.Iz_eff_kgm2, turn - roll.M_Nm, c.c_rot_Nm_s, c.M_slide_Nm, dt);
  return n;
}

}  // namespace amr
