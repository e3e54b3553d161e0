// A wrist force-torque sensor (private to engine/src/physics; PhysicsWorld::addWrenchSensor): the
// contact impulses, normal and friction, on a set of a robot's links, summed each physics step as
// a world-frame wrench impulse about a frame's origin, and read as their sum over the last sensor
// period divided by it (docs/report.md § Forces).
#pragma once

#include <deque>
#include <functional>
#include <utility>
#include <vector>

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <Eigen/Core>

namespace feedsim::physics {

class WrenchSensor {
 public:
  // `sensed`: by URDF link index, whether its contacts count.
  WrenchSensor(int frame, std::vector<bool> sensed) : frame_(frame), sensed_(std::move(sensed)) {}
  int frame() const { return frame_; }

  // After a step of `dt` ending at `t`: the step's impulses on the sensed links. `linkOf` gives
  // the URDF link of the robot a collision object stands for (-1: none); `origin` is the frame's
  // origin in the world now (m). `manifolds`: the world's manifolds not within one contact group
  // (GroupDispatcher::crossGroupManifolds: a link is in none).
  void sense(const std::vector<btPersistentManifold*>& manifolds, const std::function<int(const btCollisionObject*)>& linkOf,
             const Eigen::Vector3d& origin, double t, double dt, double period);
  // The impulses of the last period / the period: {force (N), torque (N m)}, world frame.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> reading(double period) const;

 private:
  int frame_;
  std::vector<bool> sensed_;
  std::deque<std::pair<double, Eigen::Matrix<double, 6, 1>>> steps_;  // {step end (s), world impulse wrench (N s, N m s)}
};

}  // namespace feedsim::physics
