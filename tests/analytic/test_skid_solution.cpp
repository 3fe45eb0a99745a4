// The quasi-static Coulomb solution on the robot's own wheel loads (analytic/skid_solution.h):
// against an independent minimisation of the friction dissipation, the closed form with equal
// loads, the loads' statics, both drives, and smoothness in the parameters a fit varies.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "analytic/dynamics.h"
#include "analytic/skid_solution.h"
#include "analytic/slip_law.h"
#include "easy_params.h"

using namespace amr;

namespace {
// A Husky-size robot (DESIGN.md "Unequal axle loads"): a = 0.256 m, b = 0.2854 m, 80 N on each
// front wheel and 136 N on each rear one (the CoM 66 mm behind the midpoint).
AnalyticParams huskySize(DriveTopology drive) {
  AnalyticParams p;
  p.variant = Variant::Extended;
  p.g_m_s2 = 9.81;
  p.m_kg = 4 * 108 / p.g_m_s2;
  p.Iz_kgm2 = 2.0;
  p.R_m = 0.165;
  p.L_m = 2 * 0.2854;
  p.a_m = 0.256;
  p.mu_s = 0.6;
  p.com_x_m = -p.a_m * 28.0 / 108.0;
  p.com_height_m = 0.1;
  p.drive = drive;
  return p;
}

// The friction dissipation Σ μN_i·|v_slip,i| [W] of the body twist (v, v_y, ω) at the rim speeds u
// (circle law), written out on its own from the wheel positions and the static loads; with a slip
// velocity v_s the slip law's potential Σ μN_i·√(|v_slip,i|² + v_s²) (analytic/slip_law.h), whose
// minimum over the body twist is the quasi-static solution as the dissipation's is Coulomb's.
double dissipation(const AnalyticParams& p, const SideSlip& u, double v, double vy, double w) {
  const double b = 0.5 * p.L_m, N0 = 0.25 * p.m_kg * p.g_m_s2;
  double d = 0;
  for (int k = 0; k < 4; ++k) {
    const double x = (k == 0 || k == 2) ? p.a_m : -p.a_m, y = k < 2 ? b : -b;
    const double N = N0 * (1 + p.com_x_m * x / (p.a_m * p.a_m) + p.com_y_m * y / (b * b));
    d += p.mu_s * N *
         std::hypot(std::hypot(v - w * y - u.u_wheel_m_s[k], vy + w * x), p.slip_velocity_m_s);
  }
  return d;
}

// Compass search (Torczon's pattern search) for the minimum of a convex function of three
// variables: no derivatives, nothing shared with the Newton solve.
std::array<double, 3> compassMinimum(const std::function<double(const std::array<double, 3>&)>& f,
                                     std::array<double, 3> x) {
  double fx = f(x);
  for (double step = 0.1; step > 1e-11;) {
    bool better = false;
    for (int j = 0; j < 3 && !better; ++j)
      for (double sgn : {1.0, -1.0}) {
        std::array<double, 3> y = x;
        y[j] += sgn * step;
        const double fy = f(y);
        if (fy < fx) {
          x = y;
          fx = fy;
          better = true;
          break;
        }
      }
    if (!better) step *= 0.5;
  }
  return x;
}

// [m/s] The compass search stops at steps of 1e-11 on a function with kinks nowhere near the
// minimum; its answer is within far less than a micrometre per second of the minimum.
constexpr double kMinimumFound_m_s = 1e-7;
}  // namespace

