#include "loop/state_check.h"

#include <algorithm>
#include <cmath>

#include "common/input_error.h"
#include "control/derived_gains.h"

namespace amr {
namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr double kWheelSpeedMargin = 3;  // × the no-load speed at the supply voltage

// ∫|x| dt over a piece where x ramps linearly from x0 at slope dx: exact unless x changes sign,
// and an upper bound then.
double absIntegral(double x0, double dx, double duration_s) {
  return 0.5 * (std::abs(x0) + std::abs(x0 + dx * duration_s)) * duration_s;
}
}  // namespace

std::vector<StepLimit> timeStepLimits(const RunConfig& cfg, bool contact) {
  std::vector<StepLimit> out;
  if (contact) {
    double m = cfg.robot.wheels[0].mass_kg;
    for (const WheelInfo& w : cfg.robot.wheels) m = std::min(m, w.mass_kg);
    const double k = cfg.physics.contact_stiffness_N_per_m;
    const double period = kTwoPi * std::sqrt(m / k);
    out.push_back({period / kStepsPerContactPeriod,
                   "the contact stiffness: period 2*pi*sqrt(m/k) = " + showNumber(period) +
                       " s (wheel " + showNumber(m) + " kg, k = " + showNumber(k) + " N/m) over " +
                       showNumber(kStepsPerContactPeriod) + " steps"});
  }
  const AnalyticParams a = lumpedAnalytic(cfg, cfg.variant);
  const MotorParams& mp = cfg.motor;
  // The body's mass or yaw inertia as a motor's wheels feel it, whichever is lighter, and their
  // spin (control/derived_gains.h).
  const double J = motorLoopInertia_kgm2(a, cfg.drive);
  const double tau =
      J * mp.Ra_ohm / (mp.Kt_Nm_per_A() * (mp.Ke_V_s_per_rad + cfg.gains.Kp_V_per_rad_s));
  out.push_back({tau / kStepsPerDriveTimeConstant,
                 "the wheel speed loop: time constant J*Ra/(Kt*(Ke+Kp)) = " + showNumber(tau) +
                     " s over " + showNumber(kStepsPerDriveTimeConstant) + " steps"});
  std::sort(out.begin(), out.end(),
            [](const StepLimit& x, const StepLimit& y) { return x.dt_max_s < y.dt_max_s; });
  return out;
}

RunDiverged::RunDiverged(const std::string& backend, long step, double t_s,
                         const std::string& quantity, double value, double bound,
                         const std::string& cause)
    : std::runtime_error(backend + ": run stopped at step " + std::to_string(step) +
                         " (t = " + showNumber(t_s) + " s): " + quantity + " = " +
                         showNumber(value) + " beyond its physical bound " + showNumber(bound) +
                         "; likely cause: " + cause) {}

StateCheck::StateCheck(const RunConfig& cfg, std::string backend, bool contact)
    : backend_(std::move(backend)), start_(cfg.start) {
  const MotorParams& m = cfg.motor;
  const double V = cfg.driver.supply_V;
  wheel_speed_max_ = kWheelSpeedMargin * V / m.Ke_V_s_per_rad;
  current_max_ = (V + m.Ke_V_s_per_rad * wheel_speed_max_) / m.Ra_ohm;
  speed_max_ = wheel_speed_max_ * cfg.robot.wheel_radius_m;
  yaw_rate_max_ = 2 * speed_max_ / cfg.robot.track_m;
  double path_m = 0, turn_rad = 0;  // what the profile commands
  for (const ProfilePiece& k : cfg.profile.pieces()) {
    path_m += absIntegral(k.v0_m_s, k.a_m_s2, k.duration_s);
    turn_rad += absIntegral(k.w0_rad_s, k.alpha_rad_s2, k.duration_s);
  }
  distance_max_ = 2 * path_m + 1.0;
  // Every mission returns to its start pose, but its turns add up.
  heading_change_max_ = 2 * turn_rad * static_cast<double>(plannedMissions(cfg)) + 2 * kTwoPi;
  const StepLimit tightest = timeStepLimits(cfg, contact).front();
  cause_ = cfg.dt_s > tightest.dt_max_s
               ? "time step too large for " + tightest.reason +
                     ": use dt <= " + showNumber(tightest.dt_max_s) + " s"
               : "an input outside what the model was built for; the tightest step limit is " +
                     tightest.reason + " (dt <= " + showNumber(tightest.dt_max_s) + " s)";
}

void StateCheck::fail(long step, double t_s, const char* quantity, double value,
                      double bound) const {
  throw RunDiverged(backend_, step, t_s, quantity, value, bound, cause_);
}

void StateCheck::step(long step, double t_s, const Pose2& pose, double v_m_s, double w_rad_s,
                      const std::array<WheelStep, kWheels>& wheels) const {
  const double dx = pose.x_m - start_.x_m, dy = pose.y_m - start_.y_m;
  if (!(dx * dx + dy * dy <=
        distance_max_ * distance_max_))  // hypot only for the message: it is slow
    require(step, t_s, "distance from the start [m]", std::hypot(dx, dy), distance_max_);
  require(step, t_s, "heading change [rad]", pose.theta_rad - start_.theta_rad,
          heading_change_max_);
  require(step, t_s, "forward speed [m/s]", v_m_s, speed_max_);
  require(step, t_s, "yaw rate [rad/s]", w_rad_s, yaw_rate_max_);
  for (const WheelStep& w : wheels) {
    require(step, t_s, "wheel speed [rad/s]", w.w_rad_s, wheel_speed_max_);
    require(step, t_s, "motor current [A]", w.motor.i_end_A, current_max_);
  }
}

bool ledgerResidualWithinBound(const EnergyLedger& ledger) {
  return std::abs(ledger.residualFraction()) <= kLedgerResidualBound;
}

}  // namespace amr
