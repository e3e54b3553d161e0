#include "feedsim/kinematics.hpp"

namespace feedsim {

Eigen::Isometry3d jointMotion(const Joint& j, double qj) {
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  switch (j.type) {
    case JointType::Revolute:
    case JointType::Continuous: M.linear() = Eigen::AngleAxisd(qj, j.axis).toRotationMatrix(); break;
    case JointType::Prismatic: M.translation() = qj * j.axis; break;
    case JointType::Fixed: break;
  }
  return M;
}

void forwardKinematics(const RobotModel& model, const Eigen::VectorXd& q, KinematicsData& data) {
  data.T_root_link.resize(model.links.size());
  data.T_root_link[0] = Eigen::Isometry3d::Identity();
  for (size_t i = 1; i < model.links.size(); ++i) {
    const Joint& j = model.joints[static_cast<size_t>(model.links[i].parent_joint)];
    const double qj = j.q_index >= 0 ? q[j.q_index] : 0.0;
    data.T_root_link[i] = data.T_root_link[static_cast<size_t>(j.parent_link)] * j.T_parent_joint * jointMotion(j, qj);
  }
}

Eigen::MatrixXd jacobian(const RobotModel& model, const KinematicsData& data, int link,
                         const Eigen::Vector3d& p_link) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, model.nq);
  const Eigen::Vector3d p = data.T_root_link[static_cast<size_t>(link)] * p_link;
  for (int l = link; model.links[static_cast<size_t>(l)].parent_joint >= 0;) {
    const Joint& j = model.joints[static_cast<size_t>(model.links[static_cast<size_t>(l)].parent_joint)];
    if (j.q_index >= 0) {
      // The joint frame is the child link frame; its axis is the same at any q.
      const Eigen::Isometry3d& T = data.T_root_link[static_cast<size_t>(l)];
      const Eigen::Vector3d axis = T.linear() * j.axis;
      if (j.type == JointType::Prismatic) {
        J.block<3, 1>(0, j.q_index) = axis;
      } else {
        J.block<3, 1>(0, j.q_index) = axis.cross(p - T.translation());
        J.block<3, 1>(3, j.q_index) = axis;
      }
    }
    l = j.parent_link;
  }
  return J;
}

}  // namespace feedsim
