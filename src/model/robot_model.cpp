#include "model/robot_model.h"

#include <algorithm>
#include <cmath>

#include "common/input_error.h"
#include "model/plausibility.h"

namespace amr {

// How far the wheel centres may lie off a rectangle: CAD rounding. 1 mm of the default robot's
// 0.28 m track is a 0.4 % track error; a wheel 0.16 m off made physics end 0.27 m from the goal
// while the lumped model reported 0.
constexpr double kWheelLayoutTolerance_m = 1e-3;

const LinkDesc* RobotDescription::link(const std::string& n) const {
  for (const auto& l : links)
    if (l.name == n) return &l;
  return nullptr;
}

Pose RobotDescription::linkPoseInRoot(const std::string& n) const {
  Pose X;  // accumulates root <- n
  std::string cur = n;
  while (cur != root_link) {
    auto j = std::find_if(joints.begin(), joints.end(),
                          [&](const JointDesc& jd) { return jd.child == cur; });
    if (j == joints.end()) break;
    Pose up;
    up.q = j->origin.q * X.q;
    up.p = j->origin.p + j->origin.q * X.p;
    X = up;
    cur = j->parent;
  }
  return X;
}

namespace {

double wheelRadius(const LinkDesc& l, const std::string& src) {
  for (const auto& c : l.collisions) {
    if (c.type == ShapeType::Cylinder || c.type == ShapeType::Sphere) return c.radius_m;
  }
  throw InputError({src, 0, "link '" + l.name + "'.collision"},
                   "a cylinder or sphere collision shape giving the wheel radius");
}

}  // namespace

RobotModel buildRobotModel(const RobotDescription& d) {
  RobotModel m;
  m.description = d;
  const std::string& src = d.source;

  // Mass, CoM and yaw inertia of every link, expressed in the root frame.
  double mass = 0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  for (const auto& l : d.links) {
    const Pose X = d.linkPoseInRoot(l.name);
    mass += l.mass_kg;
    first_moment += l.mass_kg * (X.p + X.q * l.inertial_origin.p);
  }
  if (!(mass > 0)) throw InputError({src, 0, "inertial.mass"}, "a robot with positive total mass");
  m.mass_kg = mass;
  m.com_B_m = first_moment / mass;
  double Iz = 0;
  for (const auto& l : d.links) {
    const Pose X = d.linkPoseInRoot(l.name);
    const Eigen::Matrix3d R = (X.q * l.inertial_origin.q).toRotationMatrix();
    const Eigen::Matrix3d I_root = R * l.inertia_kgm2 * R.transpose();
    const Eigen::Vector3d r = X.p + X.q * l.inertial_origin.p - m.com_B_m;
    // Parallel-axis theorem about the vertical axis through the robot's CoM.
    Iz += I_root(2, 2) + l.mass_kg * (r.x() * r.x() + r.y() * r.y());
  }
  m.Iz_kgm2 = Iz;

  // The four wheels: continuous joints whose parent is the root and whose axle is the base y axis.
  std::vector<const JointDesc*> wheel_joints;
  for (const auto& j : d.joints)
    if (j.type == JointType::Continuous && j.parent == d.root_link) wheel_joints.push_back(&j);
  if (wheel_joints.size() != kWheels)
    throw InputError({src, 0, "joint type=\"continuous\""},
                     "exactly 4 continuous wheel joints on the root link '" + d.root_link + "'",
                     std::to_string(wheel_joints.size()));
  for (const JointDesc* j : wheel_joints) {
    const Eigen::Vector3d axis_B = j->origin.q * j->axis;
    if (std::abs(axis_B.y() - 1.0) > 1e-9)
      throw InputError({src, 0, "joint '" + j->name + "'.axis"},
                       "a wheel axle along +y of the base (0 1 0), so +speed drives forward");
    const LinkDesc* l = d.link(j->child);
    WheelInfo w;
    w.joint = j->name;
    w.link = l->name;
    w.p_B_m = j->origin.p;
    w.radius_m = wheelRadius(*l, src);
    const Eigen::Matrix3d R = l->inertial_origin.q.toRotationMatrix();
    const Eigen::Vector3d axis_L = j->axis;
    w.spin_inertia_kgm2 = axis_L.dot(R * l->inertia_kgm2 * R.transpose() * axis_L);
    w.mass_kg = l->mass_kg;
    const bool front = w.p_B_m.x() > 0, left = w.p_B_m.y() > 0;
    const int slot = left ? (front ? kFrontLeft : kRearLeft) : (front ? kFrontRight : kRearRight);
    if (!m.wheels[slot].joint.empty())
      throw InputError({src, 0, "joint '" + j->name + "'.origin"},
                       "one wheel in each corner (front/rear x, left/right y)");
    m.wheels[slot] = w;
  }

  const auto& W = m.wheels;
  m.wheel_radius_m = W[0].radius_m;
  m.wheel_spin_inertia_kgm2 = W[0].spin_inertia_kgm2;
  m.wheel_contact = d.link(W[0].link)->contact;
  for (const auto& w : W) {
    if (std::abs(w.radius_m - m.wheel_radius_m) > 1e-9)
      throw InputError({src, 0, "link '" + w.link + "'.collision"}, "four wheels of equal radius");
    const auto& c = d.link(w.link)->contact;
    if (c.lateral_friction != m.wheel_contact.lateral_friction ||
        c.rolling_friction_m != m.wheel_contact.rolling_friction_m ||
        c.longitudinal_friction_ratio != m.wheel_contact.longitudinal_friction_ratio)
      throw InputError({src, 0, "link '" + w.link + "'.contact"},
                       "the same <contact> friction on all four wheels");
  }
  m.track_m = 0.5 * ((W[kFrontLeft].p_B_m.y() - W[kFrontRight].p_B_m.y()) +
                     (W[kRearLeft].p_B_m.y() - W[kRearRight].p_B_m.y()));
  m.wheelbase_m = 0.5 * ((W[kFrontLeft].p_B_m.x() - W[kRearLeft].p_B_m.x()) +
                         (W[kFrontRight].p_B_m.x() - W[kRearRight].p_B_m.x()));
  // The models take one track and one wheelbase: the wheels at the corners of a rectangle.
  const double spread = std::max({std::abs(W[kFrontLeft].p_B_m.y() - W[kRearLeft].p_B_m.y()),
                                  std::abs(W[kFrontRight].p_B_m.y() - W[kRearRight].p_B_m.y()),
                                  std::abs(W[kFrontLeft].p_B_m.x() - W[kFrontRight].p_B_m.x()),
                                  std::abs(W[kRearLeft].p_B_m.x() - W[kRearRight].p_B_m.x())});
  if (spread > kWheelLayoutTolerance_m)
    throw InputError({src, 0, "joint '" + W[kFrontLeft].joint + "'.origin"},
                     "four wheels at the corners of a rectangle, within " +
                         showNumber(kWheelLayoutTolerance_m) + " m (one track, one wheelbase)",
                     "corners " + showNumber(spread) + " m off");
  // All four wheels on the floor: the centre of mass over the wheel footprint, the rectangle of
  // the wheel centres about their midpoint (a base frame need not sit there: at the rear axle,
  // say).
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();
  for (const WheelInfo& w : W) mid += w.p_B_m / kWheels;
  const Eigen::Vector3d c = m.com_B_m - mid;
  if (std::abs(c.x()) > m.halfWheelbase() || std::abs(c.y()) > m.halfTrack())
    throw InputError({src, 0, ""},
                     "the centre of mass inside the wheel footprint (+-" +
                         showNumber(m.halfWheelbase()) + ", +-" + showNumber(m.halfTrack()) +
                         " m about the wheel centres' midpoint): outside it the robot tips over",
                     "(" + showNumber(c.x()) + ", " + showNumber(c.y()) + ") m");
  m.warnings = robotWarnings(m);
  return m;
}

}  // namespace amr
