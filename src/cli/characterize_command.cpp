#include "cli/characterize_command.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli/run_verdicts.h"
#include "common/input_limits.h"
#include "io/csv_format.h"
#include "output/output_dir.h"
#include "report/diff_drive_yaml.h"
#include "report/picture_support.h"
#include "report/skidpad_chart.h"
#include "scenario/scenario.h"
#include "sizing/motor_sizing.h"

namespace amr::cli {
namespace {

struct CharacterizeArgs {
  std::string scenario;  // empty: the default robot
  std::vector<double> radii_m = {0.1, 0.2, 0.5, 1, 2, 5};
  double speed_m_s = 0.2;
  double yaw_rate_rad_s = 1.0;  // in place
  std::string out = "characterize";
  LoadOptions load;
  bool allow_undersized = false;  // drive the circles even when motor sizing fails
};
CharacterizeArgs args;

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

// The figures divided by the yaw rate: none for a circle that saturated or did not turn.
bool perYawRate(const Field& x) {
  return x.member == &CircleFigures::track_m || x.member == &CircleFigures::track_ratio ||
         x.member == &CircleFigures::icr_left_m || x.member == &CircleFigures::icr_right_m ||
         x.member == &CircleFigures::icr_x_m;
}

// The value, or null when it is divided by a yaw rate the circle did not give (`ratios` false).
nlohmann::json figure(const Field& x, double value, bool ratios) {
  return ratios || !perYawRate(x) ? nlohmann::json(value) : nlohmann::json();
}

nlohmann::json figuresJson(const CircleFigures& f, bool ratios = true) {
  nlohmann::json j;
  for (const Field& x : kFields) j[x.name] = figure(x, f.*(x.member), ratios);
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
    const bool ratios = !c.saturated && c.turned();
    nlohmann::json d;
    for (const Field& x : kFields)
      d[x.name] = figure(x, c.measured.*(x.member) - c.model.*(x.member), ratios);
    j["circles"].push_back({{"radius_m", c.radius_m},
                            {"v_cmd_m_s", c.v_cmd_m_s},
                            {"w_cmd_rad_s", c.w_cmd_rad_s},
                            {"steady", c.steady},
                            {"saturated", c.saturated},
                            {"usable", c.usable()},
                            {"model_solved", c.model.solved},
                            {"window_start_s", c.window_start_s},
                            {"yaw_rate_ratio", c.measured.w_rad_s / c.w_cmd_rad_s},
                            {"measured", figuresJson(c.measured, ratios)},
                            {"model", figuresJson(c.model)},
                            {"measured_minus_model", d}});
  }
  return j;
}

std::string resultCsv(const SkidpadResult& r) {
  std::string s = "radius_m,v_cmd_m_s,w_cmd_rad_s,steady,saturated,usable";
  for (const char* who : {"physics", "model"})
    for (const Field& x : kFields) s += std::string(",") + who + "." + x.name;
  s += '\n';
  for (const SkidpadCircle& c : r.circles) {
    for (double x : {c.radius_m, c.v_cmd_m_s, c.w_cmd_rad_s, c.steady ? 1.0 : 0.0,
                     c.saturated ? 1.0 : 0.0, c.usable() ? 1.0 : 0.0})
      appendNumber(s, x);
    for (const CircleFigures* f : {&c.measured, &c.model})
      for (const Field& x : kFields) appendNumber(s, f->*(x.member));
    s += '\n';
  }
  return s;
}

// "" for a usable circle with a solved model, else why its figures are not used: "  (not steady,
// saturated: ...)", and "  (model: not solved ...)" when the model found no solution.
std::string flags(const SkidpadCircle& c) {
  const std::string model = c.model.solved ? "" : "  (model: not solved, its figures meaningless)";
  return (c.usable() ? "" : "  (" + c.whyNotUsable() + ": not used)") + model;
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
                m.resistance_moment_Nm, p.resistance_moment_Nm, flags(c).c_str());
  }
}

