// A robot as its URDF describes it, in plain structs the rest of amrtwin reads without urdfdom.
// Frames: the base link frame B has +x forward, +y left, +z up. All values SI (m, kg, kg·m², rad).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace amr {

struct Pose {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();            // [m] origin in the parent frame
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // rotation parent <- child
};

enum class ShapeType { Box, Cylinder, Sphere, Mesh };

struct Shape {
  ShapeType type = ShapeType::Box;
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();  // full edge lengths (Box)
  double radius_m = 0;                                   // Cylinder, Sphere
  double length_m = 0;                                   // Cylinder, along its local z
  std::string mesh_file;                                 // Mesh: the file's path (resolved, exists)
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  // Mesh collisions only: the mesh's vertices, scaled, in the shape frame [m]; the physics
  // backend takes their convex hull (a body mesh is never concave in contact).
  std::vector<Eigen::Vector3d> hull_points_m;
  Pose origin;                               // in the link frame
  Eigen::Vector4d rgba{0.6, 0.6, 0.6, 1.0};  // visuals only
};

// The URDF <contact> convention (pybullet's). Each pairs with the floor's (model/floor_contact.h).
struct ContactParams {
  double lateral_friction = 0.5;     // [-] Coulomb coefficient
  double rolling_friction_m = 0.0;   // [m] rolling friction is a length (torque = c·N)
  double spinning_friction_m = 0.0;  // [m] likewise for spin about the contact normal
  double stiffness_N_per_m = 0.0;    // [N/m] <contact><stiffness>; 0: not given (the scenario's)
  double damping_N_s_per_m = 0.0;    // [N·s/m] <contact><damping>; 0: not given
  // Gazebo's <mu1>/<mu2> (longitudinal/lateral) when no <contact>: μ1/μ2 [-], 1 when not given.
  double longitudinal_friction_ratio = 1.0;
  // Which values the file gave (the others are the defaults above, listed as assumptions).
  bool has_lateral = false, has_rolling = false, has_spinning = false;
  std::string from;  // "<contact>", "gazebo mu1/mu2" or "" (nothing given)
};

struct LinkDesc {
  std::string name;
  double mass_kg = 0;
  Pose inertial_origin;                                    // CoM and inertia axes in the link frame
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();  // about the CoM, in inertial_origin axes
  std::vector<Shape> visuals;
  std::vector<Shape> collisions;
  ContactParams contact;
  bool has_contact = false;
};

enum class JointType { Fixed, Continuous, Revolute, Other };  // Other: prismatic, floating, planar

struct JointDesc {
  std::string name;
  JointType type = JointType::Fixed;
  std::string parent, child;
  Pose origin;                                      // child frame in the parent frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // in the child frame
};

// A URDF <transmission> (ROS's): the joints it drives and the actuators that drive them, as the
// file names them. One actuator on two joints is a chain or belt; one each, a motor a joint.
struct TransmissionDesc {
  std::string name;
  int line = 0;  // in the URDF
  std::vector<std::string> joints, actuators;
};

struct RobotDescription {
  std::string name;
  std::string source;  // the file it came from
  std::string root_link;
  std::vector<LinkDesc> links;
  std::vector<JointDesc> joints;
  std::vector<TransmissionDesc> transmissions;  // as the file gives them; not used by the runs
  // What loading changed or assumed, in words, for the terminal and the summary: `notes` what
  // was rewritten (xacro leftovers resolved, links merged, shapes replaced), `assumptions` the
  // defaults used for values the file does not give, `warnings` what looks wrong but was loaded.
  std::vector<std::string> notes, assumptions, warnings;

  const LinkDesc* link(const std::string& name) const;
  // The pose of a link frame in the root frame (composes the fixed chain of joint origins).
  Pose linkPoseInRoot(const std::string& name) const;
};

}  // namespace amr
