// What one backend produced for one run: the summary figures, the energy ledger, the motor-limit
// report and the decimated time series. Plain data, written out by io/.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "analytic/dynamics.h"
#include "analytic/kinematics.h"
#include "model/robot_model.h"
#include "results/run_verdict.h"

namespace amr {

// Energy flows over the run [J]. Motor side: electrical = copper + magnetic + gear/friction +
// wheel work. Robot side: wheel work = kinetic + rolling + sliding + viscous (+ residual).
struct EnergyLedger {
  double electrical_input_J = 0;        // Σ∫V·i dt over the four motors (net of regeneration)
  double copper_loss_J = 0;             // Σ∫Ra·i² dt
  double magnetic_energy_change_J = 0;  // Σ ½La(i_end² − i_start²)
  double gear_friction_loss_J = 0;  // Σ∫(Ke·ω·i − τ·ω) dt: gearbox efficiency and friction
  double wheel_work_J = 0;          // Σ∫τ·ω dt at the axles
  double kinetic_energy_change_J = 0;  // chassis and wheels
  double rolling_resistance_J = 0;
  double sliding_friction_J = 0;  // lateral (skid) sliding at the contacts
  double viscous_J = 0;
  double potential_energy_change_J = 0;  // physics: the CoMs' height changes (contact deflection)
  double contact_normal_J = 0;  // physics: work into the soft normal contacts (spring, damper)
  double battery_drawn_J = 0;   // ∫max(P_bus, 0) dt
  double regenerated_J = 0;     // ∫max(−P_bus, 0) dt: returned, or burnt in a brake resistor
  // The battery's side (a battery model or a mission; zero otherwise): the energy the cells gave,
  // = the internal loss + the standby electronics + the brake resistor + the electrical input.
  double battery_chemical_J = 0;       // Σ OCV·I·dt (net of what regeneration stored)
  double battery_internal_loss_J = 0;  // R0 and RC heat, RC charge change, charge inefficiency
  double standby_J = 0;                // ∫P_standby dt
  double brake_resistor_J = 0;         // regeneration the battery refused

  double batteryResidual_J() const;  // the cells' energy minus every battery-side sink and input

