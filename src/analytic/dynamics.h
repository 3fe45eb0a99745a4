// The analytic robot dynamics: eqs (6)-(11) and (14)-(15) forward, (16)-(21) inverse.
// Two variants read the same immutable parameters:
//  - Paper: exactly as the paper writes them. Rolling resistance μr·m·g has no sign (8); the
//    sliding moment uses the half-track L/2 as lever arm (7),(9); μv serves both (10) and (11);
//    no wheel or rotor inertia.
//  - Extended: what a four-wheel skid-steer with wheels at (±a, ±b) and equal loads N = m·g/4
//    adds, for the wheel contact law it runs on (contact_law.h). The wheels slide in every turn;
//    with Coulomb's circle each wheel's friction opposes its slip velocity, so in a turn about a
//    point the wheels must spin faster than unicycle kinematics say: the slips that balance the
//    forces make the friction at every wheel point at the turn's centre and leave the same slip
//    pattern on any arc as in place (a translation at v adds no slip). The sides then move as if
//    the track were L_eff = 2·b_eff, b_eff = (b² + k²a²)/b with k = μ_lat/μ_long (1 for the circle;
//    the instantaneous centres of rotation of the two sides lie b_eff from the centre line), and
//    turning costs, at any radius, a drive force μs·N·a/√(b² + k²a²) per wheel: the sliding
//    moment M = (L_eff/2R)(τr − τl) = μs·m·g·a·√(b² + k²a²)/b, and M·|ω| of sliding power. The
//    pyramid (both friction directions clamped on their own) gives b_eff = b
//    and M = μs·m·g·a, the unicycle kinematics. Rolling resistance μr·m·g/2 on each side opposes
//    that side's rolling (so it also resists turning in place, by μr·m·g·b_eff); wheel and rotor
//    spin inertia J add m_eff = m + 4J/R² and Iz_eff = Iz + 4J·b_eff²/R²; viscous drag μv per
//    unit wheel-rim speed gives μv·b_eff² for rotation. Not modelled: the centripetal force m·v·ω,
//    which takes a share of order v·ω/(μs·g) of the same friction budget on tight arcs.
// Signs: τl, τr are side totals (two motors a side), positive driving forward. sgn(0) = 0 in the
// inverse, as written; the forward step reads the sliding term as stick-slip (zero yaw rate holds
// while the drive is below the friction bound) and regularises the extended rolling sign over
// kRollingSignEps.
#pragma once

#include "analytic/contact_law.h"

namespace amr {

enum class Variant { Paper, Extended };
const char* variantName(Variant v);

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
  double grade_rad = 0,
         grade_heading_rad = 0;  // the floor's slope and uphill direction (Extended only)
};

struct InverseResult {
  double F_total_N = 0;                      // (16)
  double tau_total_Nm = 0;                   // (17)
  double F_left_N = 0, F_right_N = 0;        // (18)-(19)
  double tau_left_Nm = 0, tau_right_Nm = 0;  // (20)-(21), side totals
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
};
AnalyticCoeffs coefficients(const AnalyticParams& p);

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
};

// The extended variant's wheel kinematics beyond the lumped track L_eff: the side rim speeds
// [m/s] and the lateral velocity of the centre [m/s, +left] at which the Coulomb forces of the
// four wheels (circle or ellipse, equal loads m·g/4) supply m·(dv/dt − ω·v_y) along the robot,
// the centripetal m·v·ω across it and Iz·dω/dt about z, quasi-steadily (dv_y/dt neglected).
// Without accelerations and centripetal load it is L_eff exactly; in a yaw ramp the wheels must
// spin ahead of ω·b_eff for the friction to turn the robot, and on an arc the centripetal force
// takes friction from the turn (the chassis slips outwards; the sides' centres of rotation move
// in or out with a/b). Above some lateral acceleration no steady state exists (the robot
// spirals out): 9 % of μs·g for a = 0.2, b = 0.25 m at 2 rad/s, beyond 16 % for a = 0.10,
// b = 0.14 m (the rounded square's corners), found by continuation in v.
// The pyramid's longitudinal friction sticks at the unicycle speeds: L_eff = L, v_y from the rest.
struct SideSlip {
  double u_left_m_s = 0, u_right_m_s = 0, v_lateral_m_s = 0;
};
// Slip speeds [m/s] below which Coulomb's force direction is regularised (a stiff creep): far
// below the slips of any turn (ω·a, 1 mm/s at 0.01 rad/s), far above the solve's rounding.
constexpr double kSlipRegularisation_m_s = 1e-5;
// Newton's method from the better of `guess` (the previous step's answer) and the lumped
// kinematics v ∓ ω·L_eff/2; returns the best iterate when the demand exceeds what the friction
// can supply.
SideSlip sideSlip(const AnalyticParams& p, double v, double w, double dv_dt, double dw_dt,
                  const SideSlip& guess, double heading_rad = 0);

inline BodyVelocity forwardStep(const AnalyticCoeffs& c, const BodyVelocity& s, double tau_left,
                                double tau_right, double dt) {
  return ForwardStepper(c, dt).step(s, tau_left, tau_right);
}

}  // namespace amr
