// URDF's roll-pitch-yaw angles (rad): R = Rz(yaw) * Ry(pitch) * Rx(roll), rotations about the
// fixed x, y, z axes. Used by scenes, URDF writing, profiles and the Lua arm bindings.
#pragma once

#include <Eigen/Core>

namespace feedsim {

// The rotation for rpy = (roll, pitch, yaw).
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy);
// (roll, pitch, yaw) of R, pitch in [-pi/2, pi/2]; at gimbal lock (|cos pitch| <= 1e-9) roll is
// 0 and the whole turn about z is put in yaw.
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& R);

}  // namespace feedsim
