#include "feedsim/dh.hpp"

#include <cmath>

namespace feedsim {

std::vector<DhJoint> jaco2j2n6s300Dh() {
  const double pi = M_PI;
  const double D1 = 0.2755, D2 = 0.41, D3 = 0.2073, e2 = 0.0098, D4 = 0.0741, D5 = 0.0741, D6 = 0.160;
  const double aa = pi / 6.0, sa = std::sin(aa), s2a = std::sin(2.0 * aa);
  const double d4b = D3 + sa / s2a * D4, d5b = sa / s2a * (D4 + D5), d6b = sa / s2a * D5 + D6;
  return {
      {0.0, D1, pi / 2, -1.0, 0.0},
      {D2, 0.0, pi, 1.0, -pi / 2},
      {0.0, -e2, pi / 2, 1.0, pi / 2},
      {0.0, -d4b, 2.0 * aa, 1.0, 0.0},
      {0.0, -d5b, 2.0 * aa, 1.0, -pi},
      {0.0, -d6b, pi, 1.0, pi / 2},
  };
}

Eigen::Isometry3d dhStep(const DhJoint& j, double theta) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  T.translate(Eigen::Vector3d(0, 0, j.d));
  T.translate(Eigen::Vector3d(j.a, 0, 0));
  T.rotate(Eigen::AngleAxisd(j.alpha, Eigen::Vector3d::UnitX()));
  return T;
}

Eigen::Isometry3d dhForward(const std::vector<DhJoint>& chain, const Eigen::VectorXd& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (size_t i = 0; i < chain.size(); ++i)
    T = T * dhStep(chain[i], chain[i].sign * q[static_cast<Eigen::Index>(i)] + chain[i].offset);
  return T;
}

}  // namespace feedsim
