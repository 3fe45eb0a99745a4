#include "mujoco_plant.h"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "model/drive_topology.h"
#include "model/floor_contact.h"

namespace amr {
namespace {

const char* kWheelBody[kWheels] = {"wheel_fl", "wheel_rl", "wheel_fr", "wheel_rr"};

std::string vec(const Eigen::Vector3d& v) {
  char b[96];
  std::snprintf(b, sizeof b, "%.17g %.17g %.17g", v.x(), v.y(), v.z());
  return b;
}

// [rad/s] Below this wheel speed the rolling-resistance torque fades linearly to zero (Bullet's
// rolling friction is a constraint that holds a wheel at rest; a torque must not chatter there):
// 1 mm/s at the default robot's rim.
constexpr double kRollingFade_rad_s = 0.02;

class MujocoPlant final : public Plant {
 public:
  explicit MujocoPlant(const RunConfig& cfg) : dt_(cfg.dt_s) {
    const FloorContact pair = floorContact(cfg.robot.wheel_contact, cfg.floor);
    rolling_m_ = pair.rolling_friction_m;
    c_bearing_Nm_s_ =
        0.25 * cfg.viscous_N_s_per_m * cfg.robot.wheel_radius_m * cfg.robot.wheel_radius_m;
    char path[] = "/tmp/amrtwin_mujoco_XXXXXX.xml";
    const int fd = mkstemps(path, 4);
    if (fd < 0) throw std::runtime_error("cannot write the MJCF file");
    const std::string xml = mujocoModelXml(cfg);
    if (write(fd, xml.data(), xml.size()) != static_cast<ssize_t>(xml.size()))
      throw std::runtime_error("cannot write the MJCF file");
    close(fd);
    char error[1000] = "";
    m_ = mj_loadXML(path, nullptr, error, sizeof error);
    unlink(path);
    if (!m_) throw std::runtime_error(std::string("MuJoCo refused the model: ") + error);
    d_ = mj_makeData(m_);
    base_ = mj_name2id(m_, mjOBJ_BODY, "base");
    for (int k = 0; k < kWheels; ++k) {
      wheel_body_[k] = mj_name2id(m_, mjOBJ_BODY, kWheelBody[k]);
      dof_[k] = m_->jnt_dofadr[m_->body_jntadr[wheel_body_[k]]];
    }
    mj_forward(m_, d_);
  }
  ~MujocoPlant() override {
    mj_deleteData(d_);
    mj_deleteModel(m_);
  }

  double wheelSpeed(int k) const override { return d_->qvel[dof_[k]]; }

  void step(const std::array<double, kWheels>& motor_torque_Nm) override {
    std::array<double, kWheels> N{};  // [N] each wheel's normal force, this step's contacts
    for (int c = 0; c < d_->ncon; ++c) {
      const mjContact& con = d_->contact[c];
      for (int k = 0; k < kWheels; ++k)
        if (m_->geom_bodyid[con.geom1] == wheel_body_[k] ||
            m_->geom_bodyid[con.geom2] == wheel_body_[k]) {
          mjtNum f[6];
          mj_contactForce(m_, d_, c, f);
          N[k] += f[0];
        }
    }
    for (int k = 0; k < kWheels; ++k) {
      const double w = wheelSpeed(k);
      const double roll = rolling_m_ * N[k] * std::max(-1.0, std::min(1.0, w / kRollingFade_rad_s));
      d_->qfrc_applied[dof_[k]] = motor_torque_Nm[k] - c_bearing_Nm_s_ * w - roll;
    }
    mj_step(m_, d_);
  }

  Pose2 pose() const override {
    const mjtNum* p = d_->xpos + 3 * base_;
    const mjtNum* R = d_->xmat + 9 * base_;
    return {p[0], p[1], std::atan2(R[3], R[0])};
  }
  Twist twist() const override {
    // The free joint's qvel: the linear velocity in the world's axes, then the angular velocity
    // in the body's.
    const int a = m_->jnt_dofadr[m_->body_jntadr[base_]];
    const double th = pose().theta_rad, c = std::cos(th), s = std::sin(th);
    const mjtNum* v = d_->qvel + a;
    return {c * v[0] + s * v[1], -s * v[0] + c * v[1], v[5]};
  }
  BodyState body() const override {
    BodyState b;
    const mjtNum* com = d_->xipos + 3 * base_;
    const mjtNum* R = d_->xmat + 9 * base_;
    const int a = m_->jnt_dofadr[m_->body_jntadr[base_]];
    b.com_m = {com[0], com[1], com[2]};
    b.v_m_s = {d_->qvel[a], d_->qvel[a + 1], d_->qvel[a + 2]};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) b.R_FB(i, j) = R[3 * i + j];
    return b;
  }
  void beginAccounting() override { E_kin0_ = kinetic(); }
  // Only the kinetic energy: MuJoCo gives no per-contact friction work here, so the ledger's
  // residual holds the sliding and rolling work (the benchmark prints it as not measured).
  void report(BackendResult& r) const override {
    r.ledger.kinetic_energy_change_J = kinetic() - E_kin0_;
  }