TEST_CASE(
    "unequal loads, chained sides: the solution's body twist minimises the friction dissipation "
    "for its rim speeds, Husky-size figures") {
  const AnalyticParams p = huskySize(DriveTopology::PerSide);
  const SkidSolution s = SkidSolver(p, 0.0, true).solve(0, 1, 0, 0, 0, nullptr);
  REQUIRE(s.converged);
  const std::array<double, 3> m = compassMinimum(
      [&](const std::array<double, 3>& t) { return dissipation(p, s.slip, t[0], t[1], t[2]); },
      {0.0, 0.0, 0.5});
  CHECK(m[0] == Approx(0).margin(kMinimumFound_m_s));
  CHECK(m[1] == Approx(s.slip.v_lateral_m_s).margin(kMinimumFound_m_s));
  CHECK(m[2] == Approx(1.0).margin(kMinimumFound_m_s));
  // DESIGN.md's figures, quoted to the millimetre (from a minimiser of their own): L_eff 1.030 m
  // with equal loads, 0.838 m and the pivot 0.166 m behind the midpoint with these (here 0.1655).
  constexpr double kQuoted_m = 0.001;
  const AnalyticCoeffs c = coefficients(p);
  AnalyticParams centred = p;
  centred.com_x_m = 0;
  CHECK(coefficients(centred).L_m == Approx(1.030).margin(kQuoted_m));
  CHECK(c.L_m == Approx(0.838).margin(kQuoted_m));
  CHECK(c.icr_x_m == Approx(-0.166).margin(kQuoted_m));
  // The lumped moment is what the side torques balance: (L_eff/2)(ΣFx right − ΣFx left), and in
  // place with chained sides it is the dissipation per radian of the exact solution; the lumped
  // solve's regularisation (kLumpedSlipRegularisation) leaves a bias of order its square.
  constexpr double kRegularisationBias = 1e-5;
  CHECK(c.M_slide_Nm == Approx(s.dissipation_W / 1.0).epsilon(kRegularisationBias));
  CHECK(c.L_m == Approx(s.slip.u_right_m_s - s.slip.u_left_m_s).epsilon(kRegularisationBias));
}

TEST_CASE("the CoM on the midline gives the equal-load closed form, bit for bit, on both drives") {
  for (const DriveTopology drive : {DriveTopology::PerSide, DriveTopology::PerWheel}) {
    AnalyticParams p = test::easy(Variant::Extended);
    p.drive = drive;
    p.motor_damping_Nm_s = 0.1;
    p.com_height_m = 0.1;
    const AnalyticCoeffs c = coefficients(p);
    const double b = 0.25, a = 0.2, h = std::hypot(b, a);
    CHECK(c.L_m == 2.0 * (h * h / b));
    CHECK(c.M_slide_Nm == p.mu_s * p.m_kg * p.g_m_s2 * a * (h / b));
    CHECK(c.icr_x_m == 0.0);
  }
}

TEST_CASE("wheel loads: the statics of the centre of pressure, with load transfer") {
  AnalyticParams p = test::easy(Variant::Extended);  // m·g = 100 N, a = 0.2 m, b = 0.25 m
  p.com_x_m = 0.05;
  p.com_y_m = -0.02;
  p.com_height_m = 0.1;
  const SkidSolver solver(p, kSlipRegularisation_m_s);
  // At rest: N = 25·(1 ± 0.05/0.2 ± 0.02/0.25) N.
  const SkidSolution rest = solver.solve(0, 0, 0, 0, 0, nullptr);
  constexpr double kStatics_N = 1e-12;
  CHECK(rest.normal_N[0] == Approx(25 * (1 + 0.25 - 0.08)).margin(kStatics_N));
  CHECK(rest.normal_N[3] == Approx(25 * (1 - 0.25 + 0.08)).margin(kStatics_N));
  // Accelerating at 1 m/s² moves m·a·h/(2a) = 2.5 N from the front axle to the rear one.
  const SkidSolution acc = solver.solve(0.5, 0, 1.0, 0, 0, nullptr);
  CHECK(acc.normal_N[0] + acc.normal_N[2] ==
        Approx(rest.normal_N[0] + rest.normal_N[2] - 2.5).margin(kStatics_N));
  CHECK(acc.normal_N[0] + acc.normal_N[1] + acc.normal_N[2] + acc.normal_N[3] ==
        Approx(100).margin(kStatics_N));
  // ... and the friction supplies m·a: the wheels drive ahead of v.
  CHECK(acc.Fx_N[0] + acc.Fx_N[1] + acc.Fx_N[2] + acc.Fx_N[3] == Approx(10).epsilon(1e-9));
}

