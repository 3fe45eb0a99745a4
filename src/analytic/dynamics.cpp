#include "analytic/dynamics.h"

#include <cmath>

namespace amr {

const char* variantName(Variant v) { return v == Variant::Paper ? "paper" : "extended"; }

double sgn(double x) { return (x > 0) - (x < 0); }

double AnalyticParams::massEff() const {
  return variant == Variant::Paper ? m_kg : m_kg + 4.0 * wheel_inertia_kgm2 / (R_m * R_m);
}
double AnalyticParams::yawInertiaEff() const {
  const double b = 0.5 * L_m;
  return variant == Variant::Paper ? Iz_kgm2 : Iz_kgm2 + 4.0 * wheel_inertia_kgm2 * b * b / (R_m * R_m);
}
double AnalyticParams::rollingForce() const { return mu_r * m_kg * g_m_s2; }
double AnalyticParams::slideMoment() const {
  return variant == Variant::Paper ? 0.5 * L_m * mu_s * m_kg * g_m_s2 : mu_s * m_kg * g_m_s2 * a_m;
}
double AnalyticParams::viscousRot() const {
  const double b = 0.5 * L_m;
  return variant == Variant::Paper ? mu_v : mu_v * b * b;
}

InverseResult inverseDynamics(const AnalyticParams& p, double v, double w, double dv, double dw) {
  InverseResult r;
  const double roll = p.rollingHasSign() ? p.rollingForce() * sgn(v) : p.rollingForce();
  r.F_total_N = p.massEff() * dv + roll + p.mu_v * v;                              // (16)
  r.tau_total_Nm = p.yawInertiaEff() * dw + p.slideMoment() * sgn(w) + p.viscousRot() * w;  // (17)
  r.F_right_N = 0.5 * r.F_total_N + r.tau_total_Nm / p.L_m;  // (18)
  r.F_left_N = 0.5 * r.F_total_N - r.tau_total_Nm / p.L_m;   // (19)
  r.tau_right_Nm = r.F_right_N * p.R_m;                      // (20)
  r.tau_left_Nm = r.F_left_N * p.R_m;                        // (21)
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

BodyVelocity forwardStep(const AnalyticParams& p, const BodyVelocity& s, double tl, double tr,
                         double dt) {
  BodyVelocity n;
  const double push = (tl + tr) / p.R_m;  // (14): (τl + τr)/R
  if (p.rollingHasSign())
    n.v_m_s = coulombAxisStep(s.v_m_s, p.massEff(), push, p.mu_v, p.rollingForce(), dt);
  else  // (14) as written: −μr·m·g whatever the direction
    n.v_m_s = coulombAxisStep(s.v_m_s, p.massEff(), push - p.rollingForce(), p.mu_v, 0.0, dt);
  const double turn = 0.5 * p.L_m / p.R_m * (tr - tl);  // (15): (L/2R)(τr − τl)
  n.w_rad_s = coulombAxisStep(s.w_rad_s, p.yawInertiaEff(), turn, p.viscousRot(), p.slideMoment(), dt);
  return n;
}

}  // namespace amr
