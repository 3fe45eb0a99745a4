#include "report/diff_drive_yaml.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace amr {
namespace {

// A ROS 2 parameter is typed by how its YAML scalar reads: "1" is an integer and a double
// parameter refuses it. Every double is written with a decimal point or an exponent.
std::string rosDouble(double x, const char* format = "%.6g") {
  char b[40];
  std::snprintf(b, sizeof b, format, x);
  std::string s = b;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

// x > 0 to 6 significant digits, rounded down: a limit written is never above the one measured.
std::string rosDoubleDown(double x) {
  const double step = std::pow(10.0, std::floor(std::log10(x)) - 5);
  double y = std::floor(x / step) * step;
  while (std::strtod(rosDouble(y).c_str(), nullptr) > x) y -= step;  // the decimal's rounding
  return rosDouble(y);
}

std::string quotedList(const RobotModel& robot, bool left) {
  std::string s = "[";
  for (int k = 0; k < kWheels; ++k)
    if (isLeft(k) == left) s += (s.size() > 1 ? ", \"" : "\"") + robot.wheels[k].joint + "\"";
  return s + "]";
}

// `key: value`, or a map's `key:` when value is empty.
std::string line(int indent, const std::string& key, const std::string& value) {
  return std::string(indent, ' ') + key + (value.empty() ? ":" : ": " + value) + "\n";
}

// A side's limits: max and min velocity, max acceleration and deceleration (the deceleration
// negative, as the controller's validation asks), each rounded down in magnitude.
std::string limitBlock(const char* axis, const char* component, double v_max, double a_max) {
  return line(4, axis, "") + line(6, component, "") +
         line(8, "max_velocity", rosDoubleDown(v_max)) +
         line(8, "min_velocity", "-" + rosDoubleDown(v_max)) +
         line(8, "max_acceleration", rosDoubleDown(a_max)) +
         line(8, "max_deceleration", "-" + rosDoubleDown(a_max));
}

std::string limitsComment(const Feasibility& f, const std::string& source) {
  char b[768];
  if (f.max_scale <= 0) {
    std::snprintf(b, sizeof b,
                  "# No velocity or acceleration limits: %s stops %s even at %.2g x its limits.\n",
                  f.bound_by.c_str(), source.c_str(), kMinScale);
    return b;
  }
  const std::string physics = f.physics_failure.empty()
                                  ? "contact physics followed the route there without a warning"
                                  : "contact physics did NOT follow the route there (" +
                                        f.physics_failure + "): lower them";
  std::snprintf(b, sizeof b,
                "# Velocity and acceleration limits: %s's limits x %.3g, rounded down: %s\n"
                "# (checks: motor sizing, the floor's friction, the extended model's motors, "
                "contact physics);\n# %s.\n%s%s%s",
                source.c_str(), f.max_scale,
                f.bounded ? "the fastest that passes every check"
                          : "the search's upper bound, where every check still passed",
                physics.c_str(), f.bounded ? "# Above it: " : "",
                f.bounded ? f.bound_by.c_str() : "", f.bounded ? ".\n" : "");
  return b;
}

}  // namespace

LimitsSource limitsSource(const std::string& scenario, const Profile& route) {
  LimitsSource l{scenario, false, false};
  for (const ProfilePiece& p : route.pieces()) {
    l.drives = l.drives || p.v0_m_s != 0 || p.a_m_s2 != 0;
    l.turns = l.turns || p.w0_rad_s != 0 || p.alpha_rad_s2 != 0;
  }
  return l;
}

std::string diffDriveYaml(const SkidpadResult& r, const RobotModel& robot, const Feasibility& f,
                          const LimitsSource& limits) {
  const SkidpadCircle& in_place = r.circles.front();
  double lo = 1e300, hi = -1e300;
  std::string radii;
  for (size_t i = 1; i < r.circles.size(); ++i)
    if (r.circles[i].usable()) {
      lo = std::min(lo, r.circles[i].measured.track_ratio);
      hi = std::max(hi, r.circles[i].measured.track_ratio);
      radii += (radii.empty() ? "" : ", ") + rosDouble(r.circles[i].radius_m, "%.3g");
    }
  const std::string name = kDiffDriveControllerName;
  std::string s = "# ROS 2 ros2_controllers diff_drive_controller for " + robot.description.name +
                  ", written by amrtwin characterize\n# (contact law " + r.contact_law +
                  "). Names and types: the controller's diff_drive_controller_parameter.yaml\n"
                  "# (ros2_controllers commit 94e74de: ROS 2 Jazzy and newer). On Humble the "
                  "limits below are\n# read only beside has_velocity_limits and "
                  "has_acceleration_limits: true.\n";
  char b[512];
  if (in_place.usable()) {
    std::snprintf(b, sizeof b,
                  "# wheel_separation_multiplier: effective / geometric track measured in place "
                  "at %.3g rad/s.\n",
                  in_place.w_cmd_rad_s);
    s += b;
  }
  if (!radii.empty()) {
    std::snprintf(b, sizeof b,
                  "# On the usable circles of %s m it measured %.4f-%.4f (characterize.csv, "
                  "track_ratio).\n",
                  radii.c_str(), lo, hi);
    s += b;
  }
  s += limitsComment(f, limits.scenario);
  for (const auto& [reached, what] : {std::pair{limits.drives, "linear.x (the route never drives)"},
                                      std::pair{limits.turns, "angular.z (the route never turns)"}})
    if (f.max_scale > 0 && !reached) s += std::string("# No limits on ") + what + ".\n";
  s += "controller_manager:\n  ros__parameters:\n" + line(4, name, "") +
       line(6, "type", "diff_drive_controller/DiffDriveController");
  s += name + ":\n  ros__parameters:\n";
  s += line(4, "left_wheel_names", quotedList(robot, true));
  s += line(4, "right_wheel_names", quotedList(robot, false));
  s += line(4, "wheel_separation", rosDouble(r.track_m));
  s += line(4, "wheel_radius", rosDouble(r.wheel_radius_m));
  if (in_place.usable())
    s += line(4, "wheel_separation_multiplier", rosDouble(in_place.measured.track_ratio, "%.4f"));
  else
    s += "    # wheel_separation_multiplier: not measured, the in-place circle was " +
         in_place.whyNotUsable() + " (the controller's default 1.0 is wrong for a skid-steer)\n";
  s += line(4, "left_wheel_radius_multiplier", "1.0");
  s += line(4, "right_wheel_radius_multiplier", "1.0");
  s += line(4, "odom_frame_id", "\"odom\"");
  s += line(4, "base_frame_id", "\"" + robot.description.root_link + "\"");
  if (f.max_scale > 0) {
    const MotionLimits& l = f.limits_at_max;
    if (limits.drives) s += limitBlock("linear", "x", l.v_max_m_s, l.a_max_m_s2);
    if (limits.turns) s += limitBlock("angular", "z", l.w_max_rad_s, l.alpha_max_rad_s2);
  }
  return s;
}

}  // namespace amr
