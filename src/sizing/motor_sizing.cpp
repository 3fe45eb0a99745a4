#include "sizing/motor_sizing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analytic/kinematics.h"
#include "common/units.h"

namespace amr {
namespace {

// The profile's peaks: what the commanded motion asks at most (accelerations are constant over a
// piece, so speeds peak at piece ends).
struct Peaks {
  bool turns_in_place = false;
  double turn_w = 0, turn_dw = 0;  // in place: |ω|, |dω/dt|
  double v = 0, dv = 0;            // anywhere: |v|, |dv/dt|
  Command fastest_wheel;           // driving (v ≠ 0): the highest wheel speed's v and ω
};

Peaks peaksOf(const Profile& p, double L_eff) {
  Peaks k;
  double fastest = -1;
  for (const ProfilePiece& q : p.pieces()) {
    const double v1 = q.v0_m_s + q.a_m_s2 * q.duration_s;
    const double w1 = q.w0_rad_s + q.alpha_rad_s2 * q.duration_s;
    const bool in_place = q.v0_m_s == 0 && q.a_m_s2 == 0;
    if (in_place && (q.w0_rad_s != 0 || q.alpha_rad_s2 != 0)) {
      k.turns_in_place = true;
      k.turn_w = std::max({k.turn_w, std::abs(q.w0_rad_s), std::abs(w1)});
      k.turn_dw = std::max(k.turn_dw, std::abs(q.alpha_rad_s2));
    }
    k.v = std::max({k.v, std::abs(q.v0_m_s), std::abs(v1)});
    k.dv = std::max(k.dv, std::abs(q.a_m_s2));
    for (const auto& [v, w] : {std::pair{q.v0_m_s, q.w0_rad_s}, std::pair{v1, w1}}) {
      const double rim = std::abs(v) + 0.5 * L_eff * std::abs(w);
      if (v != 0 && rim > fastest) {
        fastest = rim;
        k.fastest_wheel = {v, w, 0, 0};
      }
    }
  }
  return k;
}

struct Supply {
  TorqueLaw law;
  MotorParams m;
  double V, i_limit;
  // τ(ω): the most torque the motor gives at speed ω >= 0.
  double torqueAt(double w) const {
    const double i = std::min((V - m.Ke_V_s_per_rad * w) / m.Ra_ohm, i_limit);
    return i > 0 ? law.torque(i, std::max(w, m.friction_speed_eps_rad_s)) : 0.0;
  }
  // ω(τ): the highest speed at which it still gives τ >= 0 (0 if τ is beyond the stall torque).
  double speedAt(double tau) const {
    const double i = law.current(tau, m.friction_speed_eps_rad_s);
    if (i > i_limit) return 0.0;
    return std::max(0.0, (V - m.Ra_ohm * i) / m.Ke_V_s_per_rad);
  }
};

}  // namespace

const char* sizingCaseName(SizingCase c) {
  switch (c) {
    case SizingCase::InPlaceTurn:
      return "in-place turn";
    case SizingCase::Acceleration:
      return "acceleration";
    case SizingCase::Grade:
      return "grade";
    default:
      return "top speed";
  }
}

bool MotorSizing::undersized() const {
  return std::any_of(cases.begin(), cases.end(), [](const SizingPoint& p) { return !p.ok; });
}

double sizingSupply_V(const RunConfig& cfg) { return cfg.driver.supply_V; }

MotorSizing sizeMotors(const RunConfig& cfg) {
  MotorSizing s;
  s.supply_V = sizingSupply_V(cfg);
  s.current_limit_A = cfg.driver.current_limit_A;
  const Supply supply{TorqueLaw(cfg.motor), cfg.motor, s.supply_V, s.current_limit_A};
  s.stall_torque_Nm = supply.torqueAt(0);
  s.no_load_speed_rad_s = supply.speedAt(0);
  // The motors of a side share its torque (the lumped model's side totals): two, or per side one
  // that gives it all.
  s.motors = motorCount(cfg.drive);
  s.wheels_per_motor = wheelsPerMotor(cfg.drive);
  const double motors_per_side = motorsPerSide(cfg.drive);

  const AnalyticCoeffs c = coefficients(lumpedAnalytic(cfg, Variant::Extended));
  const Peaks k = peaksOf(cfg.profile, c.L_m);
  const double uphill = cfg.floor.grade_heading_rad;
  auto point = [&](SizingCase kind, const Command& cmd) {
    SizingPoint p;
    p.kind = kind;
    p.v_m_s = cmd.v_m_s;
    p.w_rad_s = cmd.w_rad_s;
    p.dv_m_s2 = cmd.dv_m_s2;
    p.dw_rad_s2 = cmd.dw_rad_s2;
    const InverseResult inv =
        inverseDynamics(c, cmd.v_m_s, cmd.w_rad_s, cmd.dv_m_s2, cmd.dw_rad_s2, uphill);
    const SideSpeeds w = wheelSpeedsFor(cmd.v_m_s, cmd.w_rad_s, c.R_m, c.L_m);
    double worst_margin = 1e300;
    for (const auto& [tau_side, speed] :
         {std::pair{inv.tau_left_Nm, w.left_rad_s}, std::pair{inv.tau_right_Nm, w.right_rad_s}}) {
      // A motor driving backwards is the mirror image of one driving forwards.
      const double sign = speed < 0 || (speed == 0 && tau_side < 0) ? -1.0 : 1.0;
      const double tau = sign * tau_side / motors_per_side, spd = sign * speed;
      const double available = supply.torqueAt(spd);
      if (available - tau < worst_margin) {
        worst_margin = available - tau;
        p.torque_needed_Nm = tau;
        p.speed_needed_rad_s = spd;
        p.torque_available_Nm = available;
        p.speed_available_rad_s = supply.speedAt(std::max(tau, 0.0));
      }
    }
    p.ok = worst_margin >= 0;
    s.cases.push_back(p);
  };
  if (k.turns_in_place) point(SizingCase::InPlaceTurn, {0, k.turn_w, 0, k.turn_dw});
  if (k.v > 0) point(SizingCase::Acceleration, {k.v, 0, k.dv, 0});
  if (cfg.floor.grade_rad > 0) point(SizingCase::Grade, {k.v, 0, 0, 0});
  if (k.v > 0) point(SizingCase::TopSpeed, k.fastest_wheel);
  return s;
}

std::string sizingReport(const MotorSizing& s, const std::string& scenario,
                         const std::string& motor_file) {
  std::string out;
  char b[512];
  for (const SizingPoint& p : s.cases) {
    if (p.ok) continue;
    std::snprintf(b, sizeof b,
                  "%s: motor undersized for the %s (v %.3g m/s, w %.3g rad/s, dv/dt %.3g m/s^2, "
                  "dw/dt %.3g rad/s^2): needs %.3f N*m at %.2f rad/s (%.0f rpm) per motor; "
                  "at %.3g V it gives %.3f N*m at that speed",
                  scenario.c_str(), sizingCaseName(p.kind), p.v_m_s, p.w_rad_s, p.dv_m_s2,
                  p.dw_rad_s2, p.torque_needed_Nm, p.speed_needed_rad_s,
                  radPerSToRpm(p.speed_needed_rad_s), s.supply_V, p.torque_available_Nm);
    out += b;
    if (p.speed_available_rad_s > 0)
      std::snprintf(b, sizeof b, ", and %.3f N*m only up to %.2f rad/s (%.0f rpm)\n",
                    p.torque_needed_Nm, p.speed_available_rad_s,
                    radPerSToRpm(p.speed_available_rad_s));
    else
      std::snprintf(b, sizeof b, "; %.3f N*m is beyond its stall torque\n", p.torque_needed_Nm);
    out += b;
  }
  if (out.empty()) return out;
  std::snprintf(b, sizeof b,
                "%s: the motor (%s) at %.3g V: stall torque %.3f N*m, no-load speed %.2f rad/s "
                "(%.0f rpm), %d motors; check a larger one with `amrtwin motor DATASHEET.yaml`, "
                "or lower the limits or raise driver.supply_V\n",
                scenario.c_str(), motor_file.c_str(), s.supply_V, s.stall_torque_Nm,
                s.no_load_speed_rad_s, radPerSToRpm(s.no_load_speed_rad_s), s.motors);
  return out + b;
}

}  // namespace amr
