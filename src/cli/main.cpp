// amrtwin: the command line. Registers each subcommand (cli/*_command.h, one file each), parses
// the flags, runs the one given and turns its errors into exit statuses; nothing else lives here.
#include <CLI/CLI.hpp>
#include <iostream>
#include <vector>

#include "cli/calibrate_command.h"
#include "cli/characterize_command.h"
#include "cli/init_command.h"
#include "cli/inverse_command.h"
#include "cli/merge_sweeps_command.h"
#include "cli/motor_command.h"
#include "cli/params_command.h"
#include "cli/replay_command.h"
#include "cli/run_command.h"
#include "cli/sweep_command.h"
#include "cli/vehicle_command.h"
#include "common/input_error.h"
#include "common/interrupt.h"
#include "loop/state_check.h"
#include "output/output_target.h"
#include "urdf/package_paths.h"
#include "vehicle/mqtt_client.h"

int main(int argc, char** argv) {
  CLI::App app{"amrtwin: a digital twin of a four-wheel skid-steer mobile robot"};
  app.require_subcommand(0, 1);
  std::vector<std::string> package_paths;
  app.add_option("--package-path", package_paths,
                 "NAME=DIR: the folder of ROS package NAME, for package://NAME/... (repeatable)")
      ->allow_extra_args(false);
  app.fallthrough();  // given after any subcommand
  using namespace amr::cli;
  // The first runs when no subcommand is given.
  const std::vector<Command> commands = {
      addRunCommand(app),          addInverseCommand(app), addParamsCommand(app),
      addMotorCommand(app),        addSweepCommand(app),   addMergeSweepsCommand(app),
      addCharacterizeCommand(app), addInitCommand(app),    addReplayCommand(app),
      addCalibrateCommand(app),    addVehicleCommand(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help: 0; a bad flag or value is bad input
  }
  const std::string command = amr::commandLine(argc, argv);
  amr::installInterruptHandlers();
  try {
    amr::setCommandLinePackagePaths(package_paths);
    for (const amr::cli::Command& c : commands)
      if (*c.app) return c.run(command);
    return commands.front().run(command);  // `run`, or none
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
