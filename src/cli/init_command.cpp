#include "cli/init_command.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>

#include "common/input_error.h"
#include "io/datasheet_loader.h"
#include "loop/state_check.h"
#include "model/drive_topology.h"
#include "output/output_file.h"
#include "run/feasibility.h"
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
// The reference limits the feasibility search scales (the paper's square,
// worlds/square_sharp_corners.yaml): v, a, ω, α scaled together.
const MotionLimits kReferenceLimits{0.3, 0.5, 2.7, 6.0};
// The square's side: this many body lengths (front to rear tyre, 2a + 2R), rounded up to
// kSideStep_m: room on each side to reach the speed limit between two turns. The default robot
// (2a + 2R = 0.32 m) gets the paper's 1 m square.
constexpr double kSquareBodyLengths = 3.0, kSideStep_m = 0.1;
// The smooth route's corners: this share of the side (the paper's 0.1 m on its 1 m square).
constexpr double kCornerRadiusShare = 0.1;
// The limits written are this share of the fastest the model's checks pass (motor sizing, the
// floor's friction, the extended model inside every motor's voltage and current limit), rounded
// down to two digits: the model leaves out the speed loops' transients and the contact's
// stick-slip, which draw a few tens of per cent more torque at a turn's start and end in physics.
constexpr double kLimitMargin = 0.8;
// The time step the search runs at when the motor allows the default: below every bundled
// motor's speed-loop limit on any robot init is meant for.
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

// x > 0 rounded down to two significant digits.
double twoDigitsDown(double x) {
  const double unit = std::pow(10.0, std::floor(std::log10(x)) - 1);
  double r = std::floor(x / unit) * unit;
  if (r > x) r -= unit;  // the rounding of the division
  return r;
}

// What init chose and why, each said in the scenario's comments.
struct Choice {
  std::string motor_path, motor_name, motor_why;
  DriveTopology drive = DriveTopology::PerWheel;
  std::string drive_why;
  Strategy strategy = Strategy::Sharp;
  std::string strategy_why;
  double side_m = 1;  // the square's side [m]
  std::string side_why;
  double scale = 1;  // of kReferenceLimits
  std::string limits_why;
  double dt_s = kProbeStep_s;  // the scenario's time step [s]
  std::string dt_why;
  std::string physics_note;  // the one physics run's verdict at the limits written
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
  c.dt_s = twoDigitsDown(tightest.dt_max_s);
  c.dt_why = "at most " + number(tightest.dt_max_s) + " s, set by " + tightest.reason;
}

// The square of side s from the origin along +x, counter-clockwise, back to the start.
std::string squareWaypoints(double s) {
  const std::string a = "0", b = number(s);
  return "[[" + a + ", " + a + "], [" + b + ", " + a + "], [" + b + ", " + b + "], [" + a + ", " +
         b + "], [" + a + ", " + a + "]]";
}

std::string scenarioText(const std::string& file, const std::string& name, const std::string& urdf,
                         const std::vector<std::pair<std::string, std::string>>& packages,
                         const Choice& c, const std::string& command) {
  const MotionLimits& r = kReferenceLimits;
  const double k = c.scale;
  std::string s = std::string(kFirstLine) + "\n# Paths are relative to this file.\n# " + command +
                  "\n# Run it: amrtwin run " + file + " --out run\n";
  s += "name: " + name + "\nrobot:\n  urdf: " + urdf + "\n";
  if (!packages.empty()) {
    s += "  package_paths:   # the folders its package://NAME/ paths resolved to\n";
    for (const auto& [n, dir] : packages) s += "    " + n + ": " + dir + "\n";
  }
  s += "  motor: " + c.motor_path + "\n  # " + c.motor_name + ": " + c.motor_why +
       "\n  #   (`amrtwin motor FILE` prints its parameters; urdf/motors/template.yaml documents "
       "a motor file)\n";
  s += "  drive: " + std::string(driveName(c.drive)) + "   # " + c.drive_why + "\n";
  s += "floor:\n"
       "  lateral_friction: 1.0     # multiplies the wheels' own friction\n"
       "  rolling_friction_m: 0.0   # rolling-resistance lever arm [m]\n"
       "route:\n"
       "  strategy: " +
       std::string(strategyName(c.strategy)) + "   # " + c.strategy_why + "\n";
  if (c.strategy == Strategy::Smooth)
    s += "  corner_radius_m: " + number(kCornerRadiusShare * c.side_m) +
         "   # the corners' arcs [m]: a tenth of the side, as the paper's square\n";
  s += "  waypoints_m: " + squareWaypoints(c.side_m) + "   # " + c.side_why + "\n";
  s += "# " + c.limits_why + "\n";
  if (!c.physics_note.empty()) s += "# " + c.physics_note + "\n";
  s += "limits:\n  v_max_m_s: " + number(r.v_max_m_s * k) +
       "\n  a_max_m_s2: " + number(r.a_max_m_s2 * k) +
       "\n  w_max_rad_s: " + number(r.w_max_rad_s * k) +
       "\n  alpha_max_rad_s2: " + number(r.alpha_max_rad_s2 * k) +
       "\n# driver.supply_V: the motor's rated voltage; controller gains: derived from the motor "
       "and the wheels.\n"
       "sim:\n  dt_s: " +
       number(c.dt_s) + "   # the time step [s]: " + c.dt_why + "\n";
  return s;
}

