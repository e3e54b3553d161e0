// Joint-space paths of the tip (feedsim/joint_path.hpp).
#include "feedsim/joint_path.hpp"

#include <algorithm>
#include <cmath>

#include "feedsim/kinematics.hpp"

namespace feedsim::motion {
namespace {

class JointPath : public Path {
 public:
  JointPath(const RobotModel& model, int link, const Eigen::Isometry3d& T_world_root, const Eigen::VectorXd& q0,
            const Eigen::VectorXd& q1)
      : model_(model), link_(link), T_world_root_(T_world_root), q0_(q0), dq_(q1 - q0) {}
  PathPoint at(double u) const override {
    u = std::clamp(u, 0.0, 1.0);
    KinematicsData data;
    forwardKinematics(model_, q0_ + u * dq_, data);
    const Eigen::MatrixXd J = jacobian(model_, data, link_);
    const Eigen::Matrix3d& R = T_world_root_.linear();
    PathPoint pt;
    pt.T = T_world_root_ * data.T_root_link[static_cast<size_t>(link_)];
    pt.dp = R * (J.topRows<3>() * dq_);
    pt.dw = R * (J.bottomRows<3>() * dq_);
    return pt;
  }
  double length() const override { return 1.0; }

 private:
  const RobotModel& model_;
  int link_;
  Eigen::Isometry3d T_world_root_;
  Eigen::VectorXd q0_, dq_;
};

}  // namespace

std::unique_ptr<Path> jointPath(const RobotModel& model, int link, const Eigen::Isometry3d& T_world_root,
                                const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
  return std::make_unique<JointPath>(model, link, T_world_root, q0, q1);
}

Eigen::VectorXd nearestEquivalent(const RobotModel& model, const Eigen::VectorXd& q0, Eigen::VectorXd q1) {
  const std::vector<int> actuated = model.actuatedJoints();
  for (int k = 0; k < model.nq; ++k) {
    const Joint& j = model.joints[static_cast<size_t>(actuated[static_cast<size_t>(k)])];
    if (j.limited || (j.type != JointType::Revolute && j.type != JointType::Continuous)) continue;
    q1[k] = q0[k] + std::remainder(q1[k] - q0[k], 2.0 * M_PI);
  }
  return q1;
}

double jointPathRateLimit(const RobotModel& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, double share) {
  const std::vector<int> actuated = model.actuatedJoints();
  double rate = 1e9;
  for (int k = 0; k < model.nq; ++k) {
    const Joint& j = model.joints[static_cast<size_t>(actuated[static_cast<size_t>(k)])];
    const double d = std::abs(q1[k] - q0[k]);
    if (j.velocity > 0.0 && d > 1e-12) rate = std::min(rate, share * j.velocity / d);
  }
  return rate;
}

}  // namespace feedsim::motion
