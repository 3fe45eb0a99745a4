#include "run/skidpad.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "analytic/skid_solution.h"
#include "physics/physics_backend.h"
#include "trajectory/maneuvers.h"

namespace amr {
namespace {

// The figures that follow from the speeds and torques: track, ICRs, resistance moment.
CircleFigures& derive(CircleFigures& f, double b, double R) {
  f.track_m = (f.u_right_m_s - f.u_left_m_s) / f.w_rad_s;
  f.track_ratio = f.track_m / (2 * b);
  f.icr_left_m = (f.v_m_s - f.u_left_m_s) / f.w_rad_s;
  f.icr_right_m = (f.v_m_s - f.u_right_m_s) / f.w_rad_s;
  f.icr_x_m = -f.v_lateral_m_s / f.w_rad_s;
  f.resistance_moment_Nm = b * (f.tau_right_Nm - f.tau_left_Nm) / R;
  return f;
}

// Means over samples [first, last) of the measured speeds, torques and powers.
CircleFigures windowMean(const std::vector<StepSample>& s, size_t first, size_t last, double R) {
  CircleFigures f;
  for (size_t i = first; i < last; ++i) {
    const StepSample& x = s[i];
    f.v_m_s += x.twist.v_m_s;
    f.v_lateral_m_s += x.twist.v_lateral_m_s;
    f.w_rad_s += x.twist.w_rad_s;
    for (int k = 0; k < kWheels; ++k) {
      const bool left = isLeft(k);
      (left ? f.u_left_m_s : f.u_right_m_s) += 0.5 * R * x.wheel_speed_rad_s[k];
      (left ? f.tau_left_Nm : f.tau_right_Nm) += x.motor_torque_Nm[k];
      f.wheel_power_W += x.motor_torque_Nm[k] * x.wheel_speed_rad_s[k];
      f.bus_power_W += x.electrical_W[k];
    }
  }
  const double n = static_cast<double>(last - first);
  for (double* q : {&f.v_m_s, &f.v_lateral_m_s, &f.w_rad_s, &f.u_left_m_s, &f.u_right_m_s,
                    &f.tau_left_Nm, &f.tau_right_Nm, &f.wheel_power_W, &f.bus_power_W})
    *q /= n;
  return f;
}

// Whether two windows agree within kSteadyChange of each quantity's scale.
bool agree(const CircleFigures& p, const CircleFigures& q, double w_scale) {
  const double u = std::max(std::abs(q.u_left_m_s), std::abs(q.u_right_m_s));
  const double tau = std::max(std::abs(q.tau_left_Nm), std::abs(q.tau_right_Nm));
  auto close = [](double x, double y, double scale) {
    return std::abs(x - y) <= kSteadyChange * scale;
  };
  return close(p.w_rad_s, q.w_rad_s, w_scale) && close(p.u_left_m_s, q.u_left_m_s, u) &&
         close(p.u_right_m_s, q.u_right_m_s, u) && close(p.tau_left_Nm, q.tau_left_Nm, tau) &&
         close(p.tau_right_Nm, q.tau_right_Nm, tau);
}

double commandedYawRate(const SkidpadOptions& o, double radius) {
  return radius > 0 ? o.speed_m_s / radius : o.in_place_yaw_rate_rad_s;
}

// Whether a saturation interval overlaps [t0, t1].
bool saturatedIn(const std::vector<SaturationInterval>& s, double t0, double t1) {
  return std::any_of(s.begin(), s.end(), [&](const SaturationInterval& x) {
    return x.t_start_s < t1 && x.t_end_s > t0;
  });
}

SkidpadCircle driveCircle(const RunConfig& base, const SkidpadOptions& o, double radius) {
  SkidpadCircle c;
  c.radius_m = radius;
  c.v_cmd_m_s = radius > 0 ? o.speed_m_s : 0.0;
  c.w_cmd_rad_s = commandedYawRate(o, radius);
  const RunConfig cfg = circleRun(base, o, radius);
  const double ramps = c.w_cmd_rad_s / o.yaw_accel_rad_s2 + c.v_cmd_m_s / o.accel_m_s2;
  std::vector<StepSample> held;
  const BackendResult run = runPhysics(cfg, [&](const StepSample& x) {
    if (x.t_s > ramps && x.t_s <= ramps + o.hold_s) held.push_back(x);
  });
  const double R = cfg.robot.wheel_radius_m, b = 0.5 * cfg.robot.track_m;
  const size_t n = std::max<size_t>(1, static_cast<size_t>(std::lround(o.window_s / cfg.dt_s)));
  const size_t windows = held.size() / n;
  // The first window that agrees with the one before it; else the last one.
  size_t k = windows > 0 ? windows - 1 : 0;
  for (size_t i = 1; i < windows; ++i)
    if (agree(windowMean(held, (i - 1) * n, i * n, R), windowMean(held, i * n, (i + 1) * n, R),
              c.w_cmd_rad_s)) {
      k = i;
      c.steady = true;
      break;
    }
  c.window_start_s = ramps + static_cast<double>(k * n) * cfg.dt_s;
  c.saturated = saturatedIn(run.saturation, c.window_start_s, c.window_start_s + o.window_s);
  c.measured = windowMean(held, k * n, std::min(held.size(), (k + 1) * n), R);
  derive(c.measured, b, R);
  c.model = modelCircle(cfg, c.v_cmd_m_s, c.w_cmd_rad_s);
  return c;
}

}  // namespace

std::string SkidpadCircle::whyNotUsable() const {
  std::string s = steady ? "" : "not steady";
  for (const auto& [bad, why] :
       {std::pair{saturated, "saturated"}, std::pair{!turned(), "not turning"}})
    if (bad) s += s.empty() ? why : std::string(", ") + why;
  return s;
}

CircleFigures modelCircle(const RunConfig& cfg, double v, double w) {
  const AnalyticParams p = lumpedAnalytic(cfg, Variant::Extended);
  const SkidSolver solver(p, kSlipRegularisation_m_s);
  const SkidSolution s = solver.solve(v, w, 0, 0, 0, nullptr);
  const double R = p.R_m;
  // Each wheel's axle torque on the circle: the per-wheel solution's, on the robot's own loads.
  // The pyramid's solution is the unicycle kinematics without forces; its torques are the
  // inverse dynamics' (exact for it), the side's shared by its two wheels.
  std::array<double, kWheels> tau{};
  if (p.contact_law == ContactLaw::Pyramid) {
    const InverseResult inv = inverseDynamics(p, v, w, 0, 0);
    for (int k = 0; k < kWheels; ++k)
      tau[k] = 0.5 * (isLeft(k) ? inv.tau_left_Nm : inv.tau_right_Nm);
  } else {
    for (int k = 0; k < kWheels; ++k) tau[k] = R * solver.axleForce(s, k);
  }
  CircleFigures f;
  f.v_m_s = v;
  f.w_rad_s = w;
  f.solved = s.converged;
  f.v_lateral_m_s = s.slip.v_lateral_m_s;
  f.u_left_m_s = s.slip.u_left_m_s;
  f.u_right_m_s = s.slip.u_right_m_s;
  const MotorParams& m = cfg.motor;
  auto busPower = [&m](double torque, double omega) {
    const double i = currentForTorque(m, torque, omega);
    return (m.Ra_ohm * i + m.Ke_V_s_per_rad * omega) * i;
  };
  for (const auto& [front, rear] :
       {std::pair{kFrontLeft, kRearLeft}, std::pair{kFrontRight, kRearRight}}) {
    const double om_f = s.slip.u_wheel_m_s[front] / R, om_r = s.slip.u_wheel_m_s[rear] / R;
    (front == kFrontLeft ? f.tau_left_Nm : f.tau_right_Nm) = tau[front] + tau[rear];
    f.wheel_power_W += tau[front] * om_f + tau[rear] * om_r;
    // A motor a wheel at its own speed, or one a side carrying both wheels (chained, one speed).
    f.bus_power_W += cfg.drive == DriveTopology::PerWheel
                         ? busPower(tau[front], om_f) + busPower(tau[rear], om_r)
                         : busPower(tau[front] + tau[rear], 0.5 * (om_f + om_r));
  }
  return derive(f, 0.5 * p.L_m, R);
}

RunConfig circleRun(const RunConfig& base, const SkidpadOptions& o, double radius) {
  RunConfig cfg = base;
  const double w = commandedYawRate(o, radius);
  cfg.profile = radius > 0 ? arc(o.speed_m_s, radius, o.accel_m_s2, o.yaw_accel_rad_s2, o.hold_s)
                           : turnInPlace(w, o.yaw_accel_rad_s2, o.hold_s);
  return cfg;
}

SkidpadResult runSkidpad(const RunConfig& base, const SkidpadOptions& o) {
  SkidpadResult r;
  r.contact_law = contactLawName(base.physics.contact_law);
  r.track_m = base.robot.track_m;
  r.wheel_radius_m = base.robot.wheel_radius_m;
  r.half_wheelbase_m = base.robot.halfWheelbase();
  r.circles.push_back(driveCircle(base, o, 0.0));
  for (const double radius : o.radii_m) r.circles.push_back(driveCircle(base, o, radius));
  return r;
}

}  // namespace amr
