// Forward kinematics and Jacobians on a RobotModel, in Eigen (Pinocchio style: free functions
// over (model, data)). Frames: poses are of URDF link frames relative to the root link frame
// (`T_root_link`); q in the model's q order (RobotModel::actuatedJoints()), rad or m.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "feedsim/model.hpp"

namespace feedsim {

// Per-evaluation kinematic state: one pose per link (same indexing as RobotModel::links).
struct KinematicsData {
  std::vector<Eigen::Isometry3d> T_root_link;  // link frame in the root link frame
};

// Motion of joint j at position qj: T_joint_child (rotation about / translation along the axis).
Eigen::Isometry3d jointMotion(const Joint& j, double qj);

// Computes every link pose for q (size model.nq).
void forwardKinematics(const RobotModel& model, const Eigen::VectorXd& q, KinematicsData& data);

// Geometric Jacobian (6 x nq; rows: linear velocity then angular velocity, root-frame axes) of
// the point `p_link` (in `link`'s frame) on `link`. Needs data from forwardKinematics at the same q.
Eigen::MatrixXd jacobian(const RobotModel& model, const KinematicsData& data, int link,
                         const Eigen::Vector3d& p_link = Eigen::Vector3d::Zero());

}  // namespace feedsim
