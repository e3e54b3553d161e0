#include "feedsim/kinematics.hpp"

#include <algorithm>
#include <cmath>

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

Eigen::VectorXd gravityTorques(const RobotModel& model, const KinematicsData& data, const Eigen::Vector3d& g_root) {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nq);
  for (size_t l = 1; l < model.links.size(); ++l) {
    const Inertial& in = model.links[l].inertial;
    if (in.mass <= 0.0) continue;
    const Eigen::MatrixXd J = jacobian(model, data, static_cast<int>(l), in.T_link_inertial.translation());
    tau -= J.topRows<3>().transpose() * (in.mass * g_root);
  }
  return tau;
}

}  // namespace feedsim

namespace feedsim {

Result<Eigen::VectorXd> solveIk(const RobotModel& model, int link, const Eigen::Isometry3d& T_root_target,
                                const Eigen::VectorXd& q0, const IkOptions& opt,
                                const Eigen::Isometry3d& T_link_frame) {
  const Eigen::Matrix3d& R = T_root_target.linear();
  if (!(R.transpose() * R).isIdentity(1e-9) || R.determinant() < 0.0)
    return Error{"IK target orientation is not a rotation matrix (orthonormal, determinant +1)"};
  if (q0.size() != model.nq) return Error{"IK: q0 has " + std::to_string(q0.size()) + " values, the model " + std::to_string(model.nq)};
  Eigen::VectorXd q = q0;
  KinematicsData data;
  const std::vector<int> actuated = model.actuatedJoints();
  double ep = 0, eo = 0;
  for (int it = 0; it <= opt.max_iterations; ++it) {
    forwardKinematics(model, q, data);
    const Eigen::Isometry3d T = data.T_root_link[static_cast<size_t>(link)] * T_link_frame;
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = T_root_target.translation() - T.translation();
    const Eigen::AngleAxisd aa(T_root_target.linear() * T.linear().transpose());
    e.tail<3>() = opt.orientation ? Eigen::Vector3d(aa.axis() * aa.angle()) : Eigen::Vector3d::Zero();
    ep = e.head<3>().norm();
    eo = e.tail<3>().norm();
    if (ep <= opt.position_tolerance && eo <= opt.orientation_tolerance) return q;
    if (it == opt.max_iterations) break;
    Eigen::MatrixXd J = jacobian(model, data, link, T_link_frame.translation());
    if (!opt.orientation) J.bottomRows<3>().setZero();
    const Eigen::MatrixXd JJt = J * J.transpose() + opt.damping * opt.damping * Eigen::MatrixXd::Identity(6, 6);
    Eigen::VectorXd dq = J.transpose() * JJt.ldlt().solve(e);
    const double biggest = dq.cwiseAbs().maxCoeff();
    if (biggest > opt.max_step) dq *= opt.max_step / biggest;
    q += dq;
    for (int k = 0; k < model.nq; ++k) {
      const Joint& j = model.joints[static_cast<size_t>(actuated[static_cast<size_t>(k)])];
      if (j.limited) q[k] = std::clamp(q[k], j.lower, j.upper);
    }
  }
  return Error{"target out of reach for '" + model.links[static_cast<size_t>(link)].name + "': remaining error " +
               std::to_string(ep * 1000.0) + " mm, " + std::to_string(eo * 180.0 / M_PI) + " deg"};
}

}  // namespace feedsim

namespace feedsim {

Result<Eigen::VectorXd> solveIkMultiStart(const RobotModel& model, int link, const Eigen::Isometry3d& T_root_target,
                                          const Eigen::VectorXd& q0, const IkOptions& options,
                                          const Eigen::Isometry3d& T_link_frame) {
  Result<Eigen::VectorXd> first = solveIk(model, link, T_root_target, q0, options, T_link_frame);
  if (first || model.nq < 6) return first;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 4; ++b)
      for (int c = 0; c < 2; ++c) {
        if (a == 0 && b == 0 && c == 0) continue;
        Eigen::VectorXd seed = q0;
        seed[0] += a * M_PI / 4;
        seed[3] += b * M_PI / 2;
        seed[model.nq - 1] += c * M_PI;
        auto r = solveIk(model, link, T_root_target, seed, options, T_link_frame);
        if (r) return r;
      }
  return first;
}

}  // namespace feedsim
