#include "replay/replay.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "common/angles.h"
#include "common/input_error.h"
#include "common/interrupt.h"
#include "config/run_config_check.h"
#include "loop/analytic_plant.h"
#include "loop/wheel_drive.h"
#include "physics/physics_backend.h"
#include "replay/wheel_smoothing.h"

namespace amr {
namespace {

// The plant a backend replays on, and the controller's feed-forward model for it.
std::unique_ptr<Plant> makePlant(const RunConfig& cfg, const BackendId& backend) {
  if (backend.physics()) return makeBulletPlant(cfg);
  if (backend.variant == cfg.variant) return std::make_unique<AnalyticPlant>(cfg);
  RunConfig other = cfg;  // the other analytic variant: same robot, same friction
  other.variant = backend.variant;
  return std::make_unique<AnalyticPlant>(other);
}

AnalyticParams feedforwardFor(const RunConfig& cfg, const BackendId& backend) {
  // Model-matched for the analytic plant (each variant inverts itself), as runAnalytic does; the
  // controller's model for physics, as runPhysics does.
  return lumpedAnalytic(cfg, backend.physics() ? cfg.feedforward : backend.variant);
}

// The two series the wheels follow, checked to be there: the commands as they are, the measured
// speeds smoothed (replay/wheel_smoothing.h) unless the options say not to.
struct Targets {
  std::vector<double> left, right;
  bool smoothed = false;
  double quantum_rad_s = 0;  // the measured speeds' quantum (replay/wheel_smoothing.h)
};
Targets targetsOf(const LogSegment& seg, ReplayInput input, const ReplayOptions& options,
                  double wheel_radius_m) {
  const bool wheels = input == ReplayInput::Wheels;
  const std::vector<double>& left = wheels ? seg.wheel_left_rad_s : seg.cmd_left_rad_s;
  const std::vector<double>& right = wheels ? seg.wheel_right_rad_s : seg.cmd_right_rad_s;
  if (left.size() != seg.size() || right.size() != seg.size() || seg.size() < 2)
    throw InputError({seg.source, static_cast<int>(seg.first_line),
                      wheels ? "wheel_left_rad_s" : "cmd_left_rad_s"},
                     std::string("a segment of two or more samples with ") +
                         (wheels ? "measured wheel speeds (--input wheels)"
                                 : "wheel-speed commands (--input commands)"),
                     "segment " + std::to_string(seg.id) + " of " + std::to_string(seg.size()) +
                         " samples without them");
  const double h =
      wheels && options.smooth_wheel_speeds ? smoothingHalfWidth_s(seg, wheel_radius_m) : 0.0;
  const bool smooth = wheels && options.smooth_wheel_speeds;
  return {smoothedSeries(seg.t_s, left, h), smoothedSeries(seg.t_s, right, h), smooth,
          smooth ? std::max(speedQuantum(left), speedQuantum(right)) : 0.0};
}

// The yaw rates over which the skid moment's sign is ramped, in quanta of the side speeds'
// difference: the smoothed speeds keep about a twentieth of a quantum of noise (σ ≈ 0.1·q·Δt/h,
// replay/wheel_smoothing.h), so over 4 quanta the ramp's moment in a straight run keeps ~1 % of
// the skid moment (on the smooth route 15 mA a side) rather than ~5 % over one; a turn of the
// routes (2.7 rad/s, against 4 quanta = 0.13 rad/s there) is past it within 50 ms of its start.
constexpr double kYawSignBand = 4.0;

// What the motors carry along the measured motion: the inverse model (16)-(21) at the body speeds
// and accelerations the smoothed side speeds w, dw give by (4)-(5) with the model's track, each
// side's torque shared by its motors and turned into current by the motor's law. Coulomb's skid
// moment M·sgn(ω) of (17) is ramped over kYawSignBand times the yaw rate one quantum of the side
// speeds' difference makes, R·q/L: a yaw rate the encoders barely resolve, and the exact sign would
// turn their noise in a straight run into the full moment either way (a model that follows measured
// wheels through its stiff Coulomb contact does that: ±1.5 A side currents flipping sample to
// sample where the robot drew 0.5 A). Side currents [A], left and right.
std::array<double, 2> inverseSideCurrents(const AnalyticCoeffs& c, const RunConfig& cfg,
                                          const SideSpeeds& w, const SideSpeeds& dw, double heading,
                                          double quantum_rad_s) {
  double v, om, dv, dom;
  bodySpeedsFrom(w, c.R_m, c.L_m, v, om);
  bodySpeedsFrom(dw, c.R_m, c.L_m, dv, dom);
  InverseResult inv = inverseDynamics(c, v, om, dv, dom, heading);
  const TurnFigures t = turnFigures(c, om);
  const double band = kYawSignBand * c.R_m * quantum_rad_s / c.L_m;
  if (band > 0 && std::abs(om) < band) {
    const double moment = t.M_slide_Nm * (om / band - sgn(om));  // the ramp in place of sgn
    inv.F_right_N += moment / t.L_m;
    inv.F_left_N -= moment / t.L_m;
  }
  const double per_side = motorsPerSide(cfg.drive);
  return {per_side * currentForTorque(cfg.motor, inv.F_left_N * c.R_m / per_side, w.left_rad_s),
          per_side * currentForTorque(cfg.motor, inv.F_right_N * c.R_m / per_side, w.right_rad_s)};
}

// a ∘ b for planar poses.
Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta_rad), s = std::sin(a.theta_rad);
  return {a.x_m + c * b.x_m - s * b.y_m, a.y_m + s * b.x_m + c * b.y_m, a.theta_rad + b.theta_rad};
}
Pose2 inverse(const Pose2& a) {
  const double c = std::cos(a.theta_rad), s = std::sin(a.theta_rad);
  return {-c * a.x_m - s * a.y_m, s * a.x_m - c * a.y_m, -a.theta_rad};
}

