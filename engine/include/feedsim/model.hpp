// The robot model: an immutable description compiled from URDF (links, joints, limits, inertias,
// geometry, frames). Parsers fill it (feedsim/urdf.hpp); simulation state lives elsewhere
// (feedsim/physics.hpp). Units: SI (m, kg, rad, s). Frames: each link has its URDF frame;
// `T_a_b` is the pose of frame b expressed in frame a (see docs/conventions.md).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "feedsim/geom.hpp"

namespace feedsim {

enum class JointType { Fixed, Revolute, Continuous, Prismatic };

// "fixed", "revolute", "continuous", "prismatic".
const char* toString(JointType t);

// Mass properties of a link. A link with mass 0 is massless (a frame, or merged with its parent).
struct Inertial {
  double mass = 0.0;                                            // kg, >= 0
  Eigen::Isometry3d T_link_inertial = Eigen::Isometry3d::Identity();  // inertial frame in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();            // about the COM, inertial-frame axes (kg m^2)
};

enum class ShapeType { Box, Sphere, Cylinder, Mesh };

// One visual or collision element of a link.
struct Geometry {
  ShapeType type = ShapeType::Box;
  Eigen::Isometry3d T_link_geom = Eigen::Isometry3d::Identity();  // element frame in the link frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // Box: full extents along x, y, z (m)
  double radius = 0.0;                             // Sphere, Cylinder (m)
  double length = 0.0;                             // Cylinder: along its z axis (m)
  int mesh = -1;                                   // Mesh: index into RobotModel::meshes
  Eigen::Vector3d scale = Eigen::Vector3d::Ones(); // Mesh: per-axis scale applied to its vertices
  Eigen::Vector4d rgba{0.8, 0.8, 0.8, 1.0};        // Visual colour (linear RGBA in [0,1])
  std::string name;                                // element name attribute, may be empty
};

struct Link {
  std::string name;
  int parent_joint = -1;               // index into RobotModel::joints; -1 for the root link
  std::vector<int> child_joints;       // indices into RobotModel::joints, in URDF order
  Inertial inertial;
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;
  int line = 0;                        // line of <link> in the URDF (0 if unknown)
};

struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  int parent_link = -1;                // index into RobotModel::links
  int child_link = -1;                 // index into RobotModel::links
  Eigen::Isometry3d T_parent_joint = Eigen::Isometry3d::Identity();  // joint (= child link) frame in the parent link frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit axis in the joint frame
  bool limited = false;                // position limits apply (revolute, prismatic)
  double lower = 0.0, upper = 0.0;     // position limits (rad or m) when limited
  double velocity = 0.0;               // velocity limit (rad/s or m/s); 0 = none given
  double effort = 0.0;                 // effort limit (N m or N); 0 = none given
  int q_index = -1;                    // index in the joint vector q; -1 for fixed joints
  int line = 0;                        // line of <joint> in the URDF (0 if unknown)
};

// A mesh file loaded once and shared by the elements that reference it (unscaled vertices).
struct MeshAsset {
  std::string uri;                     // as written in the URDF
  std::string path;                    // resolved file path
  geom::TriMesh mesh;                  // all sub-meshes merged, node transforms applied (m)
};

struct RobotModel {
  std::string name;                    // <robot name>
  std::string source;                  // file it was loaded from
  std::vector<Link> links;             // in topological order: links[0] is the root, parents first
  std::vector<Joint> joints;           // joints[i] has child link i+1 (topological order)
  std::vector<MeshAsset> meshes;
  int nq = 0;                          // number of actuated (non-fixed) joints

  // Index of the link or joint with that name, or -1.
  int linkIndex(const std::string& name) const;
  int jointIndex(const std::string& name) const;
  // Actuated joint indices in q order (q_index 0..nq-1).
  std::vector<int> actuatedJoints() const;
  // Actuated joints on the path from the root to `link`, root first (q order along the chain).
  std::vector<int> chainJoints(int link) const;
  // Total mass of all links (kg).
  double totalMass() const;
};

}  // namespace feedsim