// The drive the URDF's <transmission> tags describe for the four wheel joints: an actuator of
// its own on each (per_wheel), or one actuator on each side's two (per_side); else per_wheel as
// a stated choice.
void chooseDrive(const RobotModel& robot, Choice& c) {
  const std::vector<TransmissionDesc>& all = robot.description.transmissions;
  std::array<std::set<std::string>, kWheels> actuators;
  std::set<int> lines;
  for (int k = 0; k < kWheels; ++k)
    for (const TransmissionDesc& t : all)
      if (std::find(t.joints.begin(), t.joints.end(), robot.wheels[k].joint) != t.joints.end()) {
        actuators[k].insert(t.actuators.begin(), t.actuators.end());
        lines.insert(t.line);
      }
  const bool each_one = std::all_of(actuators.begin(), actuators.end(),
                                    [](const std::set<std::string>& a) { return a.size() == 1; });
  std::string where;
  for (int l : lines) where += (where.empty() ? "" : ", ") + std::to_string(l);
  const auto name = [&](int k) { return *actuators[k].begin(); };
  c.drive = DriveTopology::PerWheel;
  if (each_one) {
    const std::set<std::string> distinct{name(kFrontLeft), name(kRearLeft), name(kFrontRight),
                                         name(kRearRight)};
    const bool per_side = name(kFrontLeft) == name(kRearLeft) &&
                          name(kFrontRight) == name(kRearRight) && distinct.size() == 2;
    if (distinct.size() == kWheels || per_side) {
      c.drive = per_side ? DriveTopology::PerSide : DriveTopology::PerWheel;
      c.drive_why = std::string(per_side ? "one actuator a side on both its wheels"
                                         : "an actuator of its own on each wheel") +
                    ": the URDF's <transmission> tags (lines " + where + ")";
      return;
    }
  }
  c.drive_why = std::string(lines.empty() ? "the URDF has no <transmission> for the wheel joints"
                                          : "the URDF's <transmission> tags (lines " + where +
                                                ") give no actuator to some wheel, or share one "
                                                "otherwise than by side") +
                "; chosen: a motor a wheel (per_side: one motor a side drives both wheels)";
}

// The square's side for the robot (kSquareBodyLengths body lengths).
void chooseSide(const RobotModel& robot, Choice& c) {
  const double body_m = robot.wheelbase_m + 2 * robot.wheel_radius_m;
  c.side_m = std::ceil(kSquareBodyLengths * body_m / kSideStep_m - 1e-9) * kSideStep_m;
  c.side_why = "a square of " + number(kSquareBodyLengths) + " body lengths (" + number(body_m) +
               " m, tyre to tyre) a side, rounded up to " + number(kSideStep_m) + " m [m]";
}

