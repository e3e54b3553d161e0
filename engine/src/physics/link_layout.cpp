#include "physics/link_layout.hpp"

#include <string>

#include <Eigen/Eigenvalues>

#include "physics/shapes.hpp"

namespace feedsim::physics {

ComFrame comFrame(const Inertial& in) {
  ComFrame f;
  if (in.mass <= 0.0) return f;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(in.inertia);
  Eigen::Matrix3d R = es.eigenvectors();
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  f.T_link_com = in.T_link_inertial;
  f.T_link_com.linear() = in.T_link_inertial.linear() * R;
  f.moments = es.eigenvalues().cwiseMax(0.0);
  return f;
}

Result<LinkLayout> linkLayout(const RobotModel& m, bool merge_fixed) {
  const size_t n = m.links.size();
  LinkLayout L;
  L.body_of.assign(n, 0);
  L.bt_link.assign(n, -1);
  L.com.resize(n);
  L.mass.assign(n, 0.0);
  std::vector<Eigen::Isometry3d> T_body_link(n, Eigen::Isometry3d::Identity());  // link frame in its body's URDF frame
  L.bodies.push_back(0);
  for (size_t i = 1; i < n; ++i) {
    const Joint& j = m.joints[static_cast<size_t>(m.links[i].parent_joint)];
    const size_t p = static_cast<size_t>(j.parent_link);
    if (p >= i) return Error{"link '" + m.links[i].name + "' comes before its parent '" + m.links[p].name + "'"};
    if (merge_fixed && j.type == JointType::Fixed) {
      L.body_of[i] = L.body_of[p];
      T_body_link[i] = T_body_link[p] * j.T_parent_joint;
    } else {
      L.body_of[i] = static_cast<int>(i);
      L.bt_link[i] = static_cast<int>(L.bodies.size()) - 1;
      L.bodies.push_back(static_cast<int>(i));
    }
  }
  for (size_t i = 1; i < n; ++i) L.bt_link[i] = L.bt_link[static_cast<size_t>(L.body_of[i])];

  // Each body's mass, centre of mass and inertia (about it, in the body link's axes) from its members.
  for (int b : L.bodies) {
    const size_t bi = static_cast<size_t>(b);
    Inertial sum;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    int members = 0;
    for (size_t k = 0; k < n; ++k) {
      if (L.body_of[k] != b) continue;
      ++members;
      sum.mass += m.links[k].inertial.mass;
      moment += m.links[k].inertial.mass * (T_body_link[k] * m.links[k].inertial.T_link_inertial).translation();
    }
    L.mass[bi] = sum.mass;
    if (members == 1 || sum.mass <= 0.0) {  // nothing merged into it: its own inertial, exactly
      L.com[bi] = comFrame(m.links[bi].inertial);
      continue;
    }
    const Eigen::Vector3d c = moment / sum.mass;
    for (size_t k = 0; k < n; ++k) {
      if (L.body_of[k] != b) continue;
      const Inertial& in = m.links[k].inertial;
      const Eigen::Isometry3d T = T_body_link[k] * in.T_link_inertial;
      const Eigen::Vector3d d = T.translation() - c;
      sum.inertia += T.linear() * in.inertia * T.linear().transpose() +
                     in.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    sum.T_link_inertial = Eigen::Translation3d(c) * Eigen::Isometry3d::Identity();
    L.com[bi] = comFrame(sum);
  }
  L.T_com_link.resize(n);
  for (size_t k = 0; k < n; ++k)
    L.T_com_link[k] = L.com[static_cast<size_t>(L.body_of[k])].T_link_com.inverse() * T_body_link[k];
  return L;
}

std::unique_ptr<btMultiBody> buildMultiBody(const RobotModel& m, const LinkLayout& L, const Eigen::Isometry3d& T_world_root) {
  const int n = L.btLinks();
  const ComFrame& base = L.com[0];
  auto body = std::make_unique<btMultiBody>(n, L.mass[0], bt(base.moments), true, false);
  body->setBaseWorldTransform(toBt(T_world_root * base.T_link_com));
  for (int li = 0; li < n; ++li) {
    const size_t i = static_cast<size_t>(L.bodies[static_cast<size_t>(li) + 1]);
    const Joint& j = m.joints[static_cast<size_t>(m.links[i].parent_joint)];
    const size_t pl = static_cast<size_t>(j.parent_link);
    const ComFrame& cc = L.com[i];
    // Joint frame in the parent body's COM frame, and the child's COM frame in the joint frame.
    const Eigen::Isometry3d A = L.T_com_link[pl] * j.T_parent_joint;
    const Eigen::Isometry3d& B = cc.T_link_com;
    const btQuaternion rotParentToThis = btQuat((A.linear() * B.linear()).transpose());
    const btVector3 parentComToPivot = bt(A.translation());
    const btVector3 pivotToCom = bt(B.linear().transpose() * B.translation());
    const btVector3 axis = bt(B.linear().transpose() * j.axis);
    const int parent = L.bt_link[pl];
    const double mass = L.mass[i];
    switch (j.type) {
      case JointType::Fixed:  // only when fixed links are not merged
        body->setupFixed(li, mass, bt(cc.moments), parent, rotParentToThis, parentComToPivot, pivotToCom);
        break;
      case JointType::Revolute:
      case JointType::Continuous:
        body->setupRevolute(li, mass, bt(cc.moments), parent, rotParentToThis, axis, parentComToPivot, pivotToCom, true);
        break;
      case JointType::Prismatic:
        body->setupPrismatic(li, mass, bt(cc.moments), parent, rotParentToThis, axis, parentComToPivot, pivotToCom, true);
        break;
    }
  }
  body->finalizeMultiDof();
  return body;
}

}  // namespace feedsim::physics