 private:
  double kinetic() const {
    mj_energyVel(m_, d_);
    return d_->energy[1];
  }
  double dt_, rolling_m_ = 0, c_bearing_Nm_s_ = 0;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  int base_ = 0;
  std::array<int, kWheels> wheel_body_{}, dof_{};
  double E_kin0_ = 0;
};

}  // namespace

std::string mujocoModelXml(const RunConfig& cfg) {
  const RobotModel& rm = cfg.robot;
  const RobotDescription& d = rm.description;
  const LinkDesc* root = d.link(d.root_link);
  if (!root) throw std::runtime_error("no root link");
  const FloorContact pair = floorContact(rm.wheel_contact, cfg.floor);
  // The inertia in the link's axes (MJCF takes one orientation for it: fullinertia alone).
  const Eigen::Matrix3d R = root->inertial_origin.q.toRotationMatrix();
  const Eigen::Matrix3d I = R * root->inertia_kgm2 * R.transpose();
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"" << d.name << "\">\n"
    << "  <option timestep=\"" << cfg.dt_s << "\" cone=\"elliptic\" gravity=\"0 0 "
    << -cfg.world.gravity_m_s2 << "\"/>\n"
    << "  <default><geom condim=\"3\"/></default>\n"
    << "  <worldbody>\n"
    << "    <geom name=\"floor\" type=\"plane\" size=\"100 100 0.1\" friction=\"0 0 0\"/>\n"
    << "    <body name=\"base\" pos=\"" << cfg.start.x_m << " " << cfg.start.y_m << " "
    << rm.wheel_radius_m - rm.wheels[0].p_B_m.z() << "\" euler=\"0 0 " << cfg.start.theta_rad
    << "\">\n"
    << "      <freejoint/>\n"
    << "      <inertial pos=\"" << vec(root->inertial_origin.p) << "\" mass=\"" << root->mass_kg
    << "\" fullinertia=\"" << I(0, 0) << " " << I(1, 1) << " " << I(2, 2) << " " << I(0, 1) << " "
    << I(0, 2) << " " << I(1, 2) << "\"/>\n";
  for (int k = 0; k < kWheels; ++k) {
    const WheelInfo& w = rm.wheels[k];
    // The wheel as a body: its spin inertia about y, a small isotropic rest about x and z (a
    // sphere's inertia 2/5·m·r² would be the same order; Bullet's wheel links have the URDF's).
    const double Iw = w.spin_inertia_kgm2, Ixz = 0.5 * Iw;
    // The motor's rotor reflected to the wheel, its share of it, as the joint's armature (the
    // Bullet world adds it to the wheel link's inertia about the axle).
    const double rotor = cfg.motor.rotor_inertia_kgm2 / wheelsPerMotor(cfg.drive);
    x << "      <body name=\"" << kWheelBody[k] << "\" pos=\"" << vec(w.p_B_m) << "\">\n"
      << "        <joint type=\"hinge\" axis=\"0 1 0\" armature=\"" << rotor << "\"/>\n"
      << "        <inertial pos=\"0 0 0\" mass=\"" << w.mass_kg << "\" diaginertia=\"" << Ixz << " "
      << Iw << " " << Ixz << "\"/>\n"
      << "        <geom type=\"sphere\" size=\"" << w.radius_m << "\" friction=\"" << pair.friction
      << " 0 0\"/>\n"
      << "      </body>\n";
  }
  x << "    </body>\n  </worldbody>\n</mujoco>\n";
  return x.str();
}

std::unique_ptr<Plant> makeMujocoPlant(const RunConfig& cfg) {
  return std::make_unique<MujocoPlant>(cfg);
}

}  // namespace amr