TEST_CASE(
    "a motor a wheel on one voltage: between equal torques (a weak motor) and the chained side "
    "(a stiff one)") {
  AnalyticParams p = huskySize(DriveTopology::PerWheel);
  const double chained = coefficients(huskySize(DriveTopology::PerSide)).L_m;
  p.motor_damping_Nm_s = 0.01;  // [N·m·s] a weak motor: nearly one torque front and rear
  const SkidSolution free =
      SkidSolver(p, kLumpedSlipRegularisation * p.a_m, true).solve(0, 1, 0, 0, 0, nullptr);
  REQUIRE(free.converged);
  CHECK(free.Fx_N[0] == Approx(free.Fx_N[1]).epsilon(0.01));
  CHECK(free.slip.u_wheel_m_s[1] != Approx(free.slip.u_wheel_m_s[0]));
  const double free_track = coefficients(p).L_m;
  CHECK(free_track > chained);  // the light wheels spin up: a wider effective track
  // [N·m·s] a motor 10⁴ times stiffer than the bundled one (0.1): the torque difference k_m·Δω
  // then holds the wheels within 0.1 % of one speed.
  p.motor_damping_Nm_s = 1e3;
  CHECK(coefficients(p).L_m == Approx(chained).epsilon(2e-3));
  p.motor_damping_Nm_s = 2.0;
  const double between = coefficients(p).L_m;
  CHECK(between > chained);
  CHECK(between < free_track);
}

TEST_CASE("the lumped coefficients are smooth in the CoM and the friction ratio (no switches)") {
  // Central differences at two steps agree where the function is smooth: a switch or iteration
  // noise between the steps would show as a difference far above the truncation error.
  constexpr double kDerivativeAgreement = 1e-4;
  auto derivative = [](double (*f)(double), double x, double h) {
    return (f(x + h) - f(x - h)) / (2 * h);
  };
  static AnalyticParams base;
  base = huskySize(DriveTopology::PerWheel);
  base.motor_damping_Nm_s = 0.5;
  base.com_x_m = 0;
  auto track_x = +[](double cx) {
    AnalyticParams p = base;
    p.com_x_m = cx;
    return coefficients(p).L_m;
  };
  auto moment_y = +[](double cy) {
    AnalyticParams p = base;
    p.com_y_m = cy;
    p.com_x_m = -0.05;
    return coefficients(p).M_slide_Nm;
  };
  auto track_ratio = +[](double r) {
    AnalyticParams p = base;
    p.contact_law = ContactLaw::Ellipse;
    p.longitudinal_friction_ratio = r;
    p.com_x_m = 0.08;
    return coefficients(p).L_m;
  };
  for (double x : {0.0, 1e-9, 0.05, -0.1}) {
    INFO("com_x " << x);
    // L_eff is even in c_x at the midline: its slope there is zero.
    CHECK(derivative(track_x, x, 1e-4) ==
          Approx(derivative(track_x, x, 1e-5)).margin(kDerivativeAgreement));
    CHECK(moment_y(x) == Approx(moment_y(-x)).epsilon(1e-12));  // a mirror image
  }
  for (double r : {0.8, 1.0, 1.25}) {
    INFO("ratio " << r);
    CHECK(derivative(track_ratio, r, 1e-4) ==
          Approx(derivative(track_ratio, r, 1e-5)).epsilon(kDerivativeAgreement));
  }
  // Across the midline, where the closed form takes over: continuous to rounding.
  CHECK(track_x(1e-9) == Approx(track_x(0)).epsilon(1e-12));
}

