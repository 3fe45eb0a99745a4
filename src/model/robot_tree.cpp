#include "model/robot_tree.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "common/input_error.h"
#include "model/plausibility.h"

namespace amr {
namespace {

Pose compose(const Pose& a, const Pose& b) {
  Pose c;
  c.p = a.p + a.q * b.p;
  c.q = a.q * b.q;
  return c;
}

Pose inverse(const Pose& a) {
  Pose c;
  c.q = a.q.conjugate();
  c.p = -(c.q * a.p);
  return c;
}

bool movable(JointType t) { return t == JointType::Continuous || t == JointType::Revolute; }

// A collision shape a wheel rolls on about `axis` through the origin, the shape at pose X
// (both in one frame): a sphere, or a cylinder whose own z is the axis, centred on the axis.
// Its radius [m], or 0.
double roundRadius(const Shape& s, const Pose& X, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d a = axis.normalized();
  const Pose S = compose(X, s.origin);
  if ((S.p - S.p.dot(a) * a).norm() > 1e-6) return 0;  // off the axle: not a wheel's tread
  if (s.type == ShapeType::Sphere) return s.radius_m;
  if (s.type == ShapeType::Cylinder && std::abs((S.q * Eigen::Vector3d::UnitZ()).dot(a)) > 1 - 1e-6)
    return s.radius_m;
  return 0;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

struct Tree {
  const RobotDescription& d;
  std::map<std::string, std::vector<const JointDesc*>> below;  // parent link -> its joints

  explicit Tree(const RobotDescription& desc) : d(desc) {
    for (const auto& j : d.joints) below[j.parent].push_back(&j);
  }

  // The links reached from `link` through joints `follow` accepts, each with its pose in the
  // frame of `link` (itself first, at the identity), depth first in file order.
  template <class Follow>
  std::vector<std::pair<const LinkDesc*, Pose>> rigid(const std::string& link,
                                                      Follow follow) const {
    std::vector<std::pair<const LinkDesc*, Pose>> out{{d.link(link), Pose{}}};
    for (size_t i = 0; i < out.size(); ++i) {
      const auto it = below.find(out[i].first->name);
      if (it == below.end()) continue;
      for (const JointDesc* j : it->second)
        if (follow(*j)) out.push_back({d.link(j->child), compose(out[i].second, j->origin)});
    }
    return out;
  }
};

// A movable joint is a wheel when a link fixed to its child has a round collision about its axis.
bool looksLikeWheel(const Tree& t, const JointDesc& j) {
  if (!movable(j.type)) return false;
  for (const auto& [l, X] :
       t.rigid(j.child, [](const JointDesc& c) { return c.type == JointType::Fixed; }))
    for (const Shape& s : l->collisions)
      if (roundRadius(s, X, j.axis) > 0) return true;
  return false;
}

// The rigid group `parts` (poses in the group frame) as one link named `name`: shapes carried
// over, mass summed, CoM the mass-weighted mean, inertia about it by the parallel-axis theorem
// (each link's tensor rotated into the group axes). One massive link keeps its own tensor and
// inertial frame unchanged.
LinkDesc merged(const std::string& name,
                const std::vector<std::pair<const LinkDesc*, Pose>>& parts) {
  LinkDesc out;
  out.name = name;
  std::vector<const std::pair<const LinkDesc*, Pose>*> massive;
  for (const auto& part : parts) {
    const auto& [l, X] = part;
    for (Shape s : l->visuals) {
      s.origin = compose(X, s.origin);
      out.visuals.push_back(s);
    }
    for (Shape s : l->collisions) {
      s.origin = compose(X, s.origin);
      out.collisions.push_back(s);
    }
    if (out.contact.from.empty() && !l->contact.from.empty()) {
      out.contact = l->contact;
      out.has_contact = l->has_contact;
    }
    if (l->mass_kg > 0) massive.push_back(&part);
  }
  if (massive.size() == 1) {
    const auto& [l, X] = *massive[0];
    out.mass_kg = l->mass_kg;
    out.inertial_origin = compose(X, l->inertial_origin);
    out.inertia_kgm2 = l->inertia_kgm2;
    return out;
  }
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  for (const auto* part : massive) {
    const auto& [l, X] = *part;
    out.mass_kg += l->mass_kg;
    first_moment += l->mass_kg * compose(X, l->inertial_origin).p;
  }
  if (!(out.mass_kg > 0)) return out;
  const Eigen::Vector3d com = first_moment / out.mass_kg;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (const auto* part : massive) {
    const auto& [l, X] = *part;
    const Pose C = compose(X, l->inertial_origin);
    const Eigen::Matrix3d R = C.q.toRotationMatrix();
    const Eigen::Vector3d r = C.p - com;
    I += R * l->inertia_kgm2 * R.transpose() +
         l->mass_kg * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  out.inertial_origin.p = com;
  out.inertia_kgm2 = I;
  return out;
}

// The defaults a wheel's contact takes for what its file does not give.
std::vector<std::string> contactAssumptions(const ContactParams& c) {
  const ContactParams d;
  std::vector<std::string> out;
  if (!c.has_lateral)
    out.push_back((c.from.empty() ? "wheels: no <contact> or gazebo <mu1>/<mu2>"
                                  : "wheels' " + c.from + ": no lateral friction") +
                  ": lateral friction " + showNumber(d.lateral_friction) +
                  " assumed (times the floor's)");
  if (!c.has_rolling)
    out.push_back(
        "wheel rolling friction not given: 0 m assumed (only the floor's "
        "rolling_friction_m resists rolling)");
  if (!c.has_spinning) out.push_back("wheel spinning friction not given: 0 m assumed");
  if (!(c.stiffness_N_per_m > 0) || !(c.damping_N_s_per_m > 0))
    out.push_back(
        "wheel contact stiffness and damping not both given in <contact>: the "
        "scenario's physics.contact_stiffness_N_per_m and contact_damping_N_s_per_m");
  return out;
}

}  // namespace

RobotDescription canonicalRobot(const RobotDescription& raw,
                                const std::vector<std::string>& wheel_joints) {
  const std::string& src = raw.source;
  const Tree tree(raw);

  // The wheels: named, or found by their round collision.
  std::vector<const JointDesc*> wheels;
  if (!wheel_joints.empty()) {
    for (const auto& name : wheel_joints) {
      const auto j = std::find_if(raw.joints.begin(), raw.joints.end(),
                                  [&](const JointDesc& jd) { return jd.name == name; });
      if (j == raw.joints.end())
        throw InputError({src, 0, "robot.wheel_joints"}, "joint names of the URDF",
                         "'" + name + "'");
      if (!movable(j->type))
        throw InputError({src, 0, "joint '" + name + "'"},
                         "a continuous or revolute joint (robot.wheel_joints names it)");
      wheels.push_back(&*j);
    }
  } else {
    for (const auto& j : raw.joints)
      if (looksLikeWheel(tree, j)) wheels.push_back(&j);
  }
  std::set<std::string> wheel_names;
  for (const JointDesc* j : wheels) wheel_names.insert(j->name);
  if (wheels.size() != 4 || wheel_names.size() != 4) {
    std::vector<std::string> names;
    for (const JointDesc* j : wheels) names.push_back(j->name);
    throw InputError(
        {src, 0, "joint type=\"continuous\""},
        "4 wheel joints: continuous or revolute joints whose child (with the links fixed to it) "
        "has a sphere or cylinder collision about the joint axis, or robot.wheel_joints naming "
        "four joints",
        std::to_string(wheels.size()) + (names.empty() ? "" : " (" + joined(names) + ")"));
  }
  const auto notWheel = [&](const JointDesc& j) { return !wheel_names.count(j.name); };

  RobotDescription out;
  out.name = raw.name;
  out.source = raw.source;
  out.root_link = raw.root_link;
  out.notes = raw.notes;
  out.assumptions = raw.assumptions;
  out.warnings = raw.warnings;
  out.transmissions = raw.transmissions;

  // Joints held fixed: movable ones that are not wheels, and prismatic/floating/planar ones.
  for (const auto& j : raw.joints)
    if (notWheel(j) && j.type != JointType::Fixed)
      out.notes.push_back("joint '" + j.name + "' (" +
                          (movable(j.type) ? "revolute or continuous, no round collision"
                                           : "prismatic, planar or floating") +
                          ") is held fixed: its links move with the body");

  // The body: the root and everything rigid to it, in the root frame.
  const auto body = tree.rigid(raw.root_link, notWheel);
  std::map<std::string, Pose> body_pose;  // link -> its pose in the root frame
  for (const auto& [l, X] : body) body_pose[l->name] = X;
  if (body.size() > 1) {
    std::vector<std::string> names;
    for (size_t i = 1; i < body.size(); ++i) names.push_back(body[i].first->name);
    out.notes.push_back("merged into the body '" + raw.root_link +
                        "' (fixed or held joints): " + joined(names));
  }
  LinkDesc body_link = merged(raw.root_link, body);
  if (!(body_link.mass_kg > 0))
    throw InputError({src, 0, "link '" + raw.root_link + "'.inertial"},
                     "a body with positive mass (the root link and the links fixed to it)");

  // The wheels' frames: the body's axes at each wheel joint, axle along +y.
  std::vector<LinkDesc> wheel_links;
  std::vector<JointDesc> wheel_descs;
  std::vector<std::string> cylinder_wheels;
  for (const JointDesc* j : wheels) {
    const auto parent = body_pose.find(j->parent);
    if (parent == body_pose.end())
      throw InputError({src, 0, "joint '" + j->name + "'"},
                       "a wheel joint whose parent is the body or fixed to it (not another wheel)");
    const Pose X_BJ = compose(parent->second, j->origin);
    const Eigen::Vector3d axis_B = X_BJ.q * j->axis.normalized();
    if (std::abs(std::abs(axis_B.y()) - 1.0) > 1e-6)
      throw InputError({src, 0, "joint '" + j->name + "'.axis"},
                       "a wheel axle along +y or -y of the base (left-right)");
    // The wheel frame's origin: the centre of its (first) round collision, on the axle line, so
    // that track and wheelbase are the contact points' (a hub may offset the tyre along the axle).
    auto parts = tree.rigid(j->child, notWheel);
    Pose X_BW;
    X_BW.p = X_BJ.p;
    bool found = false;
    for (const auto& [l, X] : parts)
      for (const Shape& sh : l->collisions)
        if (!found && roundRadius(sh, X, j->axis) > 0) {
          const Eigen::Vector3d a = j->axis.normalized();
          X_BW.p = X_BJ.p + X_BJ.q * (compose(X, sh.origin).p.dot(a) * a);
          found = true;
        }
    if (!found)
      throw InputError({src, 0, "link '" + j->child + "'.collision"},
                       "a sphere, or a cylinder about the joint axis, on the wheel (it gives the "
                       "wheel's radius)");
    const Pose X_WC = compose(inverse(X_BW), X_BJ);  // the wheel joint's child in the wheel frame
    for (auto& [l, X] : parts) X = compose(X_WC, X);
    for (size_t i = 1; i < parts.size(); ++i)
      for (const JointDesc* inner : wheels)
        if (inner->parent == parts[i].first->name)
          throw InputError({src, 0, "joint '" + inner->name + "'"},
                           "a wheel joint whose parent is the body (not another wheel)");
    LinkDesc w = merged(j->child, parts);
    if (parts.size() > 1) {
      std::vector<std::string> names;
      for (size_t i = 1; i < parts.size(); ++i) names.push_back(parts[i].first->name);
      out.notes.push_back("merged into the wheel '" + j->child + "': " + joined(names));
    }
    if (j->type == JointType::Revolute)
      out.notes.push_back("wheel joint '" + j->name + "' is revolute: turned as continuous");
    for (Shape& s : w.collisions)
      if (s.type == ShapeType::Cylinder && roundRadius(s, Pose{}, Eigen::Vector3d::UnitY()) > 0) {
        s.type = ShapeType::Sphere;
        cylinder_wheels.push_back(j->child + " (" + showNumber(s.radius_m) + " m)");
      }
    // The inertia in the wheel's axes (y the axle): its spin moment exact; products of inertia
    // with the axle (a wheel off its own axis) are dropped, with a note.
    const Eigen::Matrix3d R = w.inertial_origin.q.toRotationMatrix();
    const Eigen::Matrix3d I_W = R * w.inertia_kgm2 * R.transpose();
    const double off = std::max({std::abs(I_W(0, 1)), std::abs(I_W(0, 2)), std::abs(I_W(1, 2))});
    if (off > 1e-6 * I_W.trace())
      out.notes.push_back("wheel '" + j->child + "': products of inertia up to " + showNumber(off) +
                          " kg*m^2 in the wheel's axes dropped (its spin " +
                          "moment about the axle, " + showNumber(I_W(1, 1)) + " kg*m^2, kept)");
    w.inertial_origin.q = Eigen::Quaterniond::Identity();
    w.inertia_kgm2 = I_W.diagonal().asDiagonal();
    JointDesc jd;
    jd.name = j->name;
    jd.type = JointType::Continuous;
    jd.parent = raw.root_link;
    jd.child = j->child;
    jd.origin = X_BW;
    jd.axis = Eigen::Vector3d::UnitY();
    wheel_links.push_back(w);
    wheel_descs.push_back(jd);
  }

  if (!cylinder_wheels.empty())
    out.notes.push_back("wheels " + joined(cylinder_wheels) +
                        ": cylinder collisions replaced by spheres of their radius (Bullet 3.24's "
                        "cylinder contacts migrate and chatter: docs/physics.md)");

  // The body frame at the wheels' centre in x and y (the analytic models' reference point).
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& jd : wheel_descs) centre += 0.25 * jd.origin.p;
  centre.z() = 0;
  if (centre.norm() > 1e-9) {
    out.notes.push_back("body frame moved " + showNumber(centre.x()) + " m in x, " +
                        showNumber(centre.y()) + " m in y from '" + raw.root_link +
                        "' to the wheels' centre (poses are reported there)");
    Pose shift;
    shift.p = -centre;
    auto move = [&](Pose& p) { p = compose(shift, p); };
    for (Shape& s : body_link.visuals) move(s.origin);
    for (Shape& s : body_link.collisions) move(s.origin);
    move(body_link.inertial_origin);
    for (auto& jd : wheel_descs) move(jd.origin);
  }

  double size = 0;  // [m] the farthest wheel centre from the body origin
  for (const auto& jd : wheel_descs) size = std::max(size, jd.origin.p.norm());
  for (const LinkDesc& l : raw.links)
    for (const std::string& w : linkWarnings(l, size)) out.warnings.push_back(w);
  out.links.push_back(body_link);
  for (const auto& w : wheel_links) out.links.push_back(w);
  out.joints = wheel_descs;
  for (const auto& w : wheel_links)
    for (const std::string& a : contactAssumptions(w.contact))
      if (std::find(out.assumptions.begin(), out.assumptions.end(), a) == out.assumptions.end())
        out.assumptions.push_back(a);
  return out;
}

}  // namespace amr
