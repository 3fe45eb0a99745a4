// The analytic model as a plant: the lumped body of eqs (14)-(15) under the side torques (each
// side's two wheel torques summed), the kinematics (1)-(3) for the pose, and wheels that roll
// without slip: each wheel's speed follows from v, ω by (4)-(5) with the variant's track, so a
// side's two wheels turn at one speed, but for a motor a wheel on unequal loads, where they
// turn apart by the lumped spread (TurnFigures). The robot's half of the ledger is the model's own
// terms at each step's mid speeds. The body is rigid on rigid wheels: parallel to the floor, its
// base link's origin at the height that puts the axles at wheel radius.
// The extended variant's pose moves sideways as well: by the lateral velocity of the body's
// Coulomb solution on its own wheel loads at each step's twist and accelerations
// (analytic/skid_solution.h, the lateral velocity a state: m·dv_y/dt is the friction's too). It
// carries a robot that pivots off its origin (−icr_x·ω turning in place) and the chassis sliding
// out of a tight corner under the centripetal load (81.9 mm over the smooth route's first corner,
// Bullet 78.8 mm). The paper's (1)-(3) have no lateral velocity, and the pyramid law sticks at
// the unicycle speeds: their pose has none.
#pragma once

#include "analytic/skid_solution.h"
#include "config/run_config.h"
#include "loop/plant.h"

namespace amr {

class AnalyticPlant final : public Plant {
 public:
  explicit AnalyticPlant(const RunConfig& cfg);
  double wheelSpeed(int k) const override { return wheel_rad_s_[k]; }
  void step(const std::array<double, kWheels>& motor_torque_Nm) override;
  Pose2 pose() const override { return pose_.pose(); }
  Twist twist() const override { return {body_.v_m_s, lateral_m_s_, body_.w_rad_s}; }
  BodyState body() const override;
  void beginAccounting() override { ledger_ = EnergyLedger{}; }
  void report(BackendResult& r) const override;

 private:
  AnalyticParams p_;
  AnalyticCoeffs c_;
  ForwardStepper stepper_;
  bool slides_;              // the extended variant on a circle or ellipse: a lateral velocity
  SkidSolver slide_solver_;  // its solution at each step
  SideSlip slip_;            // the last step's, warm start and lateral state
  // Nothing asks a slide of a robot at rest sideways that drives straight, or of one with its CoM
  // on the midline that turns in place, on a level floor with its CoM on the centre line: v_y = 0
  // solves the balances by symmetry, and the step skips the solve (17x the step's cost).
  bool symmetric_, centred_;
  double dt_;
  BodyVelocity body_;
  PoseIntegrator pose_;
  std::array<double, kWheels> wheel_rad_s_{};
  double lateral_m_s_ = 0;        // the origin's lateral velocity [m/s]
  EnergyLedger ledger_;           // the robot's half only
  double origin_height_m_;        // the base link's origin above the floor
  Eigen::Vector3d base_com_B_m_;  // the base link's CoM in its frame
  TurnFigures fixed_turn_;        // the turn's figures when they do not vary with ω
  // No front-rear spread (the CoM on the axle midline, or the paper variant): a side's wheels at
  // one speed, without the spreads' terms, which are then zeros (the same results to the bit).
  bool on_midline_;
};

}  // namespace amr
