// A path of the tip that is a straight line in joint space: the arm's joints move from q0 to q1
// together, each in proportion, and the tip follows the forward kinematics. Used for approaches
// that change the arm's configuration, which no straight line of the tip can (feeding_motions.hpp).
// Frames: world (z up); q in the model's q order (rad or m).
#pragma once

#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "feedsim/model.hpp"
#include "feedsim/motion.hpp"

namespace feedsim::motion {

// u in [0, 1]: T_world_tip(u) = T_world_root * T_root_link(q0 + u (q1 - q0)) of `link`, with dp/du
// and dw/du from the link's Jacobian times q1 - q0. `model` must outlive the path.
std::unique_ptr<Path> jointPath(const RobotModel& model, int link, const Eigen::Isometry3d& T_world_root,
                                const Eigen::VectorXd& q0, const Eigen::VectorXd& q1);

// q1 with every joint without position limits (continuous) turned by whole turns to lie within
// pi of q0: the same configuration, reached by the shorter way round.
Eigen::VectorXd nearestEquivalent(const RobotModel& model, const Eigen::VectorXd& q0, Eigen::VectorXd q1);

// The largest du/dt (1/s) at which no joint of a joint path from q0 to q1 passes `share` of its
// velocity limit (joints without one give no bound; 1e9 when none bounds it).
double jointPathRateLimit(const RobotModel& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, double share);

}  // namespace feedsim::motion