// The slip law with a rate (analytic/slip_law.h, docs/contact_law.md): in place with equal loads
// every wheel slips at S = ω·a·√(a² + b²)/b in the direction Coulomb's law gives, so the rim
// speeds (and the effective track) do not depend on the rate while each wheel's force is
// μN·g(S/v_s), g(σ) = σ/√(1 + σ²); the moment grows with the rate.
TEST_CASE("slip law, equal loads in place: the track of Coulomb's law, the force μN·g(S/v_s)") {
  AnalyticParams p = huskySize(DriveTopology::PerSide);
  p.com_x_m = 0;
  p.slip_velocity_m_s = 0.05;
  const double a = p.a_m, b = 0.5 * p.L_m, h = std::hypot(a, b), N = 0.25 * p.m_kg * p.g_m_s2;
  // [-] Newton's answer to kSkidTolerance; the rim speeds to rounding of their size.
  constexpr double kSolved = 1e-9;
  for (const double w : {0.25, 1.75}) {
    const SkidSolution s = SkidSolver(p, 0.0, true).solve(0, w, 0, 0, 0, nullptr);
    REQUIRE(s.converged);
    const double S = w * a * h / b, share = S / std::sqrt(S * S + 0.05 * 0.05);
    INFO("ω " << w << " rad/s, slip " << S << " m/s, share of μN " << share);
    CHECK(s.slip.u_right_m_s == Approx(w * h * h / b).epsilon(kSolved));
    CHECK(s.slip.u_left_m_s == Approx(-w * h * h / b).epsilon(kSolved));
    for (int k = 0; k < 4; ++k)
      CHECK(std::hypot(s.Fx_N[k], s.Fy_N[k]) == Approx(p.mu_s * N * share).epsilon(kSolved));
    CHECK(slipLawShare(S, 0.05) == Approx(share).epsilon(1e-15));
  }
  // The lumped figures: the track constant, the moment μ·m·g·a·h/b·g(S/v_s) (at 1 rad/s exactly
  // but for the lumped solve's regularisation, kLumpedSlipRegularisation, in quadrature with
  // v_s: a bias of order its square; between the table's 17 nodes, linear interpolation in
  // ω/(ω + 1), whose error on the curvature of g is largest where S ~ v_s: measured 2.2 % at
  // 0.1 rad/s (S = 0.7·v_s), below 1 % at 0.3 and 3 rad/s).
  constexpr double kRegularisationBias = 1e-5, kTableInterpolation = 0.03;
  const AnalyticCoeffs c = coefficients(p);
  REQUIRE(c.turn.varies);
  auto closed = [&](double w) {
    const double S = w * a * h / b;
    return p.mu_s * p.m_kg * p.g_m_s2 * a * h / b * S / std::sqrt(S * S + 0.05 * 0.05);
  };
  CHECK(c.M_slide_Nm == Approx(closed(1.0)).epsilon(kRegularisationBias));
  CHECK(c.L_m == Approx(2 * h * h / b).epsilon(kRegularisationBias));
  for (const double w : {0.1, 0.3, 3.0}) {
    INFO("ω " << w << " rad/s");
    CHECK(turnFigures(c, w).M_slide_Nm == Approx(closed(w)).epsilon(kTableInterpolation));
    CHECK(turnFigures(c, w).L_m == Approx(c.L_m).epsilon(kRegularisationBias));
  }
  // v_s = 0 is Coulomb's law, bit for bit (today's figures).
  p.slip_velocity_m_s = 0;
  CHECK(!coefficients(p).turn.varies);
  CHECK(coefficients(p).M_slide_Nm == p.mu_s * p.m_kg * p.g_m_s2 * a * (h / b));
}

TEST_CASE(
    "slip law, unequal loads in place: the body twist minimises Σ N·ψ(s), and the track narrows "
    "with the rate from the viscous limit towards Coulomb's") {
  AnalyticParams p = huskySize(DriveTopology::PerSide);
  p.slip_velocity_m_s = 0.05;
  double track[2];
  int i = 0;
  for (const double w : {0.25, 1.75}) {
    const SkidSolution s = SkidSolver(p, 0.0, true).solve(0, w, 0, 0, 0, nullptr);
    REQUIRE(s.converged);
    const std::array<double, 3> m = compassMinimum(
        [&](const std::array<double, 3>& t) { return dissipation(p, s.slip, t[0], t[1], t[2]); },
        {0.0, 0.0, 0.5 * w});
    INFO("ω " << w << " rad/s");
    CHECK(m[0] == Approx(0).margin(kMinimumFound_m_s));
    CHECK(m[1] == Approx(s.slip.v_lateral_m_s).margin(kMinimumFound_m_s));
    CHECK(m[2] == Approx(w).margin(kMinimumFound_m_s));
    track[i++] = (s.slip.u_right_m_s - s.slip.u_left_m_s) / w;
  }
  // docs/contact_law.md's figures, from nested bisections of the two balances (ΣF_y = 0, ΣM = 0)
  // of their own: 1.6567 and 1.4867 × the geometric track at 0.25 and 1.75 rad/s; Coulomb's
  // 1.4685 (0.838 m) at any rate.
  constexpr double kQuoted = 1e-4;
  CHECK(track[0] / p.L_m == Approx(1.6567).margin(kQuoted));
  CHECK(track[1] / p.L_m == Approx(1.4867).margin(kQuoted));
  p.slip_velocity_m_s = 0;
  CHECK(coefficients(p).L_m / p.L_m == Approx(1.4685).margin(kQuoted));
}
