find_package(Catch2 REQUIRED)
include(Catch)

# The core's unit tests (everything below the adapters: src/common, model, motor, analytic,
# battery, control, trajectory, config, sizing, results, loop), linked against amrtwin_core alone:
# no Bullet, OSMesa, PLplot, Assimp or FFmpeg (core.links_no_adapter checks the binary).
# `ctest -L core` runs only these.
add_executable(amrtwin_core_tests
  common/test_angles.cpp
  motor/test_dc_motor.cpp
  control/test_wheel_controller.cpp
  control/test_derived_gains.cpp
  control/test_pose_tracker.cpp
  analytic/test_dynamics.cpp
  analytic/test_skid_solution.cpp
  battery/test_battery_cell.cpp
  trajectory/test_trapezoid.cpp
  trajectory/test_route.cpp
  trajectory/test_route_plan.cpp
  sizing/test_inverse_run.cpp
  results/test_run_accumulator.cpp
  loop/test_closed_loop.cpp)
target_link_libraries(amrtwin_core_tests PRIVATE amrtwin_core Catch2::Catch2WithMain)
# --warn NoTests: a ctest test whose name no longer selects its case fails instead of passing with
# nothing run (a ';' in a case's name splits it in two that way: no ';' in names).
catch_discover_tests(amrtwin_core_tests EXTRA_ARGS --warn NoTests PROPERTIES LABELS core)
find_program(BASH bash REQUIRED)
add_test(NAME core.links_no_adapter COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/core_links.sh
         $<TARGET_FILE:amrtwin_core_tests>)
set_tests_properties(core.links_no_adapter PROPERTIES LABELS core)

# Tests of the inputs, the adapters and what is built on them, and of core code driven through a
# loaded scenario or a plant of an adapter (no process spawning).
add_executable(amrtwin_tests
  motor/test_datasheet.cpp
  trajectory/test_route_files.cpp
  trajectory/test_fleet_orders.cpp
  loop/test_analytic_backend.cpp
  results/test_log_memory.cpp
  sizing/test_motor_sizing.cpp
  loop/test_drive_topology.cpp
  results/test_run_verdict.cpp
  results/test_traction_check.cpp
  run/test_golden_run.cpp
  run/test_feasibility.cpp
  config/test_run_config_check.cpp
  scenario/test_bad_input.cpp
  io/test_yaml_reader.cpp
  io/test_json_document.cpp
  output/test_output_folders.cpp
  io/test_profile_csv.cpp
  model/test_robot_model.cpp
  urdf/test_urdf_trees.cpp
  loop/test_run_watchdog.cpp
  physics/test_engine_vs_model.cpp
  physics/test_sideways_motion.cpp
  physics/test_sensitivity.cpp
  physics/test_bullet_traps.cpp
  physics/test_contact_law.cpp
  physics/test_floor_contact.cpp
  physics/test_skidpad.cpp
  physics/test_slope.cpp
  physics/test_physics_accuracy.cpp
  physics/test_multibody_mobility.cpp
  physics/test_heavy_turn.cpp
  sweep/test_sweep.cpp
  scenario/test_resolve.cpp
  experiments/test_paper_experiments.cpp
  battery/test_battery.cpp
  report/test_diff_drive_yaml.cpp
  report/test_summary_json.cpp
  report/test_run_answer.cpp
  replay/test_replay.cpp
  replay/test_replay_currents.cpp
  io/test_drive_log.cpp
  calibrate/test_fit.cpp
  calibrate/test_calibrated_yaml.cpp
  vehicle/test_vehicle.cpp
  calibrate/test_physics_truth.cpp
  calibrate/test_independent_truth.cpp)
target_link_libraries(amrtwin_tests PRIVATE amrtwin_report amrtwin_replay amrtwin_calibrate amrtwin_vehicle
                      Catch2::Catch2WithMain PkgConfig::BULLET yaml-cpp)
