#include "cli/run_command.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cli/run_verdicts.h"
#include "common/input_error.h"
#include "io/embedded.h"
#include "loop/state_check.h"
#include "output/output_target.h"
#include "report/picture_support.h"
#include "report/run_folder.h"
#include "report/run_writer.h"
#include "run/run_scenario.h"
#include "scenario/param_registry.h"
#include "scenario/scenario.h"

namespace amr::cli {
namespace {

struct RunArgs {
  std::vector<std::string> scenarios;  // empty: kDefaultSuite
  std::string out = "out", variant = "both", backend = "both", tracking = "both";
  PictureOverrides pictures;
  bool no_pictures = false, no_feasibility = false, no_video = false;
  bool strict = false, allow_undersized = false;
  LoadOptions load;
};
RunArgs args;

// The embedded default: the paper's experiments.
const std::vector<std::string> kDefaultSuite = {
    std::string(kEmbeddedPrefix) + "worlds/square_sharp_corners.yaml",
    std::string(kEmbeddedPrefix) + "worlds/square_rounded_corners.yaml",
    std::string(kEmbeddedPrefix) + "worlds/route_sharp_turns.yaml",
    std::string(kEmbeddedPrefix) + "worlds/route_smooth_turns.yaml"};

std::vector<Variant> variantsFrom(const std::string& v) {
  if (v == "both") return {Variant::Paper, Variant::Extended};
  return {variantNamed(v)};
}

// Scenarios of one run write into folders named after them: two with one name would collide.
void requireUniqueNames(const std::vector<Scenario>& loaded) {
  for (size_t i = 0; i < loaded.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (loaded[i].run.name == loaded[j].run.name)
        throw InputError({loaded[i].source, 0, "name"}, "a name no other scenario of this run has",
                         "'" + loaded[i].run.name + "', also the name in " + loaded[j].source);
}

// The camera and snapshot flags through the same range checks as a scenario's pictures section.
void checkPictureFlags(const PictureOverrides& p) {
  const auto at = [](const char* flag) { return InputLocation{"command line", 0, flag}; };
  if (p.width_px)
    requireIntegerInRange(*p.width_px, at("--image-width"), paramRange("pictures.width_px"));
  if (p.height_px)
    requireIntegerInRange(*p.height_px, at("--image-height"), paramRange("pictures.height_px"));
  if (p.camera_distance_m)
    requireInRange(*p.camera_distance_m, at("--camera-distance"),
                   paramRange("pictures.camera_distance_m"));
  if (p.camera_elevation_deg)
    requireInRange(*p.camera_elevation_deg, at("--camera-elevation"),
                   paramRange("pictures.camera_elevation_deg"));
  if (p.camera_azimuth_deg)
    requireInRange(*p.camera_azimuth_deg, at("--camera-azimuth"),
                   paramRange("pictures.camera_azimuth_deg"));
  if (p.fov_deg) requireInRange(*p.fov_deg, at("--fov"), paramRange("pictures.fov_deg"));
  for (double t : p.extra_times_s)
    requireInRange(t, at("--snapshot-times"), paramRange("pictures.times_s"));
  // In range, but this build draws no pictures:
  if constexpr (!kPicturesBuilt) {
    const std::pair<const char*, bool> given[] = {
        {"--image-width", p.width_px.has_value()},
        {"--image-height", p.height_px.has_value()},
        {"--snapshot-times", !p.extra_times_s.empty()},
        {"--camera-distance", p.camera_distance_m.has_value()},
        {"--camera-elevation", p.camera_elevation_deg.has_value()},
        {"--camera-azimuth", p.camera_azimuth_deg.has_value()},
        {"--fov", p.fov_deg.has_value()}};
    for (const auto& [flag, set] : given)
      if (set)
        throw InputError(at(flag), std::string("no picture flags: ") + kPicturesNotBuilt, "it");
  }
}

int runRun(const std::string& command) {
  RunArgs& a = args;
  a.pictures.enabled = !a.no_pictures;
  a.pictures.video = !a.no_video;
  checkPictureFlags(a.pictures);
  const std::vector<std::string> scenarios = a.scenarios.empty() ? kDefaultSuite : a.scenarios;
  std::vector<Scenario> loaded;  // every input is read and checked before anything runs
  for (const auto& s : scenarios) loaded.push_back(loadScenario(s, a.load));
  printInputNotes(loaded, std::cerr);
  for (auto& sc : loaded) sc.run.show_progress = ::isatty(2);
  if (loaded.size() > 1) requireUniqueNames(loaded);
  if (cli::undersizedRefusal(loaded, a.allow_undersized, stderr)) return 2;
  OutputTarget target{a.out, {}, command};
  for (const auto& sc : loaded)
    for (auto& f : inputFiles(sc)) target.inputs.push_back(std::move(f));
  checkFolderTarget(target);  // before the work: a refusal costs nothing
  RunOptions opt;
  opt.analytic_variants = a.backend == "physics" ? std::vector<Variant>{} : variantsFrom(a.variant);
  opt.physics = a.backend != "analytic" && a.tracking != "on";
  opt.physics_tracked = a.backend != "analytic" && a.tracking != "off";
  opt.feasibility = !a.no_feasibility;
  // Each scenario's video is drawn on another core while the next one runs.
  RunFolderWriter folder(target, a.pictures, loaded.size(), stderr);
  for (const auto& sc : loaded) {
    std::fprintf(stderr, "running %s\n", sc.run.name.c_str());
    for (const auto& r : folder.add(runScenario(sc, opt)).results)
      if (!ledgerResidualWithinBound(r.ledger))
        std::fprintf(stderr,
                     "warning: %s %s: energy ledger residual %.1f%% exceeds %.0f%%: the time step "
                     "or contact law does not conserve energy here (residual_within_bound false)\n",
                     sc.run.name.c_str(), r.backend.c_str(), 100 * r.ledger.residualFraction(),
                     100 * kLedgerResidualBound);
  }
  folder.write();
  const std::vector<ScenarioRun>& runs = folder.runs();
  std::cout << comparisonTable(runs) << std::flush;
  const int status = cli::reportVerdicts(runs, a.strict, stdout);
  std::cout << "wrote " << a.out << "/\n";
  return status;
}

}  // namespace

Command addRunCommand(CLI::App& app) {
  RunArgs& a = args;
  CLI::App* run = app.add_subcommand("run", "run scenarios (default: the paper's experiments)");
  run->add_option("scenarios", a.scenarios, "scenario files (worlds/*.yaml)");
  run->add_option("--variant", a.variant, "analytic variant: paper, extended or both")
      ->check(CLI::IsMember({"paper", "extended", "both"}));
  run->add_option("--backend", a.backend, "analytic, physics or both")
      ->check(CLI::IsMember({"analytic", "physics", "both"}));
  run->add_option("--tracking", a.tracking, "physics pose tracking: off, on or both (side by side)")
      ->check(CLI::IsMember({"off", "on", "both"}));
  run->add_option("--out", a.out, "output folder");
  run->add_flag("--no-feasibility", a.no_feasibility,
                "skip the search for the fastest limits the motors can follow");
  run->add_flag("--no-pictures", a.no_pictures, "write data only: no snapshots, charts or report");
  run->add_flag("--no-video", a.no_video, "pictures without the videos (pictures.video false)");
  run->add_flag("--strict", a.strict,
                "exit status 3 when a run saturates a motor, misses its goal or times out");
  run->add_flag("--allow-undersized", a.allow_undersized,
                "run even when the motor sizing check finds the motor undersized");
  // Ranges: checkPictureFlags.
  run->add_option("--image-width", a.pictures.width_px, "snapshot width [px]");
  run->add_option("--image-height", a.pictures.height_px, "snapshot height [px]");
  run->add_option("--snapshot-times", a.pictures.extra_times_s, "extra snapshot times [s]");
  run->add_option("--camera-distance", a.pictures.camera_distance_m,
                  "event views: camera distance [m]");
  run->add_option("--camera-elevation", a.pictures.camera_elevation_deg, "camera elevation [deg]");
  run->add_option("--camera-azimuth", a.pictures.camera_azimuth_deg,
                  "camera azimuth about +z [deg], 0: from +x");
  run->add_option("--fov", a.pictures.fov_deg, "vertical field of view [deg]");
  run->add_flag("--allow-large", a.load.allow_large, kAllowLargeHelp);
  return {run, runRun};
}

}  // namespace amr::cli