// A motor tried for the route, and how far the model's checks let it go.
struct Tried {
  const Candidate* motor;
  double dt_s;
  std::string dt_why;
  Feasibility f;
};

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
  const auto load = [&](const Choice& c) {
    return loadScenarioText(
        {out.string(), scenarioText(a.out, "init", urdf_rel, packages, c, command)});
  };
  Choice choice;
  choice.motor_path = motors.front().path;
  const RobotModel robot = load(choice).run.robot;  // the URDF's errors, before any search
  chooseDrive(robot, choice);
  chooseSide(robot, choice);

  // Each motor (weakest first) at its own time step through the model's feasibility search on
  // the route; the first that drives the reference limits, else the one that goes fastest. A
  // robot no motor turns in place (the sharp square fails at every scale) gets the smooth one.
  std::optional<Tried> pick;
  std::string sharp_bound;
  for (const Strategy strategy : {Strategy::Sharp, Strategy::Smooth}) {
    choice.strategy = strategy;
    for (const Candidate& m : motors) {
      choice.motor_path = m.path;
      choice.scale = 1;
      choice.dt_s = kProbeStep_s;  // the probe's, which every motor's speed loop allows
      chooseStep(load(choice).run, choice);
      const Tried t{&m, choice.dt_s, choice.dt_why, modelFeasibility(load(choice))};
      if (t.f.max_scale > 0 && (!pick || t.f.max_scale > pick->f.max_scale)) pick = t;
      if (t.f.max_scale >= 1) break;
      if (strategy == Strategy::Sharp) sharp_bound = m.datasheet.name + ": " + t.f.bound_by;
    }
    if (pick) break;
  }
  if (!pick) {
    choice.motor_path = motors.back().path;
    choice.scale = kMinScale;
    const Scenario sc = load(choice);
    std::fprintf(stderr, "%s", sizingReport(sizeMotors(sc.run), "init", choice.motor_path).c_str());
    throw InputError({"command line", 0, a.motor.empty() ? "--urdf" : "--motor"},
                     "a motor that can drive this robot around a square (sharp or smooth) at " +
                         number(kMinScale) + " x the reference limits (--motor FILE)",
                     motors.back().datasheet.name + ": " + modelFeasibility(load(choice)).bound_by +
                         " stops it");
  }
  const Feasibility& f = pick->f;
  choice.motor_path = pick->motor->path;
  choice.motor_name = pick->motor->datasheet.name;
  choice.dt_s = pick->dt_s;
  choice.dt_why = pick->dt_why;
  choice.motor_why =
      a.motor.empty()
          ? (f.max_scale >= 1 ? "the weakest bundled motor that drives this route at the "
                                "reference limits (the paper's square)"
                              : "the bundled motor that drives this route fastest; none drives "
                                "it at the reference limits (the paper's square)")
          : "--motor";
  choice.scale = twoDigitsDown(kLimitMargin * f.max_scale);
  choice.limits_why =
      "limits: " + number(kLimitMargin) + " x the fastest the model's feasibility search passes (" +
      number(f.max_scale) + " x the paper's square: " + number(kReferenceLimits.v_max_m_s) +
      " m/s, " + number(kReferenceLimits.a_max_m_s2) + " m/s2, " +
      number(kReferenceLimits.w_max_rad_s) + " rad/s, " +
      number(kReferenceLimits.alpha_max_rad_s2) + " rad/s2; " +
      (f.bounded ? "above it: " + f.bound_by : "the search's ceiling") +
      "), rounded down to two digits: " + number(choice.scale) + " x";
  if (choice.strategy == Strategy::Smooth)
    choice.strategy_why =
        "smooth only: no motor turns this robot in place on this floor (" + sharp_bound + ")";
  else
    choice.strategy_why = "stop at each corner and turn in place (smooth: arcs)";
  {
    bool saturated = false;
    const std::string failure = physicsFailure(load(choice), 1.0, saturated);
    choice.physics_note =
        "contact physics at these limits (one run at init): " +
        (failure.empty() ? std::string("followed the route without a warning")
                         : "its first warning is " + failure + "; `amrtwin run` reports it");
  }
  std::string name = robot.description.name + "_square";
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-' && ch != '.')
      ch = '_';
  if (name.empty() || !std::isalnum(static_cast<unsigned char>(name[0]))) name = "robot_" + name;
  const std::string text = scenarioText(a.out, name, urdf_rel, packages, choice, command);
  const Scenario sc = loadScenarioText({out.string(), text});  // what `run` will read
  file.write(text);
  file.commit();
  if (choice.strategy == Strategy::Smooth)
    std::printf(
        "%s: no motor turns this robot in place on its floor (%s at every scale down to "
        "%s x): a smooth route, its corners arcs\n",
        a.urdf.c_str(), sharp_bound.c_str(), number(kMinScale).c_str());
  std::printf(
      "wrote %s: %s, motor %s (%s), %s drive, a %s m %s square at %s x the paper's "
      "limits; %s\n",
      a.out.c_str(), sc.run.name.c_str(), choice.motor_name.c_str(), sc.motor_path.c_str(),
      driveName(choice.drive), number(choice.side_m).c_str(), strategyName(choice.strategy),
      number(choice.scale).c_str(), choice.physics_note.c_str());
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
