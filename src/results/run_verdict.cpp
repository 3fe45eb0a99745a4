#include "results/run_verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/units.h"
#include "config/run_config.h"
#include "results/run_result.h"
#include "results/traction_check.h"
#include "sizing/motor_sizing.h"

namespace amr {
namespace {

std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
  return buf;
}

// [s] the union of the saturation intervals: the time at least one motor was limited.
double limitedTime_s(std::vector<SaturationInterval> iv) {
  std::sort(iv.begin(), iv.end(), [](const SaturationInterval& x, const SaturationInterval& y) {
    return x.t_start_s < y.t_start_s;
  });
  double total = 0, end = -1e300;
  for (const auto& s : iv) {
    const double from = std::max(s.t_start_s, end);
    if (s.t_end_s > from) total += s.t_end_s - from;
    end = std::max(end, s.t_end_s);
  }
  return total;
}

// The run was asked to drive until the pack is empty: its cutoff is the end asked for.
bool untilEmpty(const MissionOptions& m) { return m.enabled && m.repeat == 0 && m.until_soc <= 0; }

// The drives the run was asked for were all delivered before the pack emptied (in the last
// dwell, or on the single run's last step): the commanded end was reached. Never for a run until
// a state of charge or the cutoff, which has no count to deliver.
bool driveDelivered(const MissionOptions& m, const BatteryReport& B) {
  if (m.enabled && m.repeat == 0) return false;
  return B.missions_completed >= (m.enabled ? m.repeat : 1);
}

// A battery that emptied before the run's end: a note for a run asked to run until empty whose
// pack reached its cutoff, or whose drive was delivered; else a warning.
void judgeBattery(const RunConfig& cfg, BackendResult& r) {
  const BatteryReport& B = r.battery;
  const MissionOptions& m = cfg.mission;
  const bool delivered = driveDelivered(m, B);
  // A drive delivered and no record of its period's end: the pack emptied at rest, in a dwell.
  const bool at_rest = B.missions_completed > static_cast<int>(B.missions.size());
  // What emptied it (run_accumulator.cpp): a collapse, the charge itself, or the cutoff voltage.
  std::string msg = B.collapsed        ? "the battery collapsed (the drive asked for more power "
                                         "than it can give)"
                    : B.soc_end <= 0.0 ? "the battery's charge ran out"
                                       : "the battery reached its cutoff voltage";
  // SoC a rounding below 0 on the step that emptied it: shown as 0.
  msg += format(" at t = %.1f s (%.2f h), SoC %.3f, ", B.time_to_empty_s,
                B.time_to_empty_s / 3600.0, std::max(B.soc_end, 0.0));
  if (m.enabled)
    msg += format("after %.0f mission(s)", B.missions_completed) +
           (m.repeat > 0 ? format(" of the %.0f asked", m.repeat) : "");
  else
    msg += delivered ? "at the end of the commanded profile"
                     : "before the end of the commanded profile";
  if (at_rest)
    msg += "; the run stopped at rest in the dwell after a mission";
  else if (!delivered)
    msg += std::string("; the run stopped ") + (m.enabled ? "mid-mission" : "short of it") +
           format(", %.3f m from the pose commanded then", r.final_pose_error_m);
  const bool as_asked = !B.collapsed && (untilEmpty(m) || delivered);
  (as_asked ? r.notes : r.warnings).push_back({"battery_empty", msg});
}

// An analytic backend drove what the floor cannot carry (results/traction_check.h): its arrival is
// not believed, and the run did not do what was asked.
void judgeTraction(const RunConfig& cfg, BackendResult& r) {
  if (r.id.physics()) return;  // contact physics slips where the floor gives out
  const AnalyticParams p = lumpedAnalytic(cfg, r.id.variant);
  const TractionCheck c = checkTraction(p, cfg.profile, cfg.start, cfg.dt_s);
  if (!c.exceeded()) return;
  const TractionLimits l = tractionLimits(p);
  const Command& k = c.first_excess;
  r.arrived = false;
  r.warnings.push_back(
      {"traction_exceeded",
       format("first at t = %.2f s, where the plan asks dv/dt = %.3g m/s2, v*w = %.3g m/s2, ",
              c.first_excess_t_s, k.dv_m_s2, k.v_m_s * k.w_rad_s) +
           format("dw/dt = %.3g rad/s2; at its peak (t = %.2f s) %.3g x what the floor's friction "
                  "gives",
                  k.dw_rad_s2, c.peak_t_s, c.peak_demand) +
           format(" (mu*g = %.3g m/s2 alone, mu*m*g*b/Iz = %.3g rad/s2 alone): this model does not "
                  "limit it; a robot's wheels slip and it does not follow the route",
                  l.accel_m_s2, l.yaw_accel_rad_s2)});
}

}  // namespace

GoalTolerance goalTolerance(const RobotModel& robot) {
  return {kGoalPositionFraction * std::max(robot.wheelbase_m, robot.track_m),
          kGoalHeadingTolerance_rad};
}

const char* wheelName(int wheel) {
  static const char* kNames[kWheels] = {"front_left", "rear_left", "front_right", "rear_right"};
  return kNames[wheel];
}

