// The analytic robot dynamics: eqs (6)-(11) and (14)-(15) forward, (16)-(21) inverse.
// Two variants read the same immutable parameters:
//  - Paper: exactly as the paper writes them. Rolling resistance μr·m·g has no sign (8); the
//    sliding moment uses the half-track L/2 as lever arm (7),(9); μv serves both (10) and (11);
//    no wheel or rotor inertia.
//  - Extended: what a four-wheel skid-steer with wheels at (±a, ±b) adds, for the wheel contact
//    law it runs on (contact_law.h) and the loads its CoM puts on the wheels. With the CoM on the
//    axle midline (equal loads N = m·g/4) in closed form, as follows. The wheels slide in every
//    turn; with Coulomb's circle each wheel's friction opposes its slip velocity, so in a turn
//    about a point the wheels must spin faster than unicycle kinematics say: the slips that balance
//    the forces make the friction at every wheel point at the turn's centre and leave the same slip
//    pattern on any arc as in place (a translation at v adds no slip). The sides then move as if
//    the track were L_eff = 2·b_eff, b_eff = (b² + k²a²)/b with k = μ_lat/μ_long (1 for the circle;
//    the instantaneous centres of rotation of the two sides lie b_eff from the centre line), and
//    turning costs, at any radius, a drive force μs·N·a/√(b² + k²a²) per wheel: the sliding
//    moment M = (L_eff/2R)(τr − τl) = μs·m·g·a·√(b² + k²a²)/b, and M·|ω| of sliding power. The
//    pyramid (both friction directions clamped on their own) gives b_eff = b
//    and M = μs·m·g·a, the unicycle kinematics. Rolling resistance μr·m·g/2 on each side opposes
//    that side's rolling (so it also resists turning in place, by μr·m·g·b_eff); wheel and rotor
//    spin inertia J add m_eff = m + 4J/R² and Iz_eff = Iz + 4J·b_eff²/R²; viscous drag μv per
//    unit wheel-rim speed gives μv·b_eff² for rotation. Not modelled in the lumped step: the
//    centripetal force m·v·ω, which takes a share of order v·ω/(μs·g) of the same friction budget
//    on tight arcs (the wheel-speed targets carry it: analytic/skid_solution.h).
//    With the CoM off the midline the loads differ and the lumped L_eff, M and the pivot come
//    from the quasi-static Coulomb solution in place (SkidSolver, exact Coulomb, once per run):
//    the robot pivots near its loaded axle, at icr_x, and its yaw inertia about the pivot is
//    Iz + m·((c_x − icr_x)² + c_y²).
// Signs: τl, τr are side totals (two motors a side), positive driving forward. sgn(0) = 0 in the
// inverse, as written; the forward step reads the sliding term as stick-slip (zero yaw rate holds
// while the drive is below the friction bound) and regularises the extended rolling sign over
// kRollingSignEps.
#pragma once

#include <array>
#include <string>

#include "analytic/contact_law.h"
#include "model/drive_topology.h"

