// The analytic model as a plant: the lumped body of eqs (14)-(15) under the side torques (each
// side's two wheel torques summed), the kinematics (1)-(3) for the pose (with the origin's
// lateral velocity −icr_x·ω of a robot that pivots off its origin), and wheels that roll
// without slip: each wheel's speed follows from v, ω by (4)-(5) with the variant's track, so a
// side's two wheels turn at one speed, but for a motor a wheel on unequal loads, where they
// turn apart by the lumped spread (TurnFigures). The robot's half of the ledger is the model's own
// terms at each step's mid speeds. The body is rigid on rigid wheels: parallel to the floor, its
// base link's origin at the height that puts the axles at wheel radius.
#pragma once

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
  AnalyticCoeffs c_;
  ForwardStepper stepper_;
  double dt_;
  BodyVelocity body_;
  PoseIntegrator pose_;
  std::array<double, kWheels> wheel_rad_s_{};
  double lateral_m_s_ = 0;        // the origin's lateral velocity [m/s], −icr_x·ω
  EnergyLedger ledger_;           // the robot's half only
  double origin_height_m_;        // the base link's origin above the floor
  Eigen::Vector3d base_com_B_m_;  // the base link's CoM in its frame
  TurnFigures fixed_turn_;        // the turn's figures when they do not vary with ω
  // The pivot at the origin and no front-rear spread (the CoM on the axle midline, or the paper
  // variant): the step of eqs (1)-(5) without the lateral velocity's and the spreads' terms, which
  // are then zeros (the same results to the bit, 23 % fewer instructions a step).
  bool on_midline_;
};

}  // namespace amr