// Records the plant's state at the log's sample times, in the log's frame: the motors' currents
// and voltages of the step just taken, the battery's (an ideal bus: its supply and the bus
// current).
class TraceWriter {
 public:
  TraceWriter(ReplayTrace& trace, size_t n, const Pose2& log_start, const Pose2& plant_start,
              const RunConfig& cfg)
      : tr_(trace),
        to_log_(compose(log_start, inverse(plant_start))),
        cos_(std::cos(to_log_.theta_rad)),
        sin_(std::sin(to_log_.theta_rad)),
        plant_yaw_(plant_start.theta_rad),
        cfg_(cfg) {
    for (std::vector<double>* v :
         {&tr_.t_s, &tr_.x_m, &tr_.y_m, &tr_.yaw_rad, &tr_.vx_m_s, &tr_.vy_m_s, &tr_.yaw_rate_rad_s,
          &tr_.current_left_A, &tr_.current_right_A, &tr_.voltage_left_V, &tr_.voltage_right_V,
          &tr_.battery_V, &tr_.battery_A})
      v->reserve(n);
  }

  void record(double t, const Plant& plant, const std::array<WheelStep, kWheels>& wheels,
              double battery_V, double battery_A) {
    const Pose2 p = plant.pose();
    // Unwrapped: the plant's heading (physics: atan2, wrapped) moved by less than π since the
    // last sample.
    double turn = p.theta_rad - plant_yaw_;
    if (std::abs(turn) > kPi) turn = std::remainder(turn, 2 * kPi);
    plant_yaw_ += turn;
    const Twist tw = plant.twist();
    tr_.t_s.push_back(t);
    tr_.x_m.push_back(to_log_.x_m + cos_ * p.x_m - sin_ * p.y_m);
    tr_.y_m.push_back(to_log_.y_m + sin_ * p.x_m + cos_ * p.y_m);
    tr_.yaw_rad.push_back(to_log_.theta_rad + plant_yaw_);
    tr_.vx_m_s.push_back(tw.v_m_s);
    tr_.vy_m_s.push_back(tw.v_lateral_m_s);
    tr_.yaw_rate_rad_s.push_back(tw.w_rad_s);
    double i[2] = {0, 0};
    for (int k = 0; k < kWheels; ++k)
      if (carriesMotor(cfg_.drive, k)) i[isLeft(k) ? 0 : 1] += wheels[k].motor.i_mean_A;
    tr_.current_left_A.push_back(i[0]);
    tr_.current_right_A.push_back(i[1]);
    tr_.voltage_left_V.push_back(wheels[kFrontLeft].command.V);
    tr_.voltage_right_V.push_back(wheels[kFrontRight].command.V);
    tr_.battery_V.push_back(battery_V);
    tr_.battery_A.push_back(battery_A);
  }

