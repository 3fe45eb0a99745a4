#include "analytic/skid_solution.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "analytic/slip_law.h"

namespace amr {
namespace {
// Wheel positions in units of (a, b), model/robot_model.h's order.
constexpr double kWheelX[4] = {1, -1, 1, -1}, kWheelY[4] = {1, 1, -1, -1};
constexpr int kFront[2] = {0, 2}, kRear[2] = {1, 3};  // per side: left, right
using Mat5 = Eigen::Matrix<double, 5, 5>;
// Newton steps per attempt: from a warm start it takes 3-5, from the equal-load start 10-35.
constexpr int kNewtonSteps = 40;
// The continuation's widest regularisation: 10^k·ε with k from this down to 0; 100·ε = 1 mm/s
// for the targets' ε, where the friction's direction turns over a slip still far below a turn's
// (ω·a = 0.1-0.3 m/s).
constexpr int kContinuationDecades = 2;
}  // namespace

struct SkidSolver::Eval {
  Vec5 r;  // ΣFx − Dx, ΣFy − Dy, ΣM − Dm, left side, right side
  Mat5 J;  // ∂r/∂(u_FL, u_RL, u_FR, u_RR, v_y)
  double Fx[4], Fy[4], N[4];
  double dFx_du[4], dFx_dvy[4], dN_dvy[4];  // each wheel's own, for the drive's rows
  double dissipation_W;                     // −Σ F·s
};

SkidSolver::SkidSolver(const AnalyticParams& p, double eps, bool quasi_static)
    : law_(p.contact_law),
      m_(p.m_kg),
      Iz_(p.Iz_kgm2),
      a_(p.a_m),
      b_(0.5 * p.L_m),
      cx_(p.com_x_m),
      cy_(p.com_y_m),
      ch_(p.com_height_m),
      N0_(0.25 * p.m_kg * p.g_m_s2 * std::cos(p.grade_rad)),
      gn_(p.g_m_s2 * std::cos(p.grade_rad)),
      g_sin_(p.g_m_s2 * std::sin(p.grade_rad)),
      grade_dir_(p.grade_heading_rad),
      chained_(p.drive == DriveTopology::PerSide),
      k_wheel_(p.motor_damping_Nm_s / (p.R_m * p.R_m)),
      friction_N_(p.motor_friction_Nm / p.R_m),
      inv_friction_eps_m_s_(1.0 / (p.motor_friction_eps_rad_s * p.R_m)),
      mu_r_(p.mu_r),
      bearing_N_s_m_(0.25 * p.mu_v),
      regen_scale_(p.motor_regen_torque_ratio > 0 ? 1.0 / p.motor_regen_torque_ratio : 1.0),
      inertia_(quasi_static ? 0.0 : 1.0) {
  const double mu_lat = p.mu_s, mu_long = p.contact_law == ContactLaw::Ellipse
                                              ? p.longitudinal_friction_ratio * p.mu_s
                                              : p.mu_s;
  mu_long2_ = mu_long * mu_long;
  mu_lat2_ = mu_lat * mu_lat;
  // The law's scale in quadrature with the numerical ε (analytic/slip_law.h); + 0 exactly at v_s =
  // 0.
  eps2_ = mu_lat2_ * eps * eps + mu_lat2_ * p.slip_velocity_m_s * p.slip_velocity_m_s;
  const double k = mu_lat / mu_long, h = std::hypot(b_, k * a_);
  b_eff_ = law_ == ContactLaw::Pyramid ? b_ : h * h / b_;
  budget_ = 4 * N0_ * std::max(mu_lat, mu_long);
}

void SkidSolver::evaluate(const double* x, const Demand& d, Eval& e) const {
  const double v = d.v, w = d.w, dv = d.dv, dw = d.dw, vy = x[4];
  // The specific force the friction supplies: the CoM's acceleration less the slope's pull; the
  // lateral velocity's own change when it is a state (backward Euler over the step).
  const double dvy = (vy - d.vy_prev) * d.inv_dt;
  const double ex = inertia_ * (dv - dw * cy_ - w * vy - w * w * cx_) - d.gx,
               ey = inertia_ * (dvy + dw * cx_ + w * v - w * w * cy_) - d.gy;
  const double dex_dvy = -inertia_ * w, dey_dvy = inertia_ * d.inv_dt;
  // The centre of pressure and the loads' plane.
  const double px = cx_ - ch_ * ex / gn_, py = cy_ - ch_ * ey / gn_;
  const double dpx_dvy = -ch_ * dex_dvy / gn_, dpy_dvy = -ch_ * dey_dvy / gn_;
  e.r << -m_ * ex, -m_ * ey, -(inertia_ * Iz_ * dw + m_ * (cx_ * ey - cy_ * ex)), 0, 0;
  e.J.setZero();
  e.dissipation_W = 0;
  e.J(0, 4) = -m_ * dex_dvy;
  e.J(1, 4) = -m_ * dey_dvy;
  e.J(2, 4) = -m_ * (cx_ * dey_dvy - cy_ * dex_dvy);
  for (int i = 0; i < 4; ++i) {
    const double xi = kWheelX[i] * a_, yi = kWheelY[i] * b_;
    const double N = N0_ * (1 + px * kWheelX[i] / a_ + py * kWheelY[i] / b_);
    const double dN_dvy = N0_ * (dpx_dvy * kWheelX[i] / a_ + dpy_dvy * kWheelY[i] / b_);
    // The contact's slip over the floor, and the friction on the robot normal to the friction
    // ellipse against it (the circle when μ_long = μ_lat).
    const double sx = v - w * yi - x[i], sy = vy + w * xi;
    // The slip law (analytic/slip_law.h): per unit load and ∂f/∂s (symmetric); ∂s/∂u_i =
    // (−1, 0), ∂s/∂v_y = (0, 1).
    const SlipLawForce law = slipLawForce(sx, sy, mu_long2_, mu_lat2_, d.eps2);
    const double fx = law.fx, fy = law.fy;
    const double A00 = law.df[0], A01 = law.df[1], A11 = law.df[2];
    const double Fx = N * fx, Fy = N * fy;
    const double dFx_du = -N * A00, dFy_du = -N * A01;
    const double dFx_dvy = N * A01 + fx * dN_dvy, dFy_dvy = N * A11 + fy * dN_dvy;
    e.Fx[i] = Fx;
    e.Fy[i] = Fy;
    e.N[i] = N;
    e.dissipation_W -= Fx * sx + Fy * sy;
    e.dFx_du[i] = dFx_du;
    e.dFx_dvy[i] = dFx_dvy;
    e.dN_dvy[i] = dN_dvy;
    e.r[0] += Fx;
    e.r[1] += Fy;
    e.r[2] += xi * Fy - yi * Fx;
    e.J(0, i) += dFx_du;
    e.J(1, i) += dFy_du;
    e.J(2, i) += xi * dFy_du - yi * dFx_du;
    e.J(0, 4) += dFx_dvy;
    e.J(1, 4) += dFy_dvy;
    e.J(2, 4) += xi * dFy_dvy - yi * dFx_dvy;
  }
  for (int side = 0; side < 2; ++side) {
    const int f = kFront[side], r = kRear[side], row = 3 + side;
    if (chained_) {
      // One rim speed; weighted by a force per speed so that the row counts as the balances do.
      e.r[row] = N0_ * (x[f] - x[r]);
      e.J(row, f) = N0_;
      e.J(row, r) = -N0_;
    } else {
      // One voltage: V·Kt/(Ra·R) = ρ·(τ + τf·sgn ω)/R + k_m·ω/R the same front and rear.
      double q[2], dq_du[2], dq_dvy[2];
      for (const int j : {0, 1}) {
        const int i = j ? r : f;
        const double t = x[i] * inv_friction_eps_m_s_, inside = std::abs(t) < 1 ? 1.0 : 0.0;
        const double sg = std::clamp(t, -1.0, 1.0), dsg_du = inside * inv_friction_eps_m_s_;
        // The wheel's torque over R and the motor's electromagnetic share of it.
        const double force = e.Fx[i] + mu_r_ * e.N[i] * sg + bearing_N_s_m_ * x[i];
        const double em = force + friction_N_ * sg;
        // Regenerating (em against ω) scales the current by η²; blended over the friction's
        // band, where the wheel stops, so that the voltage is continuous in the wheel's speed.
        const double side_of = em >= 0 ? 1.0 : -1.0;
        const double regen = std::clamp(0.5 - 0.5 * side_of * t, 0.0, 1.0);
        const double rho = 1.0 + (regen_scale_ - 1.0) * regen;
        const double drho_du = -(regen_scale_ - 1.0) * 0.5 * side_of * dsg_du;
        q[j] = rho * em + k_wheel_ * x[i];
        dq_du[j] = rho * (e.dFx_du[i] + (mu_r_ * e.N[i] + friction_N_) * dsg_du + bearing_N_s_m_) +
                   drho_du * em + k_wheel_;
        dq_dvy[j] = rho * (e.dFx_dvy[i] + mu_r_ * e.dN_dvy[i] * sg);
      }
      e.r[row] = q[0] - q[1];
      e.J(row, f) = dq_du[0];
      e.J(row, r) = -dq_du[1];
      e.J(row, 4) = dq_dvy[0] - dq_dvy[1];
    }
  }
}

SkidSolution SkidSolver::solve(double v, double w, double dv, double dw, double heading,
                               const SideSlip* guess, double lateral_dt_s) const {
  SkidSolution s;
  const double start[5] = {v - w * b_eff_, v - w * b_eff_, v + w * b_eff_, v + w * b_eff_, 0.0};
  auto finish = [&](const double* x, const Eval* e) {
    for (int i = 0; i < 4; ++i) s.slip.u_wheel_m_s[i] = x[i];
    s.slip.u_left_m_s = 0.5 * (x[0] + x[1]);
    s.slip.u_right_m_s = 0.5 * (x[2] + x[3]);
    s.slip.v_lateral_m_s = x[4];
    if (e) {
      for (int i = 0; i < 4; ++i) {
        s.Fx_N[i] = e->Fx[i];
        s.Fy_N[i] = e->Fy[i];
        s.normal_N[i] = e->N[i];
      }
      s.dissipation_W = e->dissipation_W;
    }
    return s;
  };
  if (law_ == ContactLaw::Pyramid) {  // the unicycle speeds
    s.converged = true;
    return finish(start, nullptr);
  }
  // The slope's pull in body axes (g·sinθ down the slope).
  const double up = heading - grade_dir_;
  Demand d{v,
           w,
           dv,
           dw,
           g_sin_ != 0 ? -g_sin_ * std::cos(up) : 0.0,
           g_sin_ != 0 ? g_sin_ * std::sin(up) : 0.0,
           0.0,
           0.0,
           eps2_};
  if (lateral_dt_s > 0 && guess) {
    d.vy_prev = guess->v_lateral_m_s;
    d.inv_dt = 1.0 / lateral_dt_s;
  }
  const Vec5 x_start = Eigen::Map<const Vec5>(start);
  Vec5 x0 = x_start;
  if (guess) {
    const Vec5 xg(guess->u_wheel_m_s[0], guess->u_wheel_m_s[1], guess->u_wheel_m_s[2],
                  guess->u_wheel_m_s[3], guess->v_lateral_m_s);
    Eval e0, eg;
    evaluate(x0.data(), d, e0);
    evaluate(xg.data(), d, eg);
    if (eg.r.norm() < e0.r.norm()) x0 = xg;
  }
  // From the better of the guess and the equal-load start; where Newton fails from there, by
  // continuation from the same point; then the same from the equal-load start. The first
  // answer that meets the balances, else the one with the smallest residual.
  Vec5 x = x0;
  Eval e;
  s.converged = solveFrom(x, e, d, s.iterations);
  if (!s.converged && x0 != x_start) {
    Vec5 x2 = x_start;
    Eval e2;
    s.converged = solveFrom(x2, e2, d, s.iterations);
    if (s.converged || e2.r.norm() < e.r.norm()) {
      x = x2;
      e = e2;
    }
  }
  // Stalled at rounding (kSkidRoundingFloor): the balances are met.
  s.converged = s.converged || e.r.norm() <= kSkidRoundingFloor * budget_;
  return finish(x.data(), &e);
}

bool SkidSolver::solveFrom(Vec5& x, Eval& e, const Demand& d, int& iterations) const {
  const Vec5 x0 = x;
  evaluate(x.data(), d, e);
  if (newton(x, e, d, iterations)) return true;
  if (d.eps2 <= 0) return false;  // exact Coulomb: valid while every wheel slides
  // A wheel whose slip passes zero (the pivot crossing its contact in a clothoid, a light wheel
  // that stops) turns its friction's direction within ε, so Newton's local model holds only
  // within ε of the root and a warm start a step away can be out of reach. With ε widened the
  // direction turns smoothly over the step; each narrowing starts within reach of the next root.
  Vec5 xc = x0;
  Eval ec;
  Demand dc = d;
  bool converged = false;
  for (int k = kContinuationDecades; k >= 0; --k) {
    dc.eps2 = d.eps2 * std::pow(100.0, k);
    evaluate(xc.data(), dc, ec);
    converged = newton(xc, ec, dc, iterations);
  }
  if (converged || ec.r.norm() < e.r.norm()) {
    x = xc;
    e = ec;
  }
  return converged;
}

bool SkidSolver::newton(Vec5& x, Eval& e, const Demand& d, int& iterations) const {
  const double tol = kSkidTolerance * budget_;
  double norm = e.r.norm();
  Eval et;
  for (int taken = 0; taken < kNewtonSteps && norm > tol; ++taken, ++iterations) {
    const Vec5 step = e.J.partialPivLu().solve(-e.r);
    double t = 1;  // halve the step until the residual falls
    for (; t > 1e-6; t *= 0.5) {
      const Vec5 xt = x + t * step;
      evaluate(xt.data(), d, et);
      const double nt = et.r.norm();
      if (nt < norm) {
        x = xt;
        e = et;
        norm = nt;
        break;
      }
    }
    if (t <= 1e-6) break;  // no descent: the demand exceeds the friction, or rounding
  }
  return norm <= tol;
}

SideSlip sideSlip(const AnalyticParams& p, double v, double w, double dv, double dw,
                  const SideSlip& guess, double heading) {
  return SkidSolver(p, kSlipRegularisation_m_s).solve(v, w, dv, dw, heading, &guess).slip;
}

}  // namespace amr