target_compile_definitions(amrtwin_tests PRIVATE AMRTWIN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(AMRTWIN_PICTURES)
  # The HTML report (its ledger table included) is built with the pictures.
  target_sources(amrtwin_tests PRIVATE render/test_renderer.cpp render/test_mesh_visuals.cpp
                                       render/test_camera_framing.cpp report/test_ledger_table.cpp
                                       render/test_bitmap_text.cpp render/test_scale_bar.cpp
                                       render/test_robot_triangles.cpp
                                       render/test_mesh_decimation.cpp
                                       video/test_run_video.cpp)
  target_link_libraries(amrtwin_tests PRIVATE PkgConfig::LIBAV)  # video/decoded_video.h
  catch_discover_tests(amrtwin_tests EXTRA_ARGS --warn NoTests)
else()  # cases tagged [assimp] read mesh files
  catch_discover_tests(amrtwin_tests TEST_SPEC "~[assimp]" EXTRA_ARGS --warn NoTests)
endif()

# The command line as a user meets it: exit codes, messages, no half-written output.
add_test(NAME cli.bad_input COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh
         $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
add_test(NAME cli.output_safety COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/output_safety.sh
         $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
add_test(NAME cli.bad_input_ranges COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_ranges.sh
         $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
add_test(NAME cli.init COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/init.sh
         $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
# Issue 31 item 7: the Husky, Jackal and Pioneer 3-AT through init and run without a warning, model
# and physics within 5 % in charge. Registered, DISABLED until items 2-5 (pivot planning, the slide
# in the model's pose, the speed loops, the saturation verdicts) are merged; the lead enables it by
# removing DISABLED TRUE. Until then by hand: bash tests/cli/third_party_robots.sh build/amrtwin .
add_test(NAME cli.third_party_robots
         COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/third_party_robots.sh
         $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.third_party_robots PROPERTIES LABELS third_party TIMEOUT 300 DISABLED TRUE)
add_test(NAME cli.work_bounds COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/work_bounds.sh
         $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
if(AMRTWIN_PICTURES)  # these check the pictures too
  add_test(NAME cli.run_default COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_default.sh
           $<TARGET_FILE:amrtwin>)
  add_test(NAME cli.sweep_shards COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_shards.sh
           $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
  add_test(NAME cli.characterize COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/characterize.sh
           $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
  # The report's video in headless Chromium (setup.sh installs it): its metadata, its duration.
  add_test(NAME cli.video_in_browser COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/video_in_browser.sh
           $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
else()  # what the build without pictures says and refuses (tools/check_no_pictures.sh)
  add_test(NAME cli.no_pictures COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/no_pictures.sh
           $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
endif()
add_test(NAME cli.replay COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/replay.sh
         $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
add_test(NAME cli.run_log_replay COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_log_replay.sh
         $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
add_test(NAME cli.calibrate_ops COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/calibrate_ops.sh
         $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
add_test(NAME cli.vehicle_mqtt COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/vehicle_mqtt.sh
         $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.vehicle_mqtt PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
add_test(NAME cli.sizing_strict COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/sizing_strict.sh
         $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
add_test(NAME cli.urdf_package COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/urdf_package.sh
         $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
# An independent implementation of eqs (16)-(21), in Python, against `amrtwin inverse`.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli.inverse_independent
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/inverse_independent.py
         $<TARGET_FILE:amrtwin>)
# The parameter registry: the README's generated scenario table, every key shipped files use.
add_test(NAME cli.param_registry
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/param_registry.py
         $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
add_test(NAME cli.sweep_manifest COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_manifest.sh
         $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
# tools/slurm/ on a real single-node Slurm started by the test (installs slurm-wlm and munge as root).
add_test(NAME cli.slurm_sweep COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/slurm_sweep.sh
         $<TARGET_FILE:amrtwin> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.slurm_sweep PROPERTIES LABELS slurm TIMEOUT 180)
# tools/check_layers.sh (the includes docs/ARCHITECTURE.md draws) on small trees of its own.
add_test(NAME tools.check_layers COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers.sh)
