// The wheel speeds a replay follows, smoothed (issue 30 item 2). A log's wheel speeds are encoder
// counts differenced over a sample: quantised to q = δ/Δt (δ the angle of one count, Δt the
// sample interval), a step of q between samples where the wheel barely changed. Followed as they
// are (linear between samples), each such step is an acceleration of q/Δt — 15 rad/s² for a
// 2048-count encoder at 100 Hz — that the wheel-speed loop and the feed-forward turn into
// current: spikes of 1-2 A on a robot whose side currents are 0.8 A RMS (issue 30). What the
// motors' currents follow is the wheels' motion, not the quantisation, so the replay follows the
// speeds smoothed by a local linear regression with triangular weights (a first-degree
// Savitzky–Golay filter of half-width h: at a window's ends it fits the one side there is, so a
// speed that is ramping is not flattened), h from the resolution the log shows.
#pragma once

#include <vector>

#include "io/drive_log.h"

namespace amr {

// [m/s²] The rim acceleration noise the smoothed speeds may keep from the quantisation: a force
// error of 0.3 % of the robot's weight (m·a against m·g), under 1 % of what a turn's friction
// takes on a floor of grip 0.3 and more; on the smooth route's robot (8 kg, R 0.06 m, 0.375 N·m/A
// at the wheel) about 20 mA a side, a driver's current-sense noise.
constexpr double kSmoothedAccelNoise_m_s2 = 0.03;
// The quantisation's slope noise after the filter: σ_α ≈ c·q·Δt/h² rad/s², c measured on
// differenced encoder counts of a wheel turning at a varying rate (0.70 for one encoder, 0.62
// for the mean of a side's two, whose quantum is q/2: 1.24 in terms of the quantum it shows).
constexpr double kQuantisationSlopeFactor = 1.25;
// [s] The widest half-width: the smooth route's accelerations change over 0.25 s and more
// (a 4 rad/s² ramp to 2.7 rad/s takes 0.7 s), which a narrower filter keeps.
constexpr double kMaxSmoothing_s = 0.25;

// The smallest non-zero step between successive samples [the series' unit]: the quantum of a
// quantised series, about 0 for a smooth one; 0 when no two samples differ.
double speedQuantum(const std::vector<double>& w);

// [s] h for a segment's wheel speeds: √(c·q·Δt·R/a) (c kQuantisationSlopeFactor, q the larger of
// the sides' quanta [rad/s], Δt the median sample interval, R the wheel radius [m], a
// kSmoothedAccelNoise_m_s2), at most kMaxSmoothing_s; 0 for a series with no quantum (constant).
double smoothingHalfWidth_s(const LogSegment& seg, double wheel_radius_m);

// y at each t[i] by the weighted least-squares line through the samples within h of it, the
// weights 1 − |t_j − t_i|/h; y[i] itself where fewer than two samples have weight.
std::vector<double> smoothedSeries(const std::vector<double>& t, const std::vector<double>& y,
                                   double h_s);

}  // namespace amr
