// Replaying a measured log on a backend: each segment starts from the log's first pose and wheel
// speeds; the wheels follow the measured speeds, smoothed (replay/wheel_smoothing.h), through the
// wheel-speed loop (or the log's commands go through the controllers and motors). CONTRACT between
// the replay and the calibration work: the names below are fixed; the implementation is the replay
// branch's.
#pragma once

#include <vector>

#include "config/run_config.h"
#include "io/drive_log.h"
#include "results/run_result.h"

namespace amr {

enum class ReplayInput { Wheels, Commands };

// What the twin did over one segment, at the segment's sample times (same length as seg.t_s).
// Pose in the log's frame (the replay starts at the log's first pose).
struct ReplayTrace {
  BackendId backend;
  std::vector<double> t_s, x_m, y_m, yaw_rad, vx_m_s, vy_m_s, yaw_rate_rad_s;
  std::vector<double> current_left_A, current_right_A, voltage_left_V, voltage_right_V;
  std::vector<double> battery_V, battery_A;
  bool saturated = false;  // a motor hit its voltage or current limit
};

// cfg is the scenario's run configuration (its profile and start pose are ignored). The replay
// steps at cfg.dt_s; the log's samples (the measured speeds smoothed) are the targets' points,
// linear between them. The plant
// starts at cfg.start (its heading is the log frame's x axis on a sloped floor) and the trace is
// moved into the log's frame at the first sample. Throws InputError when the log lacks what
// `input` drives with (wheel speeds or commands).
ReplayTrace replaySegment(const RunConfig& cfg, const LogSegment& seg, const BackendId& backend,
                          ReplayInput input);

// How a replay runs (replaySegment above takes the defaults).
struct ReplayOptions {
  // [s] Before the segment's first sample the robot is brought from rest (physics: after its
  // settle) to the first sample's wheel speeds under the controllers, the targets held: a 50 kg
  // robot under its PI loop reaches them within 0.2 s (replay tests), so 0.5 s leaves the
  // controllers' integrators and the motors' currents settled as well.
  double spin_up_s = 0.5;
  // The measured wheel speeds (ReplayInput::Wheels) are followed smoothed, at the half-width
  // their quantisation calls for (replay/wheel_smoothing.h); false: as logged, linear between
  // samples.
  bool smooth_wheel_speeds = true;
};
ReplayTrace replaySegment(const RunConfig& cfg, const LogSegment& seg, const BackendId& backend,
                          ReplayInput input, const ReplayOptions& options);

}  // namespace amr
