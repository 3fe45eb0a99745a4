cmake_minimum_required(VERSION 3.20)
project(amrtwin VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Checked builds (tools/check_sanitizers.sh, tools/fuzz.sh): ASan + UBSan, every UB report fatal.
option(AMRTWIN_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AMRTWIN_FUZZ "build the libFuzzer targets in tests/fuzz (clang), sanitizers on" OFF)
if(AMRTWIN_SANITIZE OR AMRTWIN_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  if(AMRTWIN_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
else()
  # Whole-program optimisation: the per-step loop crosses small files (motor, controller, model).
  # A checked build that only compiles and tests may turn it off (tools/check_no_pictures.sh):
  # the results do not depend on it (-ffp-contract=off; the golden run passes either way).
  if(NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  endif()
endif()

# Determinism: no fused multiply-add contraction, so the same inputs give the same bits.
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                    -ffp-contract=off)
option(AMRTWIN_WERROR "treat warnings as errors (the CI's checked build)" OFF)
if(AMRTWIN_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(urdfdom REQUIRED)   # no version argument: Debian's config rejects one
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)

# Files the binary carries so that it runs from anywhere: the default robot, motor and scenarios.
set(AMRTWIN_EMBED_FILES
  urdf/amr_skid4.urdf
  urdf/motors/pololu_37d_12v_50to1.yaml
  urdf/motors/maxon_re40_48v_gp52c_53to1.yaml
  urdf/motors/maxon_re40_24v_gp52c_81to1.yaml
  urdf/batteries/lifepo4_4s2p_a123.yaml
  urdf/batteries/agm_12v5ah_np.yaml
  urdf/batteries/nmc_3s2p_samsung25r.yaml
  worlds/square_sharp_corners.yaml
  worlds/square_rounded_corners.yaml
  worlds/route_sharp_turns.yaml
  worlds/route_smooth_turns.yaml)
set(EMBED_CPP ${CMAKE_BINARY_DIR}/generated/embedded_files.cpp)
string(REPLACE ";" "|" EMBED_LIST "${AMRTWIN_EMBED_FILES}")
add_custom_command(
  OUTPUT ${EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBED_CPP} -DROOT=${CMAKE_SOURCE_DIR}
          "-DFILES=${EMBED_LIST}" -P ${CMAKE_SOURCE_DIR}/tools/embed_files.cmake
  DEPENDS ${AMRTWIN_EMBED_FILES} tools/embed_files.cmake
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  VERBATIM)

# The core: model, motor, analytic model, trajectories, control, ledger. No third-party adapters.
add_library(amrtwin_core STATIC
  src/common/input_error.cpp
  src/common/interrupt.cpp
  src/model/robot_model.cpp
  src/model/robot_tree.cpp
  src/model/robot_adjustments.cpp
  src/model/plausibility.cpp
  src/model/shape_bounds.cpp
  src/motor/datasheet.cpp
  src/motor/dc_motor.cpp
  src/analytic/dynamics.cpp
  src/analytic/skid_solution.cpp
  src/trajectory/profile.cpp
  src/trajectory/trapezoid.cpp
  src/trajectory/route.cpp
  src/trajectory/route_plan.cpp
  src/trajectory/mission_profile.cpp
  src/trajectory/commanded_path.cpp
  src/control/wheel_controller.cpp
  src/control/derived_gains.cpp
  src/config/run_config.cpp
  src/config/run_config_check.cpp
  src/sizing/inverse_run.cpp
  src/sizing/motor_sizing.cpp
  src/results/run_verdict.cpp
  src/results/traction_check.cpp
  src/results/run_accumulator.cpp
  src/results/log_spool.cpp
  src/loop/analytic_backend.cpp
  src/loop/analytic_plant.cpp
  src/loop/closed_loop.cpp
  src/loop/loop_control.cpp
  src/loop/wheel_drive.cpp
  src/loop/state_check.cpp
  src/battery/battery.cpp)
target_include_directories(amrtwin_core PUBLIC src)
target_link_libraries(amrtwin_core PUBLIC Eigen3::Eigen)

# Adapters: one per third-party library.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)  # double: energy sums over 1e5 steps
add_library(amrtwin_physics STATIC
  src/physics/multibody_mobility.cpp
  src/physics/wheel_aligned_solver.cpp
  src/physics/bullet_robot.cpp
  src/physics/physics_backend.cpp)
target_link_libraries(amrtwin_physics PUBLIC amrtwin_core PRIVATE PkgConfig::BULLET)
# Running: a scenario on the chosen backends, and the feasibility search.
add_library(amrtwin_run STATIC src/run/run_scenario.cpp src/run/scenario_run.cpp src/run/feasibility.cpp)
target_link_libraries(amrtwin_run PUBLIC amrtwin_physics)
# Replaying measured drive logs (io/drive_log.h) on the analytic model and in physics.
add_library(amrtwin_replay STATIC src/replay/replay.cpp src/replay/replay_score.cpp
            src/replay/wheel_smoothing.cpp)
target_link_libraries(amrtwin_replay PUBLIC amrtwin_physics amrtwin_io)
# The skidpad: steady circles in physics beside the extended model.
add_library(amrtwin_skidpad STATIC src/run/skidpad.cpp)
target_link_libraries(amrtwin_skidpad PUBLIC amrtwin_physics)

# Pictures (snapshots, videos, charts, the HTML report) and mesh files. OFF builds and tests the
# simulator without OSMesa, FFmpeg, PLplot and Assimp: runs write their data only, a mesh collision
# is refused.
option(AMRTWIN_PICTURES "snapshots (OSMesa), videos (FFmpeg), charts (PLplot), meshes (Assimp)" ON)

# Triangle meshes through Assimp: visuals for the renderer, convex hulls of mesh collisions.
if(AMRTWIN_PICTURES)
  pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
  add_library(amrtwin_mesh STATIC src/urdf/mesh_loader.cpp)
  target_link_libraries(amrtwin_mesh PUBLIC amrtwin_core PRIVATE PkgConfig::ASSIMP)
else()
  add_library(amrtwin_mesh STATIC src/urdf/mesh_files_absent.cpp)
  target_link_libraries(amrtwin_mesh PUBLIC amrtwin_core)
endif()

add_library(amrtwin_urdf STATIC src/urdf/urdf_loader.cpp src/urdf/package_paths.cpp
                                src/urdf/stand_in_box.cpp src/urdf/xacro_leftovers.cpp)
target_link_libraries(amrtwin_urdf PUBLIC amrtwin_core PRIVATE amrtwin_mesh urdfdom::urdfdom_model PkgConfig::TINYXML)

# Pictures: OSMesa for snapshots (link OSMesa, not libGL: both together make glGetString NULL),
# libpng for encoding, Assimp for mesh visuals.
if(AMRTWIN_PICTURES)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  find_package(PNG REQUIRED)
  add_library(amrtwin_render STATIC
    src/render/camera.cpp
    src/render/offscreen_renderer.cpp
    src/render/floor_checker.cpp
    src/render/png_writer.cpp
    src/render/bitmap_text.cpp
    src/render/scale_bar.cpp
    src/render/robot_triangles.cpp
    src/render/mesh_decimation.cpp)
  target_link_libraries(amrtwin_render PUBLIC amrtwin_core amrtwin_mesh PRIVATE PkgConfig::OSMESA PNG::PNG)
  # Videos: FFmpeg's libraries encode the rendered frames (H.264 in MP4, else VP9 in WebM).
  pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
  add_library(amrtwin_video STATIC src/video/video_encoder.cpp)
  target_link_libraries(amrtwin_video PUBLIC amrtwin_core PRIVATE PkgConfig::LIBAV)
endif()

add_library(amrtwin_io STATIC
  src/scenario/scenario_loader.cpp
  src/scenario/scenario_resolve.cpp
  src/scenario/run_checks.cpp
  src/scenario/scenario_inputs.cpp
  src/scenario/param_registry.cpp
  src/scenario/param_read.cpp
  src/io/yaml_reader.cpp
  src/io/json_document.cpp
  src/io/vda5050_order.cpp
  src/io/waypoint_csv.cpp
  src/io/datasheet_loader.cpp
  src/io/battery_loader.cpp
  src/io/embedded.cpp
  src/output/output_dir.cpp
  src/output/output_file.cpp
  src/output/output_target.cpp
  src/output/result_marker.cpp
  src/output/staging_names.cpp
  src/io/profile_csv.cpp
  src/io/timeseries_csv.cpp
  src/io/drive_log.cpp
  src/io/scenario_rewrite.cpp
  ${EMBED_CPP})
target_compile_definitions(amrtwin_io PRIVATE AMRTWIN_VERSION="${PROJECT_VERSION}")
target_link_libraries(amrtwin_io PUBLIC amrtwin_core amrtwin_urdf nlohmann_json::nlohmann_json
                      PRIVATE yaml-cpp)

# Sweeps: cases in parallel threads, shards, merging.
find_package(Threads REQUIRED)
add_library(amrtwin_sweep STATIC src/sweep/sweep.cpp src/sweep/sweep_table.cpp)
target_link_libraries(amrtwin_sweep PUBLIC amrtwin_io amrtwin_run Threads::Threads)
target_compile_definitions(amrtwin_sweep PRIVATE AMRTWIN_VERSION="${PROJECT_VERSION}")

# Calibration: Ceres Solver fits a scenario's parameters to a measured log; the only Ceres user.
find_package(Ceres REQUIRED)
add_library(amrtwin_calibrate STATIC
  src/calibrate/fit_parameters.cpp
  src/calibrate/fit_problem.cpp
  src/calibrate/log_residuals.cpp
  src/calibrate/holdout.cpp
  src/calibrate/log_windows.cpp)
target_link_libraries(amrtwin_calibrate PUBLIC amrtwin_replay PRIVATE Ceres::ceres)

# The VDA 5050 vehicle: orders over MQTT driven on the twin. libmosquitto (Eclipse Mosquitto's
# client library) is used only by src/vehicle/mqtt_client.cpp.
pkg_check_modules(MOSQUITTO REQUIRED IMPORTED_TARGET libmosquitto)
add_library(amrtwin_vehicle STATIC
  src/vehicle/vda_order.cpp
  src/vehicle/vehicle.cpp
  src/vehicle/vehicle_messages.cpp
  src/vehicle/vehicle_twin.cpp
  src/vehicle/mqtt_client.cpp)
target_link_libraries(amrtwin_vehicle PUBLIC amrtwin_io amrtwin_physics PRIVATE PkgConfig::MOSQUITTO)

# The report: charts through PLplot (its cairo driver writes anti-aliased PNG), pages, run folders.
# Without pictures only the run folder's data (report/picture_support.h says which build this is).
set(AMRTWIN_RUN_DATA src/report/summary_json.cpp src/report/params_json.cpp src/report/run_writer.cpp
    src/report/run_answer.cpp
    src/report/diff_drive_yaml.cpp src/report/calibration_table.cpp)
if(AMRTWIN_PICTURES)
  pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
  add_library(amrtwin_report STATIC ${AMRTWIN_RUN_DATA}
    src/report/plot.cpp
    src/report/figures.cpp
    src/report/html_report.cpp
    src/report/run_folder.cpp
    src/report/sweep_chart.cpp
    src/report/skidpad_chart.cpp
    src/report/replay_chart.cpp
    src/report/calibration_chart.cpp
    src/report/run_scene.cpp
    src/report/log_playback.cpp
    src/report/run_video.cpp)
  target_link_libraries(amrtwin_report PUBLIC amrtwin_sweep amrtwin_render amrtwin_video amrtwin_skidpad
                        amrtwin_replay PRIVATE PkgConfig::PLPLOT)
else()
  add_library(amrtwin_report STATIC ${AMRTWIN_RUN_DATA} src/report/run_folder.cpp)
  target_link_libraries(amrtwin_report PUBLIC amrtwin_sweep amrtwin_skidpad amrtwin_replay)
endif()
target_compile_definitions(amrtwin_report PUBLIC AMRTWIN_PICTURES=$<BOOL:${AMRTWIN_PICTURES}>)

add_executable(amrtwin src/cli/main.cpp src/cli/run_command.cpp src/cli/inverse_command.cpp
               src/cli/params_command.cpp src/cli/motor_command.cpp src/cli/sweep_command.cpp
               src/cli/merge_sweeps_command.cpp src/cli/sweep_output.cpp
               src/cli/characterize_command.cpp src/cli/init_command.cpp src/cli/replay_command.cpp
               src/cli/calibrate_command.cpp src/cli/vehicle_command.cpp src/cli/run_verdicts.cpp
               src/cli/log_flags.cpp)
target_link_libraries(amrtwin PRIVATE amrtwin_report amrtwin_calibrate amrtwin_vehicle CLI11::CLI11)

add_executable(amrtwin_bench tests/bench/bench_analytic.cpp)
target_link_libraries(amrtwin_bench PRIVATE amrtwin_io)
if(AMRTWIN_PICTURES)
  add_executable(amrtwin_bench_render tests/bench/bench_render.cpp)
  target_link_libraries(amrtwin_bench_render PRIVATE amrtwin_io amrtwin_render)
endif()
add_executable(amrtwin_bench_replay tests/bench/bench_replay.cpp)
target_link_libraries(amrtwin_bench_replay PRIVATE amrtwin_replay)
target_compile_definitions(amrtwin_bench_replay PRIVATE AMRTWIN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_executable(amrtwin_bench_physics tests/bench/bench_physics.cpp)
target_link_libraries(amrtwin_bench_physics PRIVATE amrtwin_io amrtwin_run PkgConfig::BULLET)
# The benchmark against MuJoCo (Debian's libmujoco-dev): optional, never needed to build or test.
option(AMRTWIN_BENCH_MUJOCO "build amrtwin_bench_mujoco (tools/bench_mujoco.sh)" OFF)
if(AMRTWIN_BENCH_MUJOCO)
  find_package(mujoco REQUIRED)
  add_executable(amrtwin_bench_mujoco tests/bench/bench_mujoco.cpp tests/bench/mujoco_plant.cpp)
  target_link_libraries(amrtwin_bench_mujoco PRIVATE amrtwin_io amrtwin_run PkgConfig::BULLET
                                                     mujoco::mujoco)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(AMRTWIN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
