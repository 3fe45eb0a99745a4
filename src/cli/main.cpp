// amrtwin: the command line. Parses flags, calls the library, prints; nothing else lives here.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "cli/calibrate_command.h"
#include "cli/characterize_command.h"
#include "cli/init_command.h"
#include "cli/replay_command.h"
#include "cli/run_verdicts.h"
#include "cli/sweep_commands.h"
#include "cli/vehicle_command.h"
#include "common/input_error.h"
#include "common/input_limits.h"
#include "common/interrupt.h"
#include "io/datasheet_loader.h"
#include "io/embedded.h"
#include "io/profile_csv.h"
#include "loop/state_check.h"
#include "output/output_file.h"
#include "output/output_target.h"
#include "report/picture_support.h"
#include "report/run_folder.h"
#include "report/run_writer.h"
#include "report/summary_json.h"
#include "run/run_scenario.h"
#include "scenario/param_registry.h"
#include "scenario/scenario.h"
#include "sizing/inverse_run.h"
#include "urdf/package_paths.h"
#include "vehicle/mqtt_client.h"

namespace {

// The embedded default: the paper's experiments.
const std::vector<std::string> kDefaultSuite = {
    std::string(amr::kEmbeddedPrefix) + "worlds/square_sharp_corners.yaml",
    std::string(amr::kEmbeddedPrefix) + "worlds/square_rounded_corners.yaml",
    std::string(amr::kEmbeddedPrefix) + "worlds/route_sharp_turns.yaml",
    std::string(amr::kEmbeddedPrefix) + "worlds/route_smooth_turns.yaml"};

std::vector<amr::Variant> variantsFrom(const std::string& v) {
  if (v == "paper") return {amr::Variant::Paper};
  if (v == "extended") return {amr::Variant::Extended};
  return {amr::Variant::Paper, amr::Variant::Extended};
}

// Scenarios of one run write into folders named after them: two with one name would collide.
void requireUniqueNames(const std::vector<amr::Scenario>& loaded) {
  for (size_t i = 0; i < loaded.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (loaded[i].run.name == loaded[j].run.name)
        throw amr::InputError({loaded[i].source, 0, "name"},
                              "a name no other scenario of this run has",
                              "'" + loaded[i].run.name + "', also the name in " + loaded[j].source);
}

struct RunChecks {
  bool strict = false, allow_undersized = false;
};

int cmdRun(std::vector<std::string> scenarios, const std::string& backend,
           const std::string& variant, const std::string& tracking, const std::string& out,
           const amr::PictureOverrides& pictures, bool feasibility, const amr::LoadOptions& load,
           const std::string& command, const RunChecks& checks) {
  if (scenarios.empty()) scenarios = kDefaultSuite;
  std::vector<amr::Scenario> loaded;  // every input is read and checked before anything runs
  for (const auto& s : scenarios) loaded.push_back(amr::loadScenario(s, load));
  amr::printInputNotes(loaded, std::cerr);
  for (auto& sc : loaded) sc.run.show_progress = ::isatty(2);
  if (loaded.size() > 1) requireUniqueNames(loaded);
  if (amr::cli::undersizedRefusal(loaded, checks.allow_undersized, stderr)) return 2;
  amr::OutputTarget target{out, {}, command};
  for (const auto& sc : loaded)
    for (auto& f : amr::inputFiles(sc)) target.inputs.push_back(std::move(f));
  amr::checkFolderTarget(target);  // before the work: a refusal costs nothing
  amr::RunOptions opt;
  opt.analytic_variants =
      backend == "physics" ? std::vector<amr::Variant>{} : variantsFrom(variant);
  opt.physics = backend != "analytic" && tracking != "on";
  opt.physics_tracked = backend != "analytic" && tracking != "off";
  opt.feasibility = feasibility;
  // Each scenario's video is drawn on another core while the next one runs.
  amr::RunFolderWriter folder(target, pictures, loaded.size(), stderr);
  for (const auto& sc : loaded) {
    std::fprintf(stderr, "running %s\n", sc.run.name.c_str());
    for (const auto& r : folder.add(amr::runScenario(sc, opt)).results)
      if (!amr::ledgerResidualWithinBound(r.ledger))
        std::fprintf(stderr,
                     "warning: %s %s: energy ledger residual %.1f%% exceeds %.0f%%: the time step "
                     "or contact law does not conserve energy here (residual_within_bound false)\n",
                     sc.run.name.c_str(), r.backend.c_str(), 100 * r.ledger.residualFraction(),
                     100 * amr::kLedgerResidualBound);
  }
  folder.write();
  const std::vector<amr::ScenarioRun>& runs = folder.runs();
  std::cout << amr::comparisonTable(runs) << std::flush;
  const int status = amr::cli::reportVerdicts(runs, checks.strict, stdout);
  std::cout << "wrote " << out << "/\n";
  return status;
}

// The camera and snapshot flags through the same range checks as a scenario's pictures section.
void checkPictureFlags(const amr::PictureOverrides& p) {
  const auto at = [](const char* flag) { return amr::InputLocation{"command line", 0, flag}; };
  using amr::requireInRange;
  if (p.width_px)
    amr::requireIntegerInRange(*p.width_px, at("--image-width"),
                               amr::paramRange("pictures.width_px"));
  if (p.height_px)
    amr::requireIntegerInRange(*p.height_px, at("--image-height"),
                               amr::paramRange("pictures.height_px"));
  if (p.chase_distance_m)
    requireInRange(*p.chase_distance_m, at("--camera-distance"),
                   amr::paramRange("pictures.camera_distance_m"));
  if (p.elevation_deg)
    requireInRange(*p.elevation_deg, at("--camera-elevation"),
                   amr::paramRange("pictures.camera_elevation_deg"));
  if (p.azimuth_deg)
    requireInRange(*p.azimuth_deg, at("--camera-azimuth"),
                   amr::paramRange("pictures.camera_azimuth_deg"));
  if (p.fov_y_deg) requireInRange(*p.fov_y_deg, at("--fov"), amr::paramRange("pictures.fov_deg"));
  for (double t : p.extra_times_s)
    requireInRange(t, at("--snapshot-times"), amr::paramRange("pictures.times_s"));
  // In range, but this build draws no pictures:
  if constexpr (!amr::kPicturesBuilt) {
    const std::pair<const char*, bool> given[] = {
        {"--image-width", p.width_px.has_value()},
        {"--image-height", p.height_px.has_value()},
        {"--snapshot-times", !p.extra_times_s.empty()},
        {"--camera-distance", p.chase_distance_m.has_value()},
        {"--camera-elevation", p.elevation_deg.has_value()},
        {"--camera-azimuth", p.azimuth_deg.has_value()},
        {"--fov", p.fov_y_deg.has_value()}};
    for (const auto& [flag, set] : given)
      if (set)
        throw amr::InputError(at(flag), std::string("no picture flags: ") + amr::kPicturesNotBuilt,
                              "it");
  }
}

int cmdInverse(const std::string& profile_path, const std::string& scenario, const std::string& out,
               const std::string& variant, bool overwrite, const std::string& command) {
  const amr::Scenario sc = amr::loadScenario(scenario);
  amr::OutputTarget target{out, amr::inputFiles(sc), command};
  target.inputs.push_back(profile_path);
  amr::OutputFile file(target, {amr::inverseCsvHeader(), overwrite});  // checked before the work
  file.write(amr::inverseCsvHeader() + "\n");
  amr::InverseStream block(amr::lumpedAnalytic(sc.run, variant == "paper" ? amr::Variant::Paper
                                                                          : amr::Variant::Extended),
                           sc.run.motor, sc.run.driver, sc.run.drive,
                           sc.run.paper_torque_constant_Nm_per_A,
                           [&](const amr::InverseRow& r) { file.write(amr::inverseCsvLine(r)); });
  // Streamed: a row is read, computed and written while the next is read; none is held.
  amr::streamProfileCsv(profile_path,
                        [&](double t, double v, double w) { block.addSampled(t, v, w); });
  const amr::InverseTotals totals = block.finish();
  file.commit();
  std::cout << amr::inverseTotalsJson(totals).dump(2) << "\n";
  return 0;
}

int cmdMotor(const std::string& path) {
  const amr::MotorDatasheet d = amr::loadMotorDatasheet(path);
  const amr::MotorDerivation m = amr::deriveMotor(d);
  const amr::MotorParams& p = m.params;
  std::printf("%s (%s)\n", d.name.c_str(), path.c_str());
  for (const auto& n : m.notes) std::printf("  %s\n", n.c_str());
  std::printf(
      "  Ra    = %.4f ohm\n  Ke    = %.4f V*s/rad\n  Kt    = %.4f N*m/A\n"
      "  eta   = %.3f\n  tau_f = %.4f N*m\n  La    = %.3g H (assumed), La/Ra = %.3g s\n"
      "  J_out = %.3g kg*m^2 (assumed)\n",
      p.Ra_ohm, p.Ke_V_s_per_rad, p.Kt_Nm_per_A(), p.efficiency, p.friction_torque_Nm, p.La_H,
      p.La_H / p.Ra_ohm, p.rotor_inertia_kgm2);
  std::printf("checks (tolerance %.0f%%):\n", amr::kDatasheetConsistency * 100);
  for (const auto& c : m.checks)
    std::printf("  %-48s datasheet %8.4f  model %8.4f  (%+.1f%%)%s\n", c.quantity.c_str(),
                c.datasheet, c.model, 100 * c.relative_error, c.contradicts ? "  CONTRADICTS" : "");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"amrtwin: a digital twin of a four-wheel skid-steer mobile robot"};
  app.require_subcommand(0, 1);
  std::vector<std::string> package_paths;
  app.add_option("--package-path", package_paths,
                 "NAME=DIR: the folder of ROS package NAME, for package://NAME/... (repeatable)")
      ->allow_extra_args(false);
  app.fallthrough();  // given after any subcommand

  std::vector<std::string> scenarios;
  std::string out = "out", variant = "both", backend = "both", tracking = "both";
  CLI::App* run = app.add_subcommand("run", "run scenarios (default: the paper's experiments)");
  run->add_option("scenarios", scenarios, "scenario files (worlds/*.yaml)");
  run->add_option("--variant", variant, "analytic variant: paper, extended or both")
      ->check(CLI::IsMember({"paper", "extended", "both"}));
  run->add_option("--backend", backend, "analytic, physics or both")
      ->check(CLI::IsMember({"analytic", "physics", "both"}));
  run->add_option("--tracking", tracking, "physics pose tracking: off, on or both (side by side)")
      ->check(CLI::IsMember({"off", "on", "both"}));
  run->add_option("--out", out, "output folder");
  amr::PictureOverrides pictures;
  bool no_pictures = false, no_feasibility = false;
  run->add_flag("--no-feasibility", no_feasibility,
                "skip the search for the fastest limits the motors can follow");
  run->add_flag("--no-pictures", no_pictures, "write data only: no snapshots, charts or report");
  bool no_video = false;
  run->add_flag("--no-video", no_video, "pictures without the videos (pictures.video false)");
  RunChecks checks;
  run->add_flag("--strict", checks.strict,
                "exit status 3 when a run saturates a motor, misses its goal or times out");
  run->add_flag("--allow-undersized", checks.allow_undersized,
                "run even when the motor sizing check finds the motor undersized");
  // Ranges: checkPictureFlags.
  run->add_option("--image-width", pictures.width_px, "snapshot width [px]");
  run->add_option("--image-height", pictures.height_px, "snapshot height [px]");
  run->add_option("--snapshot-times", pictures.extra_times_s, "extra snapshot times [s]");
  run->add_option("--camera-distance", pictures.chase_distance_m,
                  "event views: camera distance [m]");
  run->add_option("--camera-elevation", pictures.elevation_deg, "camera elevation [deg]");
  run->add_option("--camera-azimuth", pictures.azimuth_deg,
                  "camera azimuth about +z [deg], 0: from +x");
  run->add_option("--fov", pictures.fov_y_deg, "vertical field of view [deg]");
  // run, sweep and characterize take it; the bounds are in common/input_limits.h (inverse streams
  // its profile CSV: no bound).
  amr::LoadOptions load;
  const char* allow_large_help = "accept runs above the work bounds (steps, log rows) x1000";
  run->add_flag("--allow-large", load.allow_large, allow_large_help);

  std::string profile, inv_out = "inverse.csv", scenario = amr::kDefaultScenario,
                       inv_variant = "paper";
  CLI::App* inv = app.add_subcommand(
      "inverse", "wheel torques, currents and voltages for a profile CSV (t,v,w)");
  inv->add_option("profile", profile, "profile CSV with header t,v,w")->required();
  bool overwrite = false;
  inv->add_option("--out", inv_out, "output CSV");
  inv->add_flag("--overwrite", overwrite,
                "replace --out even if it is a file amrtwin did not write");
  inv->add_option("--scenario", scenario, "scenario whose robot, motor and floor to use");
  inv->add_option("--variant", inv_variant, "paper (eqs 16-21 as written) or extended")
      ->check(CLI::IsMember({"paper", "extended"}));

  std::string params_scenario = amr::kDefaultScenario;
  bool params_list = false, params_json = false, params_markdown = false;
  CLI::App* params = app.add_subcommand(
      "params", "print the resolved parameters as JSON, or the table of scenario keys");
  params->add_option("--scenario", params_scenario, "scenario file");
  params->add_flag("--list", params_list,
                   "the parameter registry: every scenario key, its unit, default and range");
  params->add_flag("--json", params_json, "with --list: the registry as JSON, for tools");
  params->add_flag("--markdown", params_markdown,
                   "the registry as the README's scenario table (markdown)");

  std::string motor_file =
      std::string(amr::kEmbeddedPrefix) + "urdf/motors/pololu_37d_12v_50to1.yaml";
  CLI::App* motor =
      app.add_subcommand("motor", "derive motor parameters from a datasheet file and check it");
  motor->add_option("datasheet", motor_file, "motor datasheet YAML");

  amr::cli::SweepArgs sw;
  CLI::App* sweep =
      app.add_subcommand("sweep", "run a scenario over one or two parameters, in parallel");
  sweep->add_option("scenario", sw.scenario, "scenario file")->required();
  sweep
      ->add_option("--param", sw.param,
                   "a sweepable key of `amrtwin params --list` or its alias: cruise_speed [m/s], "
                   "corner_radius [m], payload [kg], floor_friction, battery_capacity [Ah], "
                   "battery_preset (names), standby [W]")
      ->required();
  sweep
      ->add_option("--values", sw.values,
                   "FROM:TO:COUNT or a,b,c (SI units; preset names for battery_preset)")
      ->required();
  sweep->add_option("--param2", sw.param2, "a second parameter (grid)");
  sweep->add_option("--values2", sw.values2, "its values");
  sweep->add_option("--backend", sw.backend, "analytic, physics or both")
      ->check(CLI::IsMember({"analytic", "physics", "both"}));
  sweep->add_option("--jobs", sw.jobs, "threads (default: all cores)")->check(CLI::Range(1, 1024));
  sweep->add_option("--shard", sw.shard,
                    "run only shard K of N (K/N), for a job array; merge with merge-sweeps");
  sweep->add_option("--out", sw.out, "output folder");
  sweep->add_flag("--allow-large", sw.load.allow_large, allow_large_help);
  std::vector<std::string> shard_files;
  std::string merged = "sweep";
  CLI::App* merge =
      app.add_subcommand("merge-sweeps", "merge the sweep.csv of several shards into one result");
  merge->add_option("files", shard_files, "sweep.csv of every shard")->required();
  merge->add_option("--out", merged, "output folder");

  amr::cli::CharacterizeArgs ch;
  CLI::App* characterize = app.add_subcommand(
      "characterize",
      "skidpad: steady circles in physics, effective track, ROS diff_drive parameters");
  characterize->add_option("scenario", ch.scenario, "scenario file (default: the default robot)");
  characterize
      ->add_option("--radii", ch.radii_m, "circle radii [m], comma-separated (in place is added)")
      ->delimiter(',');
  characterize->add_option("--speed", ch.speed_m_s, "speed on the circles [m/s]");
  characterize->add_option("--yaw-rate", ch.yaw_rate_rad_s, "yaw rate in place [rad/s]");
  characterize->add_option("--out", ch.out, "output folder");
  characterize->add_flag("--allow-large", ch.load.allow_large, allow_large_help);
  characterize->add_flag("--allow-undersized", ch.allow_undersized,
                         "drive the circles even when motor sizing finds the motor undersized for "
                         "them (flagged, exit status 3 if the in-place circle saturates)");

  amr::cli::InitArgs init_args;
  CLI::App* init = amr::cli::addInitCommand(app, init_args);

  CLI::App* replay = amr::cli::addReplayCommand(app);
  CLI::App* calibrate = amr::cli::addCalibrateCommand(app);
  CLI::App* vehicle = amr::cli::addVehicleCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help: 0; a bad flag or value is bad input
  }
  const std::string command = amr::commandLine(argc, argv);
  amr::installInterruptHandlers();
  try {
    amr::setCommandLinePackagePaths(package_paths);
    if (*inv) return cmdInverse(profile, scenario, inv_out, inv_variant, overwrite, command);
    if (*params && (params_list || params_markdown)) {
      std::cout << (params_markdown ? amr::paramTableMarkdown()
                    : params_json   ? amr::paramTableJson()
                                    : amr::paramTableText());
      return 0;
    }
    if (*params) {
      std::cout << amr::paramsJson(amr::loadScenario(params_scenario)).dump(2) << "\n";
      return 0;
    }
    if (*motor) return cmdMotor(motor_file);
    if (*sweep) {
      if (sw.param2.empty() != sw.values2.empty())
        throw std::invalid_argument("--param2 and --values2 go together");
      return amr::cli::runSweepCommand(sw, command);
    }
    if (*characterize) return amr::cli::characterizeCommand(ch, command);
    if (*init) return amr::cli::initCommand(init_args, command);
    if (*replay) return amr::cli::replayCommand(command);
    if (*calibrate) return amr::cli::calibrateCommand(command);
    if (*vehicle) return amr::cli::vehicleCommand();
    if (*merge) return amr::cli::mergeSweepsCommand(shard_files, merged, command);
    pictures.enabled = !no_pictures;
    pictures.video = !no_video;
    checkPictureFlags(pictures);
    return cmdRun(scenarios, backend, variant, tracking, out, pictures, !no_feasibility, load,
                  command, checks);  // `run`, or none
  } catch (const amr::Interrupted& e) {
    std::cerr << "amrtwin: " << e.what()
              << ": nothing was written; an earlier result is unchanged\n";
    return e.exitStatus();
  } catch (const amr::RunDiverged& e) {
    std::cerr << "amrtwin: error: " << e.what() << "; nothing was written\n";
    return 4;
  } catch (const amr::InputError& e) {
    std::cerr << "amrtwin: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "amrtwin: error: " << e.what() << "\n";
    return 2;
  } catch (const amr::MqttError& e) {
    std::cerr << "amrtwin: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "amrtwin: failed: " << e.what() << "; no result was written\n";
    return 1;
  }
}
