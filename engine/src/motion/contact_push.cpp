// The within-tick force stop's test (motion/contact_push.hpp).
#include "motion/contact_push.hpp"

#include <algorithm>

namespace feedsim {

bool pushesInto(const Eigen::Vector3d& f, const Eigen::Vector3d& v, bool riding, double friction) {
  Eigen::Vector3d against = f;
  if (riding) {
    const double h = f.head<2>().norm();
    const double sliding = friction * std::max(0.0, f.z());
    against.head<2>() *= h > sliding ? (h - sliding) / h : 0.0;
  }
  return v.dot(against) < 0.0;
}

}  // namespace feedsim
