// Whether a command pushes into the contacts the wrist sensor feels (private to the motion
// layer; the controller's within-tick force stop, docs/motion.md §5.3 and §5.7).
#pragma once

#include <Eigen/Core>

namespace feedsim {

// True when the world velocity `v` (m/s) leads into the world force `f` (N) that the contacts
// exert on the tool. `riding`: the tool rides a surface under it (compliance); then the
// horizontal part of f up to `friction` times its upward part is the surface's sliding
// friction holding the tool back along its way, not something it pushes into.
bool pushesInto(const Eigen::Vector3d& f, const Eigen::Vector3d& v, bool riding, double friction);

}  // namespace feedsim
