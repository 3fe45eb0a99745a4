#include "cli/init_command.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "common/input_error.h"
#include "io/datasheet_loader.h"
#include "loop/state_check.h"
#include "output/output_file.h"
#include "scenario/scenario.h"
#include "sizing/motor_sizing.h"
#include "urdf/package_paths.h"

namespace amr::cli {
namespace fs = std::filesystem;
namespace {

struct InitArgs {
  std::string urdf, motor, out = "scenario.yaml";
  bool overwrite = false;
};
InitArgs args;

constexpr const char* kFirstLine = "# A scenario written by amrtwin init.";
// The route and limits of the paper's square (worlds/square_sharp_corners.yaml).
const MotionLimits kSquareLimits{0.3, 0.5, 2.7, 6.0};
// A motor no bundled one can drive the square with even at this fraction of its limits is
// refused: the scenario would not move the robot usefully.
constexpr double kMinLimitScale = 0.05;
constexpr int kScaleBisections = 12;  // the scale to 0.03 % of its range
// The time step the motor is chosen at: below every bundled motor's speed-loop limit on any robot
// init is meant for (the limit scales with the loop's inertia), and long enough that the square
// at kMinLimitScale stays under the step budget (limits::kMaxSteps).
constexpr double kProbeStep_s = 2e-5;

// The package names the URDF's package:// paths and $(find NAME) use.
std::set<std::string> packageNames(const std::string& xml) {
  const auto name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  };
  std::set<std::string> names;
  // After each prefix (a $(find must be followed by white space), the longest run of name
  // characters.
  for (const std::string prefix : {"package://", "$(find"}) {
    for (size_t at = xml.find(prefix); at != std::string::npos; at = xml.find(prefix, at + 1)) {
      size_t i = at + prefix.size(), from = i;
      if (prefix[0] == '$') {
        while (i < xml.size() && std::isspace(static_cast<unsigned char>(xml[i]))) ++i;
        if (i == from) continue;
        from = i;
      }
      while (i < xml.size() && name_char(xml[i])) ++i;
      if (i > from) names.insert(xml.substr(from, i - from));
    }
  }
  return names;
}

// Relative to the scenario's folder, so that the two move together; absolute when the file is
// elsewhere on the machine (more than kMaxUp folders up: the relative path would say less).
constexpr int kMaxUp = 2;
std::string relativeTo(const fs::path& folder, const std::string& path) {
  const fs::path abs = fs::absolute(path).lexically_normal(), rel = abs.lexically_relative(folder);
  int up = 0;
  for (const fs::path& part : rel) up += part == "..";
  return (up > kMaxUp ? abs : rel).generic_string();
}

struct Candidate {
  std::string path;  // as the scenario names it: "<embedded>/urdf/motors/..." or relative
  MotorDatasheet datasheet;
};

// The bundled motors, weakest (lowest stall torque) first.
std::vector<Candidate> bundledMotors() {
  std::vector<Candidate> c;
  for (const embedded::File& f : embedded::files())
    if (f.path.rfind("urdf/motors/", 0) == 0) {  // the template is not bundled
      const std::string path = std::string(kEmbeddedPrefix) + f.path;
      c.push_back({path, loadMotorDatasheet(path)});
    }
  std::sort(c.begin(), c.end(), [](const Candidate& a, const Candidate& b) {
    return a.datasheet.stall_torque_Nm < b.datasheet.stall_torque_Nm;
  });
  return c;
}

std::string number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

struct Choice {
  std::string motor_path, motor_name;
  double scale = 1;  // of kSquareLimits
  std::string why;
  double dt_s = kProbeStep_s;  // the scenario's time step [s]
  std::string dt_why;
};

// The longest step, in two significant digits rounded down, that the run's fastest dynamics
// allow (StepLimit, loop/state_check.h), and the run's default when that is shorter.
void chooseStep(const RunConfig& run, Choice& c) {
  const StepLimit tightest = timeStepLimits(run, true).front();
  const double dt_default = RunSettings{}.dt_s;
  if (tightest.dt_max_s >= dt_default) {
    c.dt_s = dt_default;
    c.dt_why = "the default; at most " + number(tightest.dt_max_s) + " s for this robot";
    return;
  }
  const double unit = std::pow(10.0, std::floor(std::log10(tightest.dt_max_s)) - 1);
  c.dt_s = std::floor(tightest.dt_max_s / unit) * unit;
  if (c.dt_s > tightest.dt_max_s) c.dt_s -= unit;  // the rounding of the division
  c.dt_why = "at most " + number(tightest.dt_max_s) + " s, set by " + tightest.reason;
}

std::string scenarioText(const std::string& file, const std::string& name, const std::string& urdf,
                         const std::vector<std::pair<std::string, std::string>>& packages,
                         const Choice& c, const std::string& command) {
  const MotionLimits l{kSquareLimits.v_max_m_s * c.scale, kSquareLimits.a_max_m_s2 * c.scale,
                       kSquareLimits.w_max_rad_s * c.scale,
                       kSquareLimits.alpha_max_rad_s2 * c.scale};
  std::string s = std::string(kFirstLine) + "\n# Paths are relative to this file.\n# " + command +
                  "\n# Run it: amrtwin run " + file + " --out run\n";
  s += "name: " + name + "\nrobot:\n  urdf: " + urdf + "\n";
  if (!packages.empty()) {
    s += "  package_paths:   # the folders its package://NAME/ paths resolved to\n";
    for (const auto& [n, dir] : packages) s += "    " + n + ": " + dir + "\n";
  }
  s += "  motor: " + c.motor_path + "\n  # " + c.motor_name + ": " + c.why +
       "\n  #   (`amrtwin motor FILE` prints its parameters; urdf/motors/template.yaml documents "
       "a motor file)\n"
       "  drive: per_wheel   # a motor a wheel; per_side: one motor a side drives both wheels\n"
       "floor:\n"
       "  lateral_friction: 1.0     # multiplies the wheels' own friction\n"
       "  rolling_friction_m: 0.0   # rolling-resistance lever arm [m]\n"
       "route:\n"
       "  strategy: sharp           # stop at each corner and turn in place (smooth: arcs)\n"
       "  waypoints_m: [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]   # the paper's 1 m square [m]\n"
       "limits:                     # the paper's square" +
       std::string(c.scale < 1 ? " x " + number(c.scale) + " (what the motor can drive)" : "") +
       "\n  v_max_m_s: " + number(l.v_max_m_s) + "\n  a_max_m_s2: " + number(l.a_max_m_s2) +
       "\n  w_max_rad_s: " + number(l.w_max_rad_s) +
       "\n  alpha_max_rad_s2: " + number(l.alpha_max_rad_s2) +
       "\n# driver.supply_V: the motor's rated voltage; controller gains: derived from the motor "
       "and the wheels.\n"
       "sim:\n  dt_s: " +
       number(c.dt_s) + "   # the time step [s]: " + c.dt_why + "\n";
  return s;
}

bool sizedAt(Scenario sc, double scale) {
  sc.run.profile = buildProfile(
      sc.route, {kSquareLimits.v_max_m_s * scale, kSquareLimits.a_max_m_s2 * scale,
                 kSquareLimits.w_max_rad_s * scale, kSquareLimits.alpha_max_rad_s2 * scale});
  return !sizeMotors(sc.run).undersized();
}

int runInit(const std::string& command) {
  const InitArgs& a = args;
  const fs::path out = fs::absolute(a.out).lexically_normal(), folder = out.parent_path();
  const OutputTarget target{out.string(), {a.urdf}, command};
  OutputFile file(target, {kFirstLine, a.overwrite});  // checked before the work
  const TextFile urdf = readText(a.urdf);
  std::vector<std::pair<std::string, std::string>> packages;
  for (const std::string& n : packageNames(urdf.text)) {
    const std::string dir =
        findPackage(n, commandLinePackagePaths(), fs::absolute(a.urdf).parent_path());
    if (!dir.empty()) packages.emplace_back(n, relativeTo(folder, dir));
  }
  std::vector<Candidate> motors;
  if (a.motor.empty())
    motors = bundledMotors();
  else
    motors.push_back({relativeTo(folder, a.motor), loadMotorDatasheet(a.motor)});
  const std::string urdf_rel = relativeTo(folder, a.urdf);
  const auto load = [&](const Choice& c, const std::string& name) {
    return loadScenarioText(
        {out.string(), scenarioText(a.out, name, urdf_rel, packages, c, command)});
  };
  // The weakest motor that drives the square as the paper does; else the strongest at the
  // fastest fraction of the square's limits it passes sizing at.
  Choice choice;
  bool found = false;
  for (const Candidate& m : motors) {
    choice.motor_path = m.path;
    choice.motor_name = m.datasheet.name;
    choice.why = "sized for this robot on the square below";
    if (sizedAt(load(choice, "init"), 1.0)) {
      found = true;
      break;
    }
  }
  if (!found) {
    const Scenario sc = load(choice, "init");
    if (!sizedAt(sc, kMinLimitScale)) {
      std::fprintf(stderr, "%s",
                   sizingReport(sizeMotors(sc.run), "init", choice.motor_path).c_str());
      throw InputError({"command line", 0, a.motor.empty() ? "--urdf" : "--motor"},
                       "a motor that can drive this robot on the square at " +
                           number(kMinLimitScale) + " x its limits (--motor FILE)",
                       choice.motor_name);
    }
    double lo = kMinLimitScale, hi = 1.0;
    for (int k = 0; k < kScaleBisections; ++k)
      (sizedAt(sc, 0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
    choice.scale = lo;
    choice.why = "the strongest " + std::string(a.motor.empty() ? "bundled " : "") +
                 "motor; undersized for the paper's limits, so the limits are scaled down";
  }
  const Scenario probe = load(choice, "init");
  chooseStep(probe.run, choice);
  std::string name = probe.run.robot.description.name + "_square";
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-' && ch != '.')
      ch = '_';
  if (name.empty() || !std::isalnum(static_cast<unsigned char>(name[0]))) name = "robot_" + name;
  const std::string text = scenarioText(a.out, name, urdf_rel, packages, choice, command);
  const Scenario sc = loadScenarioText({out.string(), text});  // what `run` will read
  file.write(text);
  file.commit();
  std::printf("wrote %s: %s, motor %s (%s), limits x %s of the paper's square\n", a.out.c_str(),
              sc.run.name.c_str(), choice.motor_name.c_str(), sc.motor_path.c_str(),
              number(choice.scale).c_str());
  return 0;
}

}  // namespace

Command addInitCommand(CLI::App& app) {
  InitArgs& a = args;
  CLI::App* init = app.add_subcommand(
      "init", "write a commented scenario for a URDF: the square route and a motor sized for it");
  init->add_option("--urdf", a.urdf, "the robot's URDF")->required();
  init->add_option("--motor", a.motor,
                   "motor datasheet YAML (default: the first bundled one sized for it)");
  init->add_option("--out", a.out, "the scenario file to write");
  init->add_flag("--overwrite", a.overwrite, "replace --out even if amrtwin did not write it");
  return {init, runInit};
}

}  // namespace amr::cli
