#include "cli/characterize_command.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "common/input_limits.h"
#include "io/csv_format.h"
#include "io/output_dir.h"
#include "report/picture_support.h"
#include "report/skidpad_chart.h"
#include "scenario/scenario.h"

namespace amr::cli {
namespace {

struct Field {
  const char* name;
  double CircleFigures::*member;
};
constexpr Field kFields[] = {
    {"v_m_s", &CircleFigures::v_m_s},
    {"v_lateral_m_s", &CircleFigures::v_lateral_m_s},
    {"w_rad_s", &CircleFigures::w_rad_s},
    {"u_left_m_s", &CircleFigures::u_left_m_s},
    {"u_right_m_s", &CircleFigures::u_right_m_s},
    {"effective_track_m", &CircleFigures::track_m},
    {"track_ratio", &CircleFigures::track_ratio},
    {"icr_left_y_m", &CircleFigures::icr_left_m},
    {"icr_right_y_m", &CircleFigures::icr_right_m},
    {"icr_x_m", &CircleFigures::icr_x_m},
    {"tau_left_Nm", &CircleFigures::tau_left_Nm},
    {"tau_right_Nm", &CircleFigures::tau_right_Nm},
    {"wheel_power_W", &CircleFigures::wheel_power_W},
    {"bus_power_W", &CircleFigures::bus_power_W},
    {"resistance_moment_Nm", &CircleFigures::resistance_moment_Nm},
};

nlohmann::json figuresJson(const CircleFigures& f) {
  nlohmann::json j;
  for (const Field& x : kFields) j[x.name] = f.*(x.member);
  return j;
}

nlohmann::json resultJson(const SkidpadResult& r, const std::string& scenario, double speed) {
  nlohmann::json j;
  j["scenario"] = scenario;
  j["contact_law"] = r.contact_law;
  j["arc_speed_m_s"] = speed;
  j["geometry"] = {{"track_m", r.track_m},
                   {"wheel_radius_m", r.wheel_radius_m},
                   {"half_wheelbase_m", r.half_wheelbase_m}};
  for (const SkidpadCircle& c : r.circles) {
    nlohmann::json d;
    for (const Field& x : kFields) d[x.name] = c.measured.*(x.member) - c.model.*(x.member);
    j["circles"].push_back({{"radius_m", c.radius_m},
                            {"v_cmd_m_s", c.v_cmd_m_s},
                            {"w_cmd_rad_s", c.w_cmd_rad_s},
                            {"steady", c.steady},
                            {"window_start_s", c.window_start_s},
                            {"yaw_rate_ratio", c.measured.w_rad_s / c.w_cmd_rad_s},
                            {"measured", figuresJson(c.measured)},
                            {"model", figuresJson(c.model)},
                            {"measured_minus_model", d}});
  }
  return j;
}

std::string resultCsv(const SkidpadResult& r) {
  std::string s = "radius_m,v_cmd_m_s,w_cmd_rad_s,steady";
  for (const char* who : {"physics", "model"})
    for (const Field& x : kFields) s += std::string(",") + who + "." + x.name;
  s += '\n';
  for (const SkidpadCircle& c : r.circles) {
    for (double x : {c.radius_m, c.v_cmd_m_s, c.w_cmd_rad_s, c.steady ? 1.0 : 0.0})
      appendNumber(s, x);
    for (const CircleFigures* f : {&c.measured, &c.model})
      for (const Field& x : kFields) appendNumber(s, f->*(x.member));
    s += '\n';
  }
  return s;
}

// The multiplier from the in-place circle (the tightest), with how it varies with the radius.
std::string diffDriveYaml(const SkidpadResult& r) {
  const SkidpadCircle& tight = r.circles.front();
  double lo = tight.measured.track_ratio, hi = lo;
  for (const SkidpadCircle& c : r.circles) {
    lo = std::min(lo, c.measured.track_ratio);
    hi = std::max(hi, c.measured.track_ratio);
  }
  char b[1024];
  std::snprintf(
      b, sizeof b,
      "# ROS 2 diff_drive_controller, measured by amrtwin characterize (contact law %s).\n"
      "# wheel_separation_multiplier: effective / geometric track measured in place at %.3g "
      "rad/s;\n"
      "# on the circles of %.3g-%.3g m it measured %.4f-%.4f (characterize.csv, track_ratio).\n"
      "diff_drive_controller:\n"
      "  ros__parameters:\n"
      "    wheel_separation: %.6g\n"
      "    wheels_per_side: 2\n"
      "    wheel_radius: %.6g\n"
      "    wheel_separation_multiplier: %.4f\n"
      "    left_wheel_radius_multiplier: 1.0\n"
      "    right_wheel_radius_multiplier: 1.0\n",
      r.contact_law.c_str(), tight.w_cmd_rad_s, r.circles.size() > 1 ? r.circles[1].radius_m : 0.0,
      r.circles.back().radius_m, lo, hi, r.track_m, r.wheel_radius_m, tight.measured.track_ratio);
  return b;
}

void printTable(const SkidpadResult& r) {
  std::printf("%-9s %8s %8s | %-15s | %-15s | %-15s | %-15s\n", "radius", "w_cmd", "w/w_cmd",
              "track ratio", "wheel power [W]", "bus power [W]", "moment [N m]");
  std::printf("%-9s %8s %8s | %-15s | %-15s | %-15s | %-15s\n", "[m]", "[rad/s]", "",
              "physics  model", "physics  model", "physics  model", "physics  model");
  for (const SkidpadCircle& c : r.circles) {
    const CircleFigures &m = c.measured, &p = c.model;
    char radius[16];
    std::snprintf(radius, sizeof radius, c.radius_m > 0 ? "%.3g" : "in place", c.radius_m);
    std::printf("%-9s %8.3f %8.4f | %6.4f  %6.4f | %6.3f  %6.3f | %6.3f  %6.3f | %6.4f  %6.4f%s\n",
                radius, c.w_cmd_rad_s, m.w_rad_s / c.w_cmd_rad_s, m.track_ratio, p.track_ratio,
                m.wheel_power_W, p.wheel_power_W, m.bus_power_W, p.bus_power_W,
                m.resistance_moment_Nm, p.resistance_moment_Nm, c.steady ? "" : "  (not steady)");
  }
}

}  // namespace

int characterizeCommand(const CharacterizeArgs& a, const std::string& command) {
  const Scenario sc = loadScenario(a.scenario.empty() ? kDefaultScenario : a.scenario, a.load);
  const auto at = [](const char* flag) { return InputLocation{"command line", 0, flag}; };
  SkidpadOptions o;
  o.speed_m_s = requireInRange(a.speed_m_s, at("--speed"), limits::kSpeed_m_s);
  o.in_place_yaw_rate_rad_s =
      requireInRange(a.yaw_rate_rad_s, at("--yaw-rate"), limits::kYawRate_rad_s);
  o.radii_m.clear();
  for (double r : a.radii_m)
    o.radii_m.push_back(requireInRange(r, at("--radii"), limits::kSkidpadRadius_m));
  const OutputTarget target{a.out, inputFiles(sc), command};
  checkFolderTarget(target);  // before the work: a refusal costs nothing
  std::fprintf(stderr, "characterize: %s, %zu circles\n", sc.run.name.c_str(),
               o.radii_m.size() + 1);
  const SkidpadResult r = runSkidpad(sc.run, o);
  const std::string yaml = diffDriveYaml(r);
  OutputDir out(target);
  writeTextFile(out.path("characterize.json"),
                resultJson(r, sc.source, o.speed_m_s).dump(2) + "\n");
  writeTextFile(out.path("characterize.csv"), resultCsv(r));
  writeTextFile(out.path("diff_drive_controller.yaml"), yaml);
  if constexpr (kPicturesBuilt)
    writeSkidpadCharts(r, out);
  else
    std::fprintf(stderr, "amrtwin: note: %s: no charts\n", kPicturesNotBuilt);
  out.commit();
  printTable(r);
  std::printf(
      "\n%s\nwrote %s/ (characterize.json, characterize.csv, diff_drive_controller.yaml%s)\n",
      yaml.c_str(), a.out.c_str(),
      kPicturesBuilt ? ", resistance_moment.png, power.png, track_ratio.png" : "");
  return 0;
}

}  // namespace amr::cli