// The circles' sizing reports (empty when the motor suffices), before anything is driven.
std::vector<std::string> circleSizing(const Scenario& sc, const SkidpadOptions& o) {
  std::vector<double> radii = {0.0};
  radii.insert(radii.end(), o.radii_m.begin(), o.radii_m.end());
  std::vector<std::string> reports;
  for (double radius : radii) {
    char name[96];
    std::snprintf(name, sizeof name, radius > 0 ? "%s, circle of %.3g m" : "%s, in place",
                  sc.run.name.c_str(), radius);
    reports.push_back(sizingReport(sizeMotors(circleRun(sc.run, o, radius)), name, sc.motor_path));
  }
  return reports;
}

int runCharacterize(const std::string& command) {
  const CharacterizeArgs& a = args;
  const Scenario sc = loadScenario(a.scenario.empty() ? kDefaultScenario : a.scenario, a.load);
  const auto at = [](const char* flag) { return InputLocation{"command line", 0, flag}; };
  SkidpadOptions o;
  o.speed_m_s = requireInRange(a.speed_m_s, at("--speed"), limits::kSpeed_m_s);
  o.in_place_yaw_rate_rad_s =
      requireInRange(a.yaw_rate_rad_s, at("--yaw-rate"), limits::kYawRate_rad_s);
  o.radii_m.clear();
  for (double r : a.radii_m)
    o.radii_m.push_back(requireInRange(r, at("--radii"), limits::kSkidpadRadius_m));
  if (undersizedRefusal(circleSizing(sc, o), a.allow_undersized, stderr)) return 2;
  const OutputTarget target{a.out, inputFiles(sc), command};
  checkFolderTarget(target);  // before the work: a refusal costs nothing
  std::fprintf(stderr, "characterize: %s, %zu circles, then the feasibility search on its route\n",
               sc.run.name.c_str(), o.radii_m.size() + 1);
  const SkidpadResult r = runSkidpad(sc.run, o);
  // Limits contact physics follows on the route, below any motion a circle saturated at.
  std::string circle;
  const double cap = saturatedCircleCap(r, sc.limits, circle);
  const Feasibility f = physicsFollowed(sc, findFeasibility(sc, cap, circle));
  const LimitsSource limits = limitsSource(sc.run.name, sc.run.profile);
  const std::string yaml = diffDriveYaml(r, sc.run.robot, f, limits);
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
  for (const SkidpadCircle& c : r.circles)
    if (!c.usable() && &c != &r.circles.front())
      std::fprintf(stderr, "warning: the circle of %.3g m was %s: its figures are not used\n",
                   c.radius_m, c.whyNotUsable().c_str());
  int status = 0;
  if (f.max_scale <= 0 && (limits.drives || limits.turns)) {
    std::fprintf(stderr,
                 "amrtwin: error: no velocity or acceleration limits: %s stops the route even at "
                 "%.2g x its limits (exit status %d)\n",
                 f.bound_by.c_str(), kMinScale, kExitInvalidMeasurement);
    status = kExitInvalidMeasurement;
  }
  if (r.circles.front().usable()) return status;
  std::fprintf(stderr,
               "amrtwin: error: the in-place circle was %s: no wheel_separation_multiplier "
               "(exit status %d)\n",
               r.circles.front().whyNotUsable().c_str(), kExitInvalidMeasurement);
  return kExitInvalidMeasurement;
}

}  // namespace

Command addCharacterizeCommand(CLI::App& app) {
  CharacterizeArgs& a = args;
  CLI::App* c = app.add_subcommand(
      "characterize",
      "skidpad: steady circles in physics, effective track, ROS diff_drive parameters");
  c->add_option("scenario", a.scenario, "scenario file (default: the default robot)");
  c->add_option("--radii", a.radii_m, "circle radii [m], comma-separated (in place is added)")
      ->delimiter(',');
  c->add_option("--speed", a.speed_m_s, "speed on the circles [m/s]");
  c->add_option("--yaw-rate", a.yaw_rate_rad_s, "yaw rate in place [rad/s]");
  c->add_option("--out", a.out, "output folder");
  c->add_flag("--allow-large", a.load.allow_large, kAllowLargeHelp);
  c->add_flag("--allow-undersized", a.allow_undersized,
              "drive the circles even when motor sizing finds the motor undersized for them "
              "(flagged, exit status 3 if the in-place circle saturates)");
  return {c, runCharacterize};
}

}  // namespace amr::cli