// For a run that saturated although motor sizing passed: what the plan asked when it first did,
// and which of it the sizing cases (one peak at a time, the extended model's steady torques) did
// not see. "" when sizing found the motor undersized (the run was warned of it before it ran).
std::string unseenBySizing(const RunConfig& cfg, double t_s) {
  if (sizeMotors(cfg).undersized() || cfg.profile.duration() <= 0) return "";
  const Command c = cfg.profile.sample(std::fmod(t_s, cfg.profile.duration()));
  const bool turning = std::abs(c.w_rad_s) > 0 || std::abs(c.dw_rad_s2) > 0,
             moving = std::abs(c.v_m_s) > 0 || std::abs(c.dv_m_s2) > 0;
  const std::string asked =
      format("v = %.3g m/s", c.v_m_s) + format(", w = %.3g rad/s", c.w_rad_s) +
      format(", dv/dt = %.3g m/s2", c.dv_m_s2) + format(", dw/dt = %.3g rad/s2", c.dw_rad_s2);
  return "; motor sizing passed, checking one peak at a time with the extended model's steady "
         "torques, but here the plan asked " +
         asked +
         (turning && moving
              ? ": a turn and a drive at once, which no sizing case combines"
              : ": a motion a sizing case covers, so the plant or the speed loop's transient "
                "needed more than the model's steady torque");
}

namespace {

// Under a control period: the loop's one step at a limit, which its next step already corrects
// (1e-9: the interval's ends are sums of steps, a rounding above dt).
bool momentary(const SaturationInterval& s, double dt_s) {
  return s.t_end_s - s.t_start_s <= dt_s * (1 + 1e-9);
}

}  // namespace

SaturationCost saturationCost(const RunConfig& cfg, const BackendResult& r) {
  SaturationCost c;
  c.limited_s = limitedTime_s(r.saturation);
  for (const SaturationInterval& s : r.saturation)
    if (!momentary(s, cfg.dt_s)) {
      c.error_growth_m += s.error_growth_m;
      c.heading_growth_rad += s.heading_growth_rad;
    }
  const GoalTolerance tol = goalTolerance(cfg.robot);
  c.visible_m = kSaturationVisibleShare * tol.position_m;
  c.visible_rad = kSaturationVisibleShare * tol.heading_rad;
  return c;
}

namespace {

// A limit the route did not see: a note with its duration and what it cost.
void noteMomentarySaturation(const SaturationCost& c, BackendResult& r) {
  r.notes.push_back(
      {"motor_saturation",
       std::to_string(r.saturation.size()) + " interval(s) at a " + r.saturation.front().kind +
           " limit, first at t = " + format("%.3f s", r.saturation.front().t_start_s) + ", " +
           format("%.3f s in all", c.limited_s) +
           format("; the distance to the commanded pose grew by %.2g mm and its heading by "
                  "%.2g deg in them, below the %.3g mm and %.2g deg the route's tolerance would "
                  "see: momentary, not a failure",
                  1e3 * c.error_growth_m, radToDeg(c.heading_growth_rad), 1e3 * c.visible_m,
                  radToDeg(c.visible_rad))});
}

}  // namespace

void judgeRun(const RunConfig& cfg, BackendResult& r) {
  r.commanded_duration_s = cfg.profile.duration();
  r.commanded_distance_m = commandedDistance_m(cfg.profile);
  r.warnings.clear();
  r.notes.clear();
  const SaturationCost cost = saturationCost(cfg, r);
  if (!r.saturation.empty() && !cost.seen()) noteMomentarySaturation(cost, r);
  if (!r.saturation.empty() && cost.seen()) {
    std::string wheels;
    for (int k = 0; k < kWheels; ++k)
      if (std::any_of(r.saturation.begin(), r.saturation.end(),
                      [k](const SaturationInterval& s) { return s.wheel == k; }))
        wheels += std::string(wheels.empty() ? "" : ", ") + wheelName(k);
    const SaturationInterval& first = r.saturation.front();
    r.warnings.push_back({"motor_saturation",
                          std::to_string(r.saturation.size()) + " interval(s) at a " + first.kind +
                              " limit, first at t = " + format("%.2f s", first.t_start_s) + ", " +
                              format("%.2f s", limitedTime_s(r.saturation)) + " of " +
                              format("%.2f s", r.duration_s) + " in all (" + wheels +
                              "): the motors could not give what the plan asked" +
                              unseenBySizing(cfg, first.t_start_s)});
  }
  judgeTraction(cfg, r);
  if (r.battery.emptied) judgeBattery(cfg, r);
  // The end pose and speeds judge the end of what was commanded, which a run stopped by its
  // battery before its drive was delivered never reached.
  if (r.battery.emptied && !driveDelivered(cfg.mission, r.battery)) return;
  const GoalTolerance tol = goalTolerance(cfg.robot);
  const bool stood_still = r.commanded_distance_m > tol.position_m &&
                           r.distance_m < kMinDrivenFraction * r.commanded_distance_m;
  if (stood_still) {
    r.arrived = false;  // at the end pose only because the route ends where it began
    r.warnings.push_back(
        {"goal_missed", format("drove %.3f m of the %.3f m commanded: the robot did not follow the "
                               "route (its wheels could not move it)",
                               r.distance_m, r.commanded_distance_m)});
  } else if (r.final_pose_error_m > tol.position_m ||
             std::abs(r.final_heading_error_rad) > tol.heading_rad)
    r.warnings.push_back(
        {"goal_missed",
         format("ended %.3f m and %.1f deg from the goal (tolerance %.3f m, %.0f deg)",
                r.final_pose_error_m, radToDeg(r.final_heading_error_rad), tol.position_m,
                radToDeg(tol.heading_rad))});
  if (std::abs(r.final_speed_m_s) * kTimeOutHorizon_s > tol.position_m ||
      std::abs(r.final_yaw_rate_rad_s) * kTimeOutHorizon_s > tol.heading_rad)
    r.warnings.push_back(
        {"time_out",
         format("the run's time (the commanded %.2f s) ran out with the robot still moving at "
                "%.3f m/s, %.3f rad/s",
                r.duration_s, r.final_speed_m_s, r.final_yaw_rate_rad_s)});
}

}  // namespace amr