 private:
  ReplayTrace& tr_;
  Pose2 to_log_;  // the plant's frame in the log's
  double cos_, sin_;
  double plant_yaw_;
  const RunConfig& cfg_;
};

// The motors' electrical power [W] over the step just taken (the driver's bus, net of
// regeneration), and whether one was at a limit.
double busPower(const RunConfig& cfg, const std::array<WheelStep, kWheels>& wheels, bool& limited) {
  double P = 0;
  for (int k = 0; k < kWheels; ++k)
    if (carriesMotor(cfg.drive, k)) {
      P += wheels[k].command.V * wheels[k].motor.i_mean_A;
      limited = limited || wheels[k].command.voltage_saturated || wheels[k].command.current_limited;
    }
  return P;
}

}  // namespace

ReplayTrace replaySegment(const RunConfig& cfg, const LogSegment& seg, const BackendId& backend,
                          ReplayInput input) {
  return replaySegment(cfg, seg, backend, input, ReplayOptions{});
}

ReplayTrace replaySegment(const RunConfig& cfg, const LogSegment& seg, const BackendId& backend,
                          ReplayInput input, const ReplayOptions& options) {
  validate(cfg);
  const Targets target = targetsOf(seg, input, options, cfg.robot.wheel_radius_m);
  const double dt = cfg.dt_s;
  const std::unique_ptr<Plant> plant = makePlant(cfg, backend);
  const AnalyticCoeffs ff = coefficients(feedforwardFor(cfg, backend));
  WheelDrive drive(cfg);
  const bool battery_model = !cfg.battery.model.ideal;
  Battery battery(cfg.battery.model, cfg.driver.supply_V, dt);
  DriverLimits driver = cfg.driver;
  bool limited = false;

  // The feed-forward at a command point: the inverse model (16)-(21) at the body speeds the side
  // targets w [rad/s], changing at dw [rad/s²], give by (4)-(5) with its track. Evaluated once a
  // log sample interval (at its middle), not every step: the calibration replays a log thousands
  // of times, and the model's Coulomb terms make it the loop's costliest part.
  auto feedforward = [&](const SideSpeeds& w, const SideSpeeds& dw) {
    InverseResult inv;
    if (!cfg.use_feedforward) return inv;
    double v, om, dv, dom;
    bodySpeedsFrom(w, ff.R_m, ff.L_m, v, om);
    bodySpeedsFrom(dw, ff.R_m, ff.L_m, dv, dom);
    return inverseDynamics(ff, v, om, dv, dom, plant->pose().theta_rad);
  };
  // One step towards the side targets w with the feed-forward inv; the battery current [A].
  auto step = [&](const SideSpeeds& w, const InverseResult& inv) {
    drive.step(*plant, driver, w, inv.tau_left_Nm, inv.tau_right_Nm);
    const double P = busPower(cfg, drive.wheels(), limited);
    if (!battery_model) return P / driver.supply_V;
    const BatteryStep b = battery.step(P);
    driver.supply_V = battery.terminalVoltage();
    return b.I_A;
  };

  const long settle = backend.physics() ? std::lround(cfg.physics.settle_s / dt) : 0;
  const InverseResult at_rest = feedforward(SideSpeeds{}, SideSpeeds{});
  for (long s = 0; s < settle; ++s) step(SideSpeeds{}, at_rest);
  const SideSpeeds first{target.left[0], target.right[0]};
  const InverseResult held = feedforward(first, SideSpeeds{});
  const long spin_up = std::lround(options.spin_up_s / dt);
  double battery_A = 0;
  for (long s = 0; s < spin_up; ++s) battery_A = step(first, held);
  limited = false;  // the segment's own limits from here

  const size_t n = seg.size();
  const bool has_pose = seg.x_m.size() == n && seg.y_m.size() == n && seg.yaw_rad.size() == n;
  const Pose2 log_start = has_pose ? Pose2{seg.x_m[0], seg.y_m[0], seg.yaw_rad[0]} : Pose2{};
  ReplayTrace tr;
  tr.backend = backend;
  TraceWriter out(tr, n, log_start, plant->pose(), cfg);
  out.record(seg.t_s[0], *plant, drive.wheels(), driver.supply_V, battery_A);
  std::vector<double> heading{plant->pose().theta_rad};  // the plant's, at the samples
  heading.reserve(n);
  // The steps up to sample i: from the segment's start, so rounding does not add up.
  long done = 0;
  for (size_t i = 1; i < n; ++i) {
    if ((i & 255) == 0) throwIfInterrupted();
    const long until = std::lround((seg.t_s[i] - seg.t_s[0]) / dt);
    const long steps = until - done;
    const SideSpeeds a{target.left[i - 1], target.right[i - 1]}, b{target.left[i], target.right[i]};
    const double span_s = seg.t_s[i] - seg.t_s[i - 1];
    const SideSpeeds slope{(b.left_rad_s - a.left_rad_s) / span_s,
                           (b.right_rad_s - a.right_rad_s) / span_s};
    const InverseResult inv = feedforward(
        {0.5 * (a.left_rad_s + b.left_rad_s), 0.5 * (a.right_rad_s + b.right_rad_s)}, slope);
    for (long j = 0; j < steps; ++j) {
      const double f = (static_cast<double>(j) + 0.5) / static_cast<double>(steps);
      battery_A = step({a.left_rad_s + f * (b.left_rad_s - a.left_rad_s),
                        a.right_rad_s + f * (b.right_rad_s - a.right_rad_s)},
                       inv);
    }
    done = until;
    out.record(seg.t_s[i], *plant, drive.wheels(), driver.supply_V, battery_A);
    heading.push_back(plant->pose().theta_rad);
  }
  tr.saturated = limited;
  // Along measured wheels, the model's motor currents are its inverse along them (the plant's
  // own, through its stiff contact, answer the encoders' noise: inverseSideCurrents), and the
  // bus current their power at (13)'s steady voltage Ra·i + Ke·ω (the inductance's La·di/dt is
  // under 1 % of it at the routes' current changes) over the supply.
  const double per_side = motorsPerSide(cfg.drive);
  const auto busCurrent = [&](double i_side, double w_side, double supply_V) {
    const double i = i_side / per_side;
    return per_side * (cfg.motor.Ra_ohm * i + cfg.motor.Ke_V_s_per_rad * w_side) * i / supply_V;
  };
  if (target.smoothed && !backend.physics())  // physics' own contact gives its own currents
    for (size_t i = 0; i < n; ++i) {
      const size_t lo = i > 0 ? i - 1 : 0, hi = i + 1 < n ? i + 1 : n - 1;
      const double span_s = seg.t_s[hi] - seg.t_s[lo];
      const SideSpeeds w{target.left[i], target.right[i]},
          dw{(target.left[hi] - target.left[lo]) / span_s,
             (target.right[hi] - target.right[lo]) / span_s};
      const std::array<double, 2> i_side =
          inverseSideCurrents(ff, cfg, w, dw, heading[i], target.quantum_rad_s);
      tr.current_left_A[i] = i_side[0];
      tr.current_right_A[i] = i_side[1];
      tr.battery_A[i] = busCurrent(i_side[0], w.left_rad_s, tr.battery_V[i]) +
                        busCurrent(i_side[1], w.right_rad_s, tr.battery_V[i]);
    }
  return tr;
}

}  // namespace amr
