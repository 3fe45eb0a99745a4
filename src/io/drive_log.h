// A measured drive log (CSV, one row per sample, canonical column names with their units in the
// name), read as a stream into segments. CONTRACT between the replay and the calibration work:
// the names below are fixed; the reader (drive_log.cpp) is the replay branch's.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace amr {

// One segment: the samples between two `segment` changes or gaps in t_s over 5x the median step.
// Every series has t_s.size() entries or none (the log does not measure it). SI units.
struct LogSegment {
  long id = 0;              // the log's `segment` value, or a running count when gaps split one
  std::string source;       // the file it came from
  long first_line = 0;      // the file line of its first sample (for messages)
  std::vector<double> t_s;  // [s] strictly increasing
  // Measured wheel speeds [rad/s], + forward: per side (the mean of its wheels when the log gives
  // each wheel), and per wheel (fl, fr, rl, rr) when the log gives them.
  std::vector<double> wheel_left_rad_s, wheel_right_rad_s;
  std::vector<double> wheel_fl_rad_s, wheel_fr_rad_s, wheel_rl_rad_s, wheel_rr_rad_s;
  // Commanded wheel speeds [rad/s] (from cmd_v_m_s / cmd_w_rad_s through the scenario's wheel
  // radius and track when the log commands the body).
  std::vector<double> cmd_left_rad_s, cmd_right_rad_s;
  std::vector<double> x_m, y_m, yaw_rad;  // measured pose, any fixed frame; yaw unwrapped
  std::vector<double> vx_m_s, vy_m_s, yaw_rate_rad_s;   // measured body velocity (body axes)
  std::vector<double> current_left_A, current_right_A;  // motor current per side [A]
  std::vector<double> voltage_left_V, voltage_right_V;  // motor voltage per side [V]
  std::vector<double> battery_V, battery_A;
  size_t size() const { return t_s.size(); }
};

// A sensor whose rows repeat the previous row's values exactly: one slower than the log's rows,
// its last value written again until the next arrives (a 10 Hz lidar pose in a 20 Hz log).
struct SensorRepeats {
  std::string sensor;  // "pose", "wheel speeds", "motor currents", ...
  long rows = 0;       // rows after a segment's first
  long repeated = 0;   // of them, those equal to the row before in every column of the sensor
  long segments = 0, slow_segments = 0;  // segments it is measured in, and slower than the rows
  double fraction() const { return rows > 0 ? double(repeated) / double(rows) : 0.0; }
};

struct DriveLog {
  std::vector<std::string> sources;
  std::vector<LogSegment> segments;
  std::vector<std::string> columns_used;     // canonical names found
  std::vector<std::string> columns_ignored;  // headers not mapped to a canonical name
  long rows_skipped = 0;                     // bad rows skipped under skip_bad_rows
  // Every sensor the log measures, how often its rows repeat (drive_log.cpp: what a repeat is),
  // and what the reader did about it: rows where no measured quantity is new dropped, and the
  // wheel speeds of the rows kept that only repeat interpolated between their new samples.
  std::vector<SensorRepeats> repeats;
  long rows_repeated_dropped = 0;
  long wheel_samples_interpolated = 0;
  // Segments longer than LogReadOptions::max_segment_rows, and the pieces they were cut into.
  long segments_cut = 0, pieces = 0;
  // The wheel speeds against the motor's no-load speed (LogReadOptions::no_load_wheel_speed_rad_s):
  // samples (side speeds, both sides), those beyond it, and the largest |speed| [rad/s].
  long wheel_samples = 0, wheel_samples_beyond_motor = 0;
  double max_wheel_speed_rad_s = 0;
};

// A sensor counts as slower than the log's rows when at least this fraction of its rows repeat
// the previous one exactly, and it has new values (two at least after the first: a value that
// never changes in a segment, a steady synthetic wheel speed, is no rate). A real sensor's noise
// makes two of its own samples equal bit for bit only by rare chance (a quantised encoder at
// constant speed aside, which repeats in runs, not in every other row), so a third of the rows is
// far above chance and below the half a sensor at half the log's rate gives.
constexpr double kSlowSensorRepeatFraction = 1.0 / 3.0;
// A segment is cut into pieces of at most this many rows: a replay holds the segment and a
// trace of it per backend (13 series), and 10^5 rows (1000 s at 100 Hz) of both are about
// 40 MB; a continuous 10^7-row log in one piece would take gigabytes.
constexpr size_t kMaxSegmentRows = 100000;

struct LogReadOptions {
  // canonical name -> header in the file. With a mapping, headers neither mapped nor canonical
  // are ignored (a ROS 2 export's other topics); without one, such a header is refused (a
  // misspelt canonical name).
  std::map<std::string, std::string> columns;
  std::map<std::string, double> scale;  // canonical name -> factor to SI
  bool skip_bad_rows = false;
  bool show_progress = false;
  // The scenario's, for body commands (cmd_v_m_s, cmd_w_rad_s) into wheel speeds by (4)-(5):
  // wheel radius and track [m]; 0: a log with body commands is refused.
  double wheel_radius_m = 0, track_m = 0;
  // [A] the motor's stall current (supply / winding resistance): a current over 10x it cannot
  // have been measured; 0: not checked.
  double stall_current_A = 0;
  // [rad/s] the motor's no-load speed at the wheel (supply / Ke): the wheel speeds beyond it are
  // counted (DriveLog); 0: not counted.
  double no_load_wheel_speed_rad_s = 0;
  // Rows repeating a slower sensor's values are kept as they are (no drop, no interpolation).
  bool keep_repeated_rows = false;
  size_t max_segment_rows = kMaxSegmentRows;
};

// Throws InputError (file:line, the column, what was expected) on bad input.
DriveLog readDriveLog(const std::vector<std::string>& paths, const LogReadOptions& options);

// The same, as a stream: each segment is handed to `take` as soon as it is complete, and only
// one segment is held at a time (a 10^7-row log of short segments in a few MB). `log` gets
// everything but the segments.
void streamDriveLog(const std::vector<std::string>& paths, const LogReadOptions& options,
                    DriveLog& log, const std::function<void(LogSegment&&)>& take);

// Every canonical column name, in the order the README lists them.
const std::vector<std::string>& driveLogColumns();

}  // namespace amr
