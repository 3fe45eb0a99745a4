// The physical range of every value amrtwin reads, with the reason for each bound. A value
// outside its range is refused at load time (InputError, exit 2), before any work: these bounds
// are generous for a small indoor robot, so a value outside one is a typo or an attack, not a
// robot amrtwin was built for. SI units, as the values are held inside.
#pragma once

#include <cstddef>

#include "common/input_error.h"

namespace amr::limits {

// --- Files ---------------------------------------------------------------------------------------
// Every text input (scenario, URDF, datasheet, profile CSV): a profile of 1e6 samples at ~30
// bytes a line is the largest legitimate one; anything bigger is refused before it is read.
constexpr std::size_t kMaxInputFileBytes = 32u << 20;
// XML element nesting: a URDF is 4 deep (robot/link/visual/geometry/box); TinyXML recurses per
// level and overflows the stack near 50,000, so the nesting is counted before it parses.
constexpr int kMaxXmlDepth = 32;
// YAML nesting of collections: a scenario is 3 deep (controller.pose_tracking.k_x, waypoints).
constexpr int kMaxYamlDepth = 16;
// YAML nodes in a scenario, aliases expanded: the longest route (kMaxRouteWaypoints, 3 nodes a
// point) and every section fit in 1e5; an alias bomb is refused after that many, in milliseconds.
constexpr long kMaxYamlNodes = 100000;
// JSON nesting (a VDA 5050 order): an action parameter's list value is 8 deep
// (nodes[i].actions[j].actionParameters[k].value[l]).
constexpr int kMaxJsonDepth = 16;
// Waypoints of a route file (a VDA 5050 order's nodes, and its edges; a waypoint CSV's lines): a
// fleet manager sends tens; a shift repeats a route through `mission:`, not a longer file.
constexpr std::size_t kMaxRouteWaypoints = 10000;
// A scenario's name becomes a folder under --out: [A-Za-z0-9][A-Za-z0-9._-]*, at most this long.
constexpr std::size_t kMaxNameLength = 64;

// --- Work bounds (--allow-large multiplies them by kLargeWorkFactor) -----------------------------
// Simulation steps of one run (settling + every mission): 4e7 is 11 h of robot time at 1 ms, a
// shift with room to spare, about 14 min of physics at the README's 46-48 k steps/s.
constexpr double kMaxSteps = 4e7;
// Rows of a time series: a run's log (past RunConfig::max_kept_log_rows spooled to a temporary
// file, 216 bytes a row: 216 MB of disk at 1e6) and a profile CSV (held in memory, 24 bytes a
// sample; its inverse streams out).
constexpr double kMaxLogRows = 1e6;
// --allow-large (run, sweep, characterize; not a profile CSV, which is held in memory): 4e10 steps
// (about 9 days of physics), 1e9 rows (216 GB of spooled log). The step
// and row counters are 64-bit; past this the request is a typo, not a large study.
constexpr double kLargeWorkFactor = 1000;
// Snapshot side, as the --image-width/--image-height flags accept: 8192² RGBA is 256 MB.
constexpr Range kImageSide_px{16, 8192, "px", "a snapshot side the renderer can allocate"};

// --- Robot and floor -----------------------------------------------------------------------------
constexpr Range kLinkMass_kg{0, 1e4, "kg", "a link of a mobile robot, not a vehicle", true};
constexpr Range kPayload_kg{0, 1e4, "kg", "a load a mobile robot carries"};
// A scenario's (or a calibration's) change of its URDF's robot (model/robot_adjustments.h).
constexpr Range kComOffset_m{-1, 1, "m", "the CoM moved within a metre of where the URDF puts it"};
constexpr Range kWheelRadiusScale{0.5, 2, "", "a tyre's rolling radius within 2x of its nominal"};
constexpr Range kPrincipalInertia_kgm2{0, 1e4, "kg*m^2", "a link of at most 1e4 kg and 10 m"};
constexpr Range kOffsetInertia_kgm2{-1e4, 1e4, "kg*m^2", "a link of at most 1e4 kg and 10 m"};
constexpr Range kLength_m{0, 100, "m", "a part of a robot, not a building", true};
constexpr Range kOffset_m{-100, 100, "m", "a part of a robot, not a building"};
constexpr Range kAngle_rad{-10, 10, "rad", "an angle within about ±3 turns"};
constexpr Range kMeshScale{1e-6, 1e6, "", "a unit conversion (mm to m is 1e-3)"};
// Friction coefficients: rubber on dry concrete is ~1; 10 is already glue.
constexpr Range kFrictionCoefficient{0, 10, "", "rubber on concrete is about 1"};
constexpr Range kFloorFriction{0, 10, "", "a floor that gives some grip; 10 is glue", true};
// Bullet's rolling/spinning friction is a length (the lever arm of the normal force): a tyre's
// is a millimetre or two; 5 cm would stop a 6 cm wheel from rolling at all.
constexpr Range kFrictionLength_m{0, 0.05, "m", "a tyre's rolling-resistance arm is ~1 mm"};
// The slip law's characteristic slip velocity (analytic/slip_law.h): a turn's wheels slip at
// ω·a, 0.01-0.5 m/s; a scale above 2 m/s makes every wheel a viscous damper, no friction bound.
constexpr Range kSlipVelocity_m_s{0, 2, "m/s", "a turn's wheels slip at 0.01-0.5 m/s"};
constexpr Range kViscous_N_s_per_m{0, 100, "N*s/m", "100 N at 1 m/s: more than the motors push"};
// A ramp, not a wall: building ramps are 8-12 %, loading ramps about 20 %; 50 % (26.6°) already
// asks a tyre for μ = 0.5 just to stand.
constexpr Range kGrade_percent{0, 50, "%", "a ramp in a building is at most about 20 %"};
constexpr Range kHeading_deg{-360, 360, "deg", "a direction about +z"};
constexpr Range kGravity_m_s2{0.1, 30, "m/s^2", "from a small moon to well above Jupiter (24.8)"};

// --- Route and motion limits ---------------------------------------------------------------------
constexpr Range kCoordinate_m{-1e4, 1e4, "m", "a route within 10 km of the origin"};
constexpr Range kCornerRadius_m{0, 1e3, "m", "a rounded corner of a route", true};
constexpr Range kSpeed_m_s{1e-3, 20, "m/s", "from 1 mm/s to faster than any indoor robot"};
constexpr Range kAcceleration_m_s2{1e-3, 100, "m/s^2", "up to 10 g"};
constexpr Range kYawRate_rad_s{1e-3, 100, "rad/s", "up to 16 turns a second"};
// A skidpad circle (amrtwin characterize): tighter than 1 cm is turning in place, which it
// measures anyway; beyond 1 km the yaw rate at any speed is below what the contacts resolve.
constexpr Range kSkidpadRadius_m{0.01, 1e3, "m", "a circle a robot drives on a skidpad"};
constexpr Range kYawAcceleration_rad_s2{1e-3, 1e4, "rad/s^2", "what a wheel's grip can give"};

// --- Drive ---------------------------------------------------------------------------------------
constexpr Range kSupply_V{1, 1000, "V", "from a single cell to a traction battery"};
constexpr Range kCurrent_A{0, 1000, "A", "a motor of a mobile robot"};
constexpr Range kCurrentLimit_A{0.01, 1000, "A", "a driver's limit, from 10 mA"};
constexpr Range kSpeedGain_V_per_rad_s{0, 1e3, "V/(rad/s)", "1e3 V per rad/s saturates at once"};
constexpr Range kIntegralGain_V_per_rad{0, 1e5, "V/rad", "an integrator that saturates at once"};
constexpr Range kTrackingGain{0, 1e3, "", "a pose-tracking gain (1/s, 1/m^2, 1/m)"};
constexpr Range kDeadband_m{0, 1, "m", "a pose-tracking deadband"};
constexpr Range kDeadband_rad{0, 3.15, "rad", "a heading deadband, at most half a turn"};

// --- Motor datasheet (at the output shaft; in the datasheet's units, as the file gives them) -----
constexpr Range kNominalVoltage_V{1, 1000, "V", "a DC motor's rating"};
constexpr Range kMotorSpeed_rpm{1, 1e5, "rpm", "a gearmotor's output shaft"};
constexpr Range kStallTorque_Nm{1e-4, 1e4, "N*m", "a micro-motor to a wheel hub drive"};
constexpr Range kStallTorque_kgcm{1e-3, 1e5, "kg*cm", "a micro-motor to a wheel hub drive"};
constexpr Range kGearRatio{0.01, 1e4, "", "a gearbox ratio"};
constexpr Range kInductance_mH{0, 1e3, "mH", "a DC motor's armature inductance is a few mH"};
constexpr Range kRotorInertia_gcm2{0, 1e7, "g*cm^2", "a motor rotor (1e7 g*cm^2 is 1 kg*m^2)"};
constexpr Range kPower_W{1e-3, 1e6, "W", "a motor's output power"};
constexpr Range kTorqueConstant_Nm_per_A{1e-4, 100, "N*m/A", "a motor's torque constant"};
// A fit's motor values (the datasheet derives them; motor/datasheet.h).
constexpr Range kArmatureResistance_ohm{0, 1e3, "ohm", "a DC motor's winding, from milliohms",
                                        true};
constexpr Range kFrictionTorque_Nm{0, 1e4, "N*m", "below the largest stall torque amrtwin takes"};
// A gearbox returns at most what goes in: Kt/Ke = η ≤ 1 (a small excess is datasheet rounding).
constexpr Range kGearboxEfficiency{0, 1.0 + 1e-9, "", "a gearbox cannot output more than it takes",
                                   true};

// --- Contact physics -----------------------------------------------------------------------------
constexpr Range kContactStiffness_N_per_m{1e2, 1e9, "N/m", "from a soft tyre to steel on steel"};
constexpr Range kContactDamping_N_s_per_m{0, 1e7, "N*s/m", "critical damping of the stiffest"};
constexpr Range kLongitudinalFrictionRatio{0.2, 5, "", "mu_long/mu_lat of real tyres lies near 1"};
constexpr Range kSolverIterations{1, 1000, "", "20 gives the torque to 1e-5 N*m (measured)"};
constexpr Range kSettle_s{0, 10, "s", "soft contacts settle in a fraction of a second"};

// --- Time ----------------------------------------------------------------------------------------
constexpr Range kTimeStep_s{1e-6, 0.1, "s", "from 1 µs; the fastest dynamics set the real limit"};
constexpr Range kLogInterval_s{1e-6, 10, "s", "a logged time series"};
constexpr Range kTime_s{0, 1e6, "s", "a time within 11 days"};
constexpr Range kActionDuration_s{0, 3600, "s", "a pick, a drop, a charge stop within an hour"};
// A profile CSV's samples: the inverse divides by their spacing.
constexpr Range kSampleSpacing_s{1e-6, 1e3, "s",
                                 "the time since the previous sample: the inverse differentiates"};
constexpr Range kSignedSpeed_m_s{-20, 20, "m/s", "faster than any indoor robot"};
constexpr Range kSignedYawRate_rad_s{-100, 100, "rad/s", "16 turns a second"};

// --- Camera --------------------------------------------------------------------------------------
constexpr Range kCameraDistance_m{0.01, 1e3, "m", "a camera in front of a robot-sized scene"};
constexpr Range kCameraElevation_deg{1, 89, "deg", "above the floor, not straight overhead"};
constexpr Range kCameraAzimuth_deg{-360, 360, "deg", "a direction about +z"};
constexpr Range kFieldOfView_deg{5, 160, "deg", "a pinhole camera; beyond 160 it degenerates"};
// Seconds of the run a second of video: from 100x slow motion to a day in 15 minutes.
constexpr Range kVideoSpeed{0.01, 1e2, "", "slow motion to a fast replay (a long run is faster)"};

}  // namespace amr::limits
