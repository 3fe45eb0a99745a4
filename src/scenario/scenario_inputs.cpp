#include <set>

#include "common/input_limits.h"
#include "io/embedded.h"
#include "scenario/robot_inputs.h"
#include "scenario/scenario.h"

namespace amr {

std::vector<std::string> inputFiles(const Scenario& sc) {
  std::vector<std::string> out{sc.source, sc.urdf_path, sc.motor_path};
  if (!sc.route.source_file.empty()) out.push_back(sc.route.source_file);  // an order, a CSV
  if (!sc.battery_path.empty()) out.push_back(sc.battery_path);
  for (const auto& link : sc.run.robot.description.links)
    for (const auto* shapes : {&link.visuals, &link.collisions})
      for (const auto& s : *shapes)
        if (!s.mesh_file.empty()) out.push_back(s.mesh_file);
  return out;
}

void printInputNotes(const std::vector<Scenario>& loaded, std::ostream& out) {
  std::set<std::string> seen;
  for (const Scenario& sc : loaded) {
    const Route& r = sc.route;
    if (!r.source_file.empty() && seen.insert(r.source_file).second)
      for (const auto& n : r.notes) out << "amrtwin: " << r.source_file << ": note: " << n << "\n";
    if (!seen.insert(sc.urdf_path).second) continue;
    const RobotModel& m = sc.run.robot;
    const std::string who = "amrtwin: " + sc.urdf_path + ": ";
    for (const auto& n : m.description.notes) out << who << "note: " << n << "\n";
    for (const auto* list : {&m.description.warnings, &m.warnings})
      for (const auto& w : *list) out << who << "warning: " << w << "\n";
    if (!m.description.notes.empty() || !m.description.warnings.empty() || !m.warnings.empty())
      out << who << m.description.assumptions.size()
          << " default(s) assumed: summary.json robot_file.assumptions\n";
  }
}

UrdfOptions urdfOptions(const YamlMap& robot, const std::string& scenario_file) {
  UrdfOptions o;
  o.package_paths = commandLinePackagePaths();
  o.wheel_joints = robot.texts("wheel_joints");
  const YamlMap packages = robot.map("package_paths");
  for (const std::string& name : packages.keys()) {
    const std::string dir = resolveRelative(scenario_file, packages.text(name));
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
      throw InputError(packages.at(name), "a folder (the package's, relative to the scenario)",
                       "'" + dir + "'");
    o.package_paths.emplace_back(name, std::filesystem::weakly_canonical(dir).string());
  }
  packages.finish();
  return o;
}

void applyRobotContact(RobotModel& robot, const YamlMap& physics, RunConfig& run) {
  const ContactParams& c = robot.wheel_contact;
  std::vector<std::string>& notes = robot.description.notes;
  if (c.stiffness_N_per_m > 0 && c.damping_N_s_per_m > 0) {
    const bool k_set = physics.has("contact_stiffness_N_per_m"),
               c_set = physics.has("contact_damping_N_s_per_m");
    if (!k_set) run.physics.contact_stiffness_N_per_m = c.stiffness_N_per_m;
    if (!c_set) run.physics.contact_damping_N_s_per_m = c.damping_N_s_per_m;
    notes.push_back(
        std::string("wheel contact stiffness and damping: ") +
        (k_set || c_set ? "the scenario's physics section overrides the URDF's " : "the URDF's ") +
        "<contact> (" + showNumber(c.stiffness_N_per_m) + " N/m, " +
        showNumber(c.damping_N_s_per_m) + " N*s/m)");
  }
  if (c.longitudinal_friction_ratio != 1.0) {
    const std::string ratio = "gazebo mu1/mu2 = " + showNumber(c.longitudinal_friction_ratio);
    if (physics.has("contact_law")) {
      notes.push_back(ratio + " not used: the scenario sets physics.contact_law");
    } else {
      requireInRange(c.longitudinal_friction_ratio,
                     {robot.description.source, 0, "gazebo <mu1>/<mu2>"},
                     limits::kLongitudinalFrictionRatio);
      useEllipse(run.physics, c.longitudinal_friction_ratio);
      notes.push_back(ratio + ": the ellipse contact law with longitudinal_friction_ratio " +
                      showNumber(c.longitudinal_friction_ratio) + " (mu1 along the wheel)");
    }
  }
}

}  // namespace amr
