// Forward kinematics and Jacobians on a RobotModel, in Eigen (Pinocchio style: free functions
// over (model, data)). Frames: poses are of URDF link frames relative to the root link frame
// (`T_root_link`); q in the model's q order (RobotModel::actuatedJoints()), rad or m.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "feedsim/error.hpp"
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

// Joint torques that cancel gravity (size nq, N m or N): -sum over links of J_com^T m g, with
// g_root the gravity vector in the root frame (m/s^2). Needs data from forwardKinematics.
Eigen::VectorXd gravityTorques(const RobotModel& model, const KinematicsData& data, const Eigen::Vector3d& g_root);

}  // namespace feedsim

namespace feedsim {

// Inverse kinematics options (damped least squares on the geometric Jacobian).
struct IkOptions {
  double position_tolerance = 1e-5;     // m
  double orientation_tolerance = 1e-4;  // rad
  int max_iterations = 300;
  double damping = 1e-3;                // DLS damping lambda (m or rad)
  double max_step = 0.2;                // largest joint change per iteration (rad or m)
  bool orientation = true;              // false: position only
};

// Joint positions putting `link`'s frame (with point offset T_link_frame) at T_root_target,
// starting from q0 and respecting position limits. Error when the target is not reached within
// tolerance, with the remaining position and orientation error in the message.
Result<Eigen::VectorXd> solveIk(const RobotModel& model, int link, const Eigen::Isometry3d& T_root_target,
                                const Eigen::VectorXd& q0, const IkOptions& options = {},
                                const Eigen::Isometry3d& T_link_frame = Eigen::Isometry3d::Identity());

}  // namespace feedsim

namespace feedsim {

// solveIk from q0, then from q0 with joint rotations of a fixed, deterministic set of seeds
// (first joint in steps of 45 deg, fourth in steps of 90 deg, last by 180 deg) until one reaches
// the target. Same errors as solveIk (the best attempt's).
Result<Eigen::VectorXd> solveIkMultiStart(const RobotModel& model, int link, const Eigen::Isometry3d& T_root_target,
                                          const Eigen::VectorXd& q0, const IkOptions& options = {},
                                          const Eigen::Isometry3d& T_link_frame = Eigen::Isometry3d::Identity());

}  // namespace feedsim
