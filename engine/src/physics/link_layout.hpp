// How a robot's URDF links become btMultiBody links (private to the engine). A link welded to
// its parent by a fixed joint moves with it, so it can be part of the parent's Bullet body: one
// Bullet link per moving joint instead of one per URDF link. Every contact row along the arm
// walks its Bullet links (the Jacobian and the response are linear in them): the JACO2 with its
// tool (6 moving joints, 6 fixed frames and tools) merged spends a third less on them
// (docs/performance.md §3).
#pragma once

#include <memory>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <Eigen/Geometry>

#include "feedsim/error.hpp"
#include "feedsim/model.hpp"

namespace feedsim::physics {

// Bullet places each body's frame at its centre of mass along the principal axes of inertia:
// T_link_com (in the URDF frame of the link that is the body) and the principal moments (kg m²).
struct ComFrame {
  Eigen::Isometry3d T_link_com = Eigen::Isometry3d::Identity();
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();
};

// The COM frame of one link's inertial (identity and no moments for a massless link).
ComFrame comFrame(const Inertial& in);

// The Bullet bodies of a robot model and where each URDF link sits on them.
struct LinkLayout {
  std::vector<int> body_of;     // per URDF link: the URDF link that is its Bullet body (0: the root)
  std::vector<int> bt_link;     // per URDF link: its body's btMultiBody link index (-1: the base)
  std::vector<Eigen::Isometry3d> T_com_link;  // per URDF link: its frame in its body's Bullet (COM) frame
  std::vector<int> bodies;      // the URDF links that are bodies, the root first, in Bullet link order
  std::vector<ComFrame> com;    // per URDF link that is a body (others: unused): its merged COM frame
  std::vector<double> mass;     // per URDF link that is a body: the merged mass (kg)
  int btLinks() const { return static_cast<int>(bodies.size()) - 1; }
};

// The layout of `m`: with `merge_fixed`, every link joined to its parent by a fixed joint is part
// of its parent's body (its mass and inertia added there); without, every URDF link is a body, as
// URDF importers do. An error when a link comes before its parent (the URDF loader orders them
// parents first; Bullet needs that order).
Result<LinkLayout> linkLayout(const RobotModel& m, bool merge_fixed);

// The fixed-base btMultiBody of `m` laid out as `L`, its root at T_world_root, joints at q = 0.
std::unique_ptr<btMultiBody> buildMultiBody(const RobotModel& m, const LinkLayout& L, const Eigen::Isometry3d& T_world_root);

}  // namespace feedsim::physics
