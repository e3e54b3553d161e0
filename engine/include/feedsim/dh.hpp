// Classic Denavit-Hartenberg chains: T_{i-1,i} = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i) with
// theta_i = sign_i * q_i + offset_i. Units: m, rad. Used to check models and to write our URDF.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace feedsim {

struct DhJoint {
  double a = 0.0;       // link length along x_i (m)
  double d = 0.0;       // link offset along z_{i-1} (m)
  double alpha = 0.0;   // link twist about x_i (rad)
  double sign = 1.0;    // +1 or -1: direction of q relative to theta
  double offset = 0.0;  // theta at q = 0 (rad)
};

// Kinova JACO2 j2n6s300 (6 DOF, 60-degree wrist) from Kinova's published DH table:
// D1=0.2755, D2=0.41, D3=0.2073, e2=0.0098, D4=D5=0.0741, D6=0.160 m, aa=30 deg.
std::vector<DhJoint> jaco2j2n6s300Dh();

// Pose of DH frame n (the end effector) in DH frame 0 (the base) for q (size = chain size).
Eigen::Isometry3d dhForward(const std::vector<DhJoint>& chain, const Eigen::VectorXd& q);

// One DH step at angle theta: Rz(theta) Tz(d) Tx(a) Rx(alpha).
Eigen::Isometry3d dhStep(const DhJoint& j, double theta);

}  // namespace feedsim
