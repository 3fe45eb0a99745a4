#include "physics/physics_backend.h"

#include <cmath>

#include "physics/bullet_robot.h"

namespace amr {
namespace {

Eigen::Vector3d eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Matrix3d eigen(const btMatrix3x3& R) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R[i][j];
  return m;
}

class BulletPlant final : public Plant {
 public:
  explicit BulletPlant(const RunConfig& cfg)
      : robot_(cfg.robot, cfg.floor, cfg.physics, cfg.world.gravity_m_s2, cfg.dt_s, cfg.start,
               cfg.motor.rotor_inertia_kgm2, cfg.drive),
        dt_(cfg.dt_s),
        // Viscous drag μv as bearing drag at each wheel, c·(R·ω) per unit rim speed with
        // c = μv/4: μv·v on a straight line and μv·b_eff²·ω in a turn, the extended variant's
        // terms.
        c_bearing_Nm_s_(0.25 * cfg.viscous_N_s_per_m * cfg.robot.wheel_radius_m *
                        cfg.robot.wheel_radius_m) {}

  double wheelSpeed(int k) const override { return robot_.wheelSpeed(k); }
  Pose2 pose() const override { return robot_.pose(); }
  Twist twist() const override {
    return {robot_.forwardSpeed(), robot_.lateralSpeed(), robot_.yawRate()};
  }
  BodyState body() const override {
    const RigidState b = robot_.base();
    const btMatrix3x3 R_FW = robot_.floorAxes().transpose();
    return {eigen(R_FW * b.com_W), eigen(R_FW * b.v_W), eigen(R_FW * b.R_WB)};
  }

  void step(const std::array<double, kWheels>& motor_torque_Nm) override {
    std::array<double, kWheels> joint_torque;
    for (int k = 0; k < kWheels; ++k) {
      const double w = robot_.wheelSpeed(k);
      joint_torque[k] = motor_torque_Nm[k] - c_bearing_Nm_s_ * w;
      if (accounting_) L_.viscous_J += c_bearing_Nm_s_ * w * w * dt_;
    }
    robot_.step(joint_torque);
    if (!accounting_) return;
    ++steps_;
    // Contact work from the solver's impulses and the post-step velocities it solved for.
    for (const WheelContactRecord& c : robot_.contacts()) {
      const btVector3 v = robot_.wheelPointVelocity(c.wheel, c.lever_arm);
      const double slip_long = v.dot(c.dir_rolling), slip_lat = v.dot(c.dir_axle);
      L_.sliding_friction_J -= c.rolling_impulse_N_s * slip_long + c.lateral_impulse_N_s * slip_lat;
      L_.rolling_resistance_J -=
          c.rolling_friction_impulse_Nm_s * robot_.wheelAngularVelocity(c.wheel).dot(c.dir_axle);
      L_.contact_normal_J -= c.normal_impulse_N_s * v.dot(c.normal_on_wheel);
      sum_N_[c.wheel] += c.normal_impulse_N_s / dt_;
      sum_slip_long2_[c.wheel] += slip_long * slip_long;
      sum_slip_lat2_[c.wheel] += slip_lat * slip_lat;
    }
  }

  void beginAccounting() override {
    accounting_ = true;
    E_kin0_ = robot_.kineticEnergy();
    E_pot0_ = robot_.potentialEnergy();
  }

  void report(BackendResult& r) const override {
    EnergyLedger& L = r.ledger;
    L.kinetic_energy_change_J = robot_.kineticEnergy() - E_kin0_;
    L.potential_energy_change_J = robot_.potentialEnergy() - E_pot0_;
    L.rolling_resistance_J = L_.rolling_resistance_J;
    L.sliding_friction_J = L_.sliding_friction_J;
    L.viscous_J = L_.viscous_J;
    L.contact_normal_J = L_.contact_normal_J;
    r.has_contact_stats = true;
    const double steps = static_cast<double>(std::max(steps_, 1L));
    for (int k = 0; k < kWheels; ++k)
      r.wheel_contact[k] = {sum_N_[k] / steps, std::sqrt(sum_slip_long2_[k] / steps),
                            std::sqrt(sum_slip_lat2_[k] / steps)};
  }

 private:
  BulletRobot robot_;
  double dt_, c_bearing_Nm_s_;
  bool accounting_ = false;
  double E_kin0_ = 0, E_pot0_ = 0;
  EnergyLedger L_;  // rolling, sliding, viscous and soft-contact work
  long steps_ = 0;
  std::array<double, kWheels> sum_N_{}, sum_slip_long2_{}, sum_slip_lat2_{};
};

}  // namespace

std::unique_ptr<Plant> makeBulletPlant(const RunConfig& cfg) {
  return std::make_unique<BulletPlant>(cfg);
}

BackendResult runPhysics(const RunConfig& cfg, const StepObserver& observe) {
  const std::unique_ptr<Plant> plant = makeBulletPlant(cfg);
  LoopSetup setup;
  setup.backend = {BackendId::Engine::Physics, cfg.feedforward, cfg.pose_tracking};
  setup.feedforward = lumpedAnalytic(cfg, cfg.feedforward);
  setup.slip_targets = cfg.feedforward == Variant::Extended;
  setup.contact = true;
  setup.settle_s = cfg.physics.settle_s;
  return runClosedLoop(cfg, *plant, setup, observe);
}

}  // namespace amr
