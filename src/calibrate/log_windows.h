// A log cut into the windows a fit replays (issue 30 item 3): each window starts from the log's
// own pose and wheel speeds at its first sample (replaySegment), so a window's drift — the
// heading error a replay integrates, the lateral velocity it starts without — ends with it and
// does not weigh on the next. A continuous log of a minute is a few dozen windows; a log already
// in short segments (the Husky's 2-s windows) is left as it is. Whole-log replay stays `replay`'s.
#pragma once

#include <vector>

#include "io/drive_log.h"

namespace amr {

// [s] The windows' length by default: long enough that a window's motion shows its parameters
// (a 90-degree turn of the smooth route takes 0.6 s, its accelerations 1 s), short enough that
// a replay from the window's measured start does not drift away from the log: a heading error of
// the start's 5 mrad noise moves a 0.3 m/s robot by 6 mm in 4 s, under the pose's 2-cm noise
// scale (calibrate/log_residuals.cpp).
constexpr double kDefaultWindow_s = 4.0;

// Each segment cut into consecutive windows of `window_s` [s] (the last one of a segment takes in
// a remainder shorter than half a window; a segment shorter than 1.5 windows stays whole). The
// windows keep their segment's source, and their first_line is the file line of their first
// sample; ids run from 0 in order. window_s <= 0: the segments as they are.
std::vector<LogSegment> cutWindows(const std::vector<LogSegment>& segments, double window_s);

}  // namespace amr