  double residual_J() const;  // electrical input minus every sink below
  double residualFraction() const {
    return battery_drawn_J > 0 ? residual_J() / battery_drawn_J : 0.0;
  }
};

// Where the electrical input goes: the residual is the input minus these, and a report that lists
// them adds up to the residual it prints.
struct LedgerSink {
  const char* label;
  double EnergyLedger::*field;
};
inline constexpr std::array<LedgerSink, 9> kLedgerSinks = {{
    {"copper loss", &EnergyLedger::copper_loss_J},
    {"magnetic energy change", &EnergyLedger::magnetic_energy_change_J},
    {"gear and brush friction", &EnergyLedger::gear_friction_loss_J},
    {"sliding (skid) friction", &EnergyLedger::sliding_friction_J},
    {"rolling resistance", &EnergyLedger::rolling_resistance_J},
    {"viscous", &EnergyLedger::viscous_J},
    {"kinetic energy change", &EnergyLedger::kinetic_energy_change_J},
    {"potential energy change", &EnergyLedger::potential_energy_change_J},
    {"soft-contact work", &EnergyLedger::contact_normal_J},
}};

inline double EnergyLedger::residual_J() const {
  double r = electrical_input_J;
  for (const auto& s : kLedgerSinks) r -= this->*s.field;
  return r;
}

// Where the cells' energy goes before it reaches the motors; the rest is electrical_input_J.
inline constexpr std::array<LedgerSink, 3> kBatterySinks = {{
    {"battery internal loss", &EnergyLedger::battery_internal_loss_J},
    {"electronics standby", &EnergyLedger::standby_J},
    {"regeneration burnt in the brake resistor", &EnergyLedger::brake_resistor_J},
}};

inline double EnergyLedger::batteryResidual_J() const {
  double r = battery_chemical_J - electrical_input_J;
  for (const auto& s : kBatterySinks) r -= this->*s.field;
  return r;
}

struct SaturationInterval {
  int wheel = 0;
  std::string kind;  // "voltage" or "current"
  double t_start_s = 0, t_end_s = 0;
  // [m] how much the distance to the commanded pose grew from the interval's start to its
  // largest within it: what the limit cost the route (results/run_verdict.h). Infinite: not
  // measured, judged as a limit that cost the route.
  double error_growth_m = std::numeric_limits<double>::infinity();
  // [rad] the same for the heading's difference (a turn in place that falls behind moves no
  // position).
  double heading_growth_rad = std::numeric_limits<double>::infinity();
};

// Contact statistics of one wheel over a physics run (absent for the analytic model, which rolls
// without slip by construction).
struct WheelContactStats {
  double mean_normal_force_N = 0;
  double slip_longitudinal_rms_m_s = 0;  // contact-point velocity along the wheel
  double slip_lateral_rms_m_s = 0;       // ... across it
};

struct LogRow {
  double t_s;
  double cmd_v_m_s, cmd_w_rad_s;
  Pose2 pose;
  double v_m_s, w_rad_s;
  std::array<double, kWheels> wheel_speed_rad_s, torque_Nm, current_A, voltage_V;
  double battery_current_A;
  double charge_drawn_Ah, energy_drawn_Wh;
  double soc, battery_voltage_V;  // the battery's state (soc 1 for the ideal battery)
};

// The state at the end of each mission's dwell.
struct MissionRecord {
  double t_end_s = 0;
  double soc = 0;
  double energy_Wh = 0;      // drawn at the battery's terminals since the run began
  double min_voltage_V = 0;  // the lowest terminal voltage during the mission
};

// The battery over a run: only with batteryAccounting(cfg).
struct BatteryReport {
  bool present = false;
  std::string model;
  double soc_start = 1, soc_end = 1;
  double voltage_start_V = 0, voltage_end_V = 0, min_voltage_V = 0;
  double heat_J = 0, polarisation_J = 0, charge_loss_J = 0;  // the internal loss, split
  double terminal_J = 0;                                     // ∫V_t·I dt, net
  bool collapsed = false;  // the drive asked for more power than the battery can give
  bool emptied = false;    // the terminal voltage stayed below the cutoff: the run ended there
  double time_to_empty_s = -1;
  int missions_completed = 0;  // missions whose drive was delivered
  std::vector<MissionRecord> missions;
};

class LogSpool;

// Which plant produced a result, and how the loop was closed on it.
struct BackendId {
  enum class Engine { Analytic, Physics };
  Engine engine = Engine::Analytic;
  Variant variant = Variant::Paper;  // the analytic plant's model (analytic only)
  bool tracked = false;              // the pose tracker closed the loop on the plant's pose
  bool physics() const { return engine == Engine::Physics; }
  // "analytic:paper", "analytic:extended", "physics", with ":tracked" when tracked.
  std::string name() const;
};

inline std::string BackendId::name() const {
  std::string n = physics() ? "physics" : std::string("analytic:") + variantName(variant);
  return tracked ? n + ":tracked" : n;
}

struct BackendResult {
  BackendId id;
  std::string backend;  // id.name(): the key in the summary and the time series
  double duration_s = 0;
  double distance_m = 0;
  double peak_motor_current_A = 0;
  double peak_battery_current_A = 0;
  double charge_Ah = 0;  // drawn from the battery
  double regenerated_Ah = 0;
  double net_charge_Ah = 0;  // drawn − regenerated, if the battery accepts regeneration
  double energy_Wh = 0;      // drawn from the battery
  double regenerated_Wh = 0;
  double paper_integrated_torque_Nms = 0;  // ∫(|τl| + |τr|) dt, side totals: the paper's quantity
  double paper_current_figure_As = 0;      // that divided by the paper's torque constant
  Pose2 final_pose;
  double final_pose_error_m = 0;  // against the commanded profile's end pose
  double final_heading_error_rad = 0;
  double path_deviation_rms_m = 0;  // RMS distance to the commanded pose at the same time
  // What was achieved beside what was commanded (results/run_verdict.h).
  double commanded_duration_s = 0;  // the profile's duration
  double commanded_distance_m = 0;  // the profile's path length ∫|v| dt
  bool arrived = false;             // ended within the goal tolerance
  double arrival_time_s = 0;        // from then on within the goal tolerance (if arrived)
  double final_speed_m_s = 0, final_yaw_rate_rad_s = 0;  // at the end of the run
  std::vector<RunWarning> warnings;  // what went wrong: empty for a run that did what was asked
  std::vector<RunWarning>
      notes;  // what ended the run as asked, worth saying (results/run_verdict.h)
  EnergyLedger ledger;
  std::vector<SaturationInterval> saturation;
  bool has_contact_stats = false;
  std::array<WheelContactStats, kWheels> wheel_contact{};
  BatteryReport battery;
  // The log, every log_interval_s; for a run of more rows than RunConfig::max_kept_log_rows,
  // only every k-th row, evenly spaced, and every row in full_log.
  std::vector<LogRow> log;
  std::shared_ptr<LogSpool> full_log;  // null: `log` holds every row
};

}  // namespace amr