namespace amr {

enum class Variant { Paper, Extended };
const char* variantName(Variant v);
// The variant variantName calls `name`; std::invalid_argument for any other name.
Variant variantNamed(const std::string& name);

struct AnalyticParams {
  Variant variant = Variant::Paper;
  double m_kg = 0;       // m, total mass
  double Iz_kgm2 = 0;    // Iz, yaw inertia about the CoM
  double R_m = 0;        // R, wheel radius
  double L_m = 0;        // L, left-right wheel distance (track) = 2b
  double a_m = 0;        // a, half-wheelbase (Extended only)
  double mu_r = 0;       // μr, rolling resistance coefficient [-]
  double mu_s = 0;       // μs, lateral sliding friction coefficient [-]
  double mu_v = 0;       // μv, viscous coefficient [N·s/m] (the paper reuses it in N·m·s (11))
  double g_m_s2 = 9.81;  // g
  double wheel_inertia_kgm2 = 0;  // J per wheel: spin + reflected rotor (Extended only)
  ContactLaw contact_law = ContactLaw::Circle;  // the wheel friction law (Extended only)
  double longitudinal_friction_ratio = 1.0;     // μ_long/μ_lat, Ellipse only
  // v_s [m/s]: the friction grows with the slip speed over it (analytic/slip_law.h; Circle and
  // Ellipse, Extended only); 0: Coulomb's law.
  double slip_velocity_m_s = 0;
  double grade_rad = 0,
         grade_heading_rad = 0;  // the floor's slope and uphill direction (Extended only)
  // The CoM [m] from the wheel-centre midpoint, forward and left, and its height above the floor:
  // the wheel loads (analytic/skid_solution.h). Extended only; a fit may vary them.
  double com_x_m = 0, com_y_m = 0, com_height_m = 0;
  // How a side's two wheels are driven (Extended only): chained at one speed (per_side), or a
  // motor each on the side's one voltage (per_wheel), whose torques then differ by
  // motor_damping_Nm_s = Kt·Ke/Ra [N·m·s/rad] times the wheels' speed difference.
  // per_wheel needs motor_damping_Nm_s > 0: with equal torques front and rear (no damping) and
  // equal loads the balances leave the front/rear split undetermined (a singular Jacobian).
  DriveTopology drive = DriveTopology::PerSide;
  double motor_damping_Nm_s = 0;
  // per_wheel: the rest of each motor's law on the side's one voltage (motor/dc_motor.h), which
  // decides the front and rear torques once a wheel regenerates or stops: its friction τf·sgn(ω)
  // [N·m] regularised over motor_friction_eps_rad_s, and the torque per current while the load
  // drives the motor, Ke/η, as a ratio to Kt = η·Ke: 1/η² (1 and 0: the linear law τ = Kt·i).
  double motor_friction_Nm = 0, motor_friction_eps_rad_s = 0.01;
  double motor_regen_torque_ratio = 1;
};

struct InverseResult {
  double F_total_N = 0;                      // (16)
  double tau_total_Nm = 0;                   // (17)
  double F_left_N = 0, F_right_N = 0;        // (18)-(19)
  double tau_left_Nm = 0, tau_right_Nm = 0;  // (20)-(21), side totals
};

// A turn's lumped figures at one yaw rate. With chained sides or equal loads they do not depend
// on it (Coulomb's friction does not depend on the slip's size); with a slip velocity v_s > 0
// the moment does (it grows as g(S/v_s), S the wheels' slip speed), and with unequal loads the
// track and pivot as well (docs/contact_law.md). With a motor a wheel on one
// voltage and unequal loads they do: the motors' torque difference k_m·Δω grows with the turn
// against the friction's fixed size, so a slow turn runs the light wheels freely (a wider
// track), a fast one holds them near the side's speed (measured in physics, CoM 0.4·a ahead:
// 0.420 m at 0.1 rad/s, 0.355 m at 2 rad/s; the default robot's geometric track is 0.28 m).
struct TurnFigures {
  double L_m;            // effective track (u_R − u_L)/ω, the sides' mean rim speeds
  double M_slide_Nm;     // (L/2R)(τr − τl) the turn needs
  double M_friction_Nm;  // the friction's work per radian: M_slide less the motors' circulation
  double icr_x_m;        // the pivot ahead of the wheel-centre midpoint
  double spread_left_m, spread_right_m;  // (u_front − u_rear)/ω of each side
};
// The yaw rates of the table: uniform in s = |ω|/(|ω| + 1 rad/s) from 0.05 to 20 rad/s, clamped
// outside; linear between nodes (the figures change by < 1 % between neighbours).
constexpr int kTurnNodes = 17;
constexpr double kTurnTableMin_rad_s = 0.05, kTurnTableMax_rad_s = 20.0;
struct TurnTable {
  bool varies = false;  // false: every node is the run's constants
  std::array<TurnFigures, kTurnNodes> node{};
};

// The lumped coefficients a variant uses, computed once per run (not per step).
struct AnalyticCoeffs {
  double m_eff_kg;     // m (Paper) or m + 4J/R² (Extended)
  double Iz_eff_kgm2;  // Iz (Paper) or Iz + 4J·b_eff²/R² (Extended)
  double F_roll_N;     // μr·m·g, (8)
  double M_slide_Nm;   // (L/2)·μs·m·g, (7),(9); or μs·m·g·a·√(b² + k²a²)/b (Extended)
  double c_lin_N_s_per_m;  // μv, (10)
  double c_rot_Nm_s;       // μv (11); or μv·b_eff² (Extended)
  double R_m;
  double L_m;          // the track of (4),(5),(18),(19): L (Paper) or L_eff = 2·b_eff (Extended)
  bool roll_per_side;  // Extended: each side's rolling resistance opposes that side's motion
  double F_grade_N;    // Extended: m·g·sinθ down the slope (the loads above carry cosθ)
  double grade_heading_rad;
  double icr_x_m;  // Extended: the in-place pivot ahead of the wheel-centre midpoint [m]
  TurnTable turn;  // Extended: L, M and the pivot by yaw rate (L_m, M_slide_Nm at 1 rad/s)
};
AnalyticCoeffs coefficients(const AnalyticParams& p);

// The turn's figures at yaw rate ω: the table's, or the constants when they do not vary.
TurnFigures turnFigures(const AnalyticCoeffs& c, double w_rad_s);

// The lumped coefficients' in-place solution regularises Coulomb's force direction over this
// share of the wheels' lateral slip ω·a: a wheel that stops sliding (a pivot on a loaded axle,
// a free-running wheel of a per_wheel drive) then stays smooth in the parameters, at a bias of
// the order of its square (1e-6), which the ratio to the centred solution cancels further.
constexpr double kLumpedSlipRegularisation = 1e-3;

// Side speed below which the extended rolling resistance is ramped to zero in the forward step
// (its sign is undefined at rest; 1 mm/s is far below any commanded speed).
constexpr double kRollingSignEps_m_s = 1e-3;

// The slope's pull against forward motion at a heading in the floor's frame: m·g·sinθ·cos(ψ −
// ψ_up). Its component across the path is not modelled (the friction holds it; a tilted floor is a
// ramp, driven along or across, not a skidpad).
double gradeForce(const AnalyticCoeffs& c, double heading_rad);

// Rolling resistance (8) as a force against v and a moment about z.
// Paper: F = μr·m·g whatever the motion, M = 0. Extended: μr·m·g/2 on each side against the
// side's speed v ± ω·L/2, with the sign regularised over eps (eps = 0: the exact sgn).
struct RollingLoad {
  double F_N, M_Nm;
};
RollingLoad rollingLoad(const AnalyticCoeffs& c, double v, double w, double eps_m_s);

double sgn(double x);  // −1, 0, +1

// (16)-(21): the side torques that impose v(t), ω(t) with accelerations dv/dt, dω/dt, at a heading
// in the floor's frame (it matters on a slope only).
InverseResult inverseDynamics(const AnalyticCoeffs& c, double v, double w, double dv_dt,
                              double dw_dt, double heading_rad = 0);
inline InverseResult inverseDynamics(const AnalyticParams& p, double v, double w, double dv_dt,
                                     double dw_dt, double heading_rad = 0) {
  return inverseDynamics(coefficients(p), v, w, dv_dt, dw_dt, heading_rad);
}

struct BodyVelocity {
  double v_m_s = 0, w_rad_s = 0;
};

// Steps of (14)-(15) under side torques τl, τr held over dt: semi-implicit, viscous implicit,
// Coulomb terms stick-slip. The divisions are done once, at construction: they sit on the
// step-to-step dependency chain that bounds the analytic backend's speed.
class ForwardStepper {
 public:
  ForwardStepper(const AnalyticCoeffs& c, double dt);
  BodyVelocity step(const BodyVelocity& s, double tau_left, double tau_right,
                    double heading_rad = 0) const;

 private:
  struct Axis {
    double gain;   // dt/M
    double decay;  // 1/(1 + dt·c/M): the implicit viscous term
  };
  AnalyticCoeffs c_;
  Axis v_, w_;
  double inv_R_, turn_arm_;  // 1/R and L/(2R)
  double half_inv_R_;        // 1/(2R): the turn arm at the table's L
};

inline BodyVelocity forwardStep(const AnalyticCoeffs& c, const BodyVelocity& s, double tau_left,
                                double tau_right, double dt) {
  return ForwardStepper(c, dt).step(s, tau_left, tau_right);
}

}  // namespace amr
