// Forward kinematics checked four ways (Pinocchio style: one algorithm against another):
// our URDF in Bullet vs Kinova's DH table, vs Kinova's own URDF through `feedsim fk`, and our
// Eigen FK vs the Bullet link poses.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <sstream>

#include "feedsim/dh.hpp"
#include "feedsim/kinematics.hpp"
#include "feedsim/physics.hpp"
#include "feedsim/urdf.hpp"
#include "test_util.hpp"

namespace feedsim {
namespace {

// 200 joint vectors: joints 2 and 3 inside Kinova's limits, the continuous ones over two turns.
std::vector<Eigen::VectorXd> randomArmConfigurations(int n = 200) {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> turn(-2 * M_PI, 2 * M_PI), j2(0.8203, 5.4629), j3(0.3316, 5.9516);
  std::vector<Eigen::VectorXd> out;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd q(6);
    q << turn(rng), j2(rng), j3(rng), turn(rng), turn(rng), turn(rng);
    out.push_back(q);
  }
  return out;
}

double angleBetween(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return Eigen::AngleAxisd(A.transpose() * B).angle();
}

struct OurArm {
  RobotModel model;
  PhysicsWorld world;
  RobotId robot;
  int base = -1, ee = -1;
  OurArm() {
    auto m = loadUrdfFile(test::kOurUrdf);
    if (!m) throw std::runtime_error(m.error().message);
    model = std::move(m.value());
    robot = world.addRobot(model, Eigen::Isometry3d::Identity()).value();
    base = model.linkIndex("j2n6s300_link_base");
    ee = model.linkIndex("j2n6s300_end_effector");
  }
  Eigen::Isometry3d bulletBaseToEe(const Eigen::VectorXd& q) {
    world.setJointPositions(robot, q);
    return world.linkPose(robot, base).inverse() * world.linkPose(robot, ee);
  }
};

TEST(Kinematics, OurUrdfInBulletEqualsKinovaDhTable) {
  OurArm arm;
  ASSERT_EQ(arm.model.nq, 6);
  const std::vector<DhJoint> dh = jaco2j2n6s300Dh();
  double worst_p = 0, worst_r = 0;
  for (const auto& q : randomArmConfigurations()) {
    const Eigen::Isometry3d T = arm.bulletBaseToEe(q), D = dhForward(dh, q);
    worst_p = std::max(worst_p, (T.translation() - D.translation()).norm());
    worst_r = std::max(worst_r, angleBetween(T.linear(), D.linear()));
  }
  EXPECT_LT(worst_p, 1e-4) << "position (m)";
  EXPECT_LT(worst_r, 1e-3) << "rotation (rad)";
  // Our URDF is written from the DH table itself: far better than the tolerance.
  EXPECT_LT(worst_p, 1e-9);
  EXPECT_LT(worst_r, 1e-9);
}

// Parses {"position":[x,y,z],"quaternion":[x,y,z,w]} lines.
std::vector<Eigen::Isometry3d> parsePoses(const std::string& text) {
  std::vector<Eigen::Isometry3d> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    double p[3], q[4];
    const size_t a = line.find("\"position\":["), b = line.find("\"quaternion\":[");
    if (a == std::string::npos || b == std::string::npos) continue;
    if (std::sscanf(line.c_str() + a, "\"position\":[%lf,%lf,%lf]", &p[0], &p[1], &p[2]) != 3) continue;
    if (std::sscanf(line.c_str() + b, "\"quaternion\":[%lf,%lf,%lf,%lf]", &q[0], &q[1], &q[2], &q[3]) != 4) continue;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
    T.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    out.push_back(T);
  }
  return out;
}

std::string qArgs(const std::vector<Eigen::VectorXd>& qs) {
  std::string s;
  char buf[64];
  for (const auto& q : qs) {
    s += " --q ";
    for (int i = 0; i < q.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%s%.17g", i ? "," : "", q[i]);
      s += buf;
    }
  }
  return s;
}

TEST(Kinematics, OurUrdfEqualsKinovasOwnUrdfThroughFeedsimFk) {
  FEEDSIM_REQUIRE_KINOVA_FIXTURE();
  const auto qs = randomArmConfigurations();
  const std::string common = " --link j2n6s300_end_effector --relative-to j2n6s300_link_base --json" + qArgs(qs);
  const auto kinova = test::run("feedsim", "fk " + test::kinovaUrdf() + " --package-path " + test::kinovaFixture() + common);
  ASSERT_EQ(kinova.exit_code, 0) << kinova.err;
  const auto ours = test::run("feedsim", std::string("fk ") + test::kOurUrdf + common);
  ASSERT_EQ(ours.exit_code, 0) << ours.err;
  const auto K = parsePoses(kinova.out), O = parsePoses(ours.out);
  ASSERT_EQ(K.size(), qs.size());
  ASSERT_EQ(O.size(), qs.size());
  OurArm arm;
  double worst_p = 0, worst_r = 0;
  for (size_t k = 0; k < qs.size(); ++k) {
    worst_p = std::max(worst_p, (K[k].translation() - O[k].translation()).norm());
    worst_r = std::max(worst_r, angleBetween(K[k].linear(), O[k].linear()));
    // The CLI prints what the engine computes.
    EXPECT_LT((O[k].translation() - arm.bulletBaseToEe(qs[k]).translation()).norm(), 1e-12);
  }
  EXPECT_LT(worst_p, 1e-4) << "position (m)";
  EXPECT_LT(worst_r, 1e-3) << "rotation (rad)";
  // Kinova's URDF rounds offsets (e.g. 0.0114 for e2 + ...), so it is not exact.
  EXPECT_GT(worst_p, 1e-7);
}

void expectEigenFkMatchesBullet(const RobotModel& model, int nq_random, std::mt19937& rng) {
  PhysicsWorld world;
  Eigen::Isometry3d T_world_root = Eigen::Isometry3d::Identity();
  T_world_root.translate(Eigen::Vector3d(0.3, -0.2, 0.7));
  T_world_root.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  const RobotId robot = world.addRobot(model, T_world_root).value();
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  KinematicsData data;
  double worst_p = 0, worst_r = 0;
  for (int k = 0; k < nq_random; ++k) {
    Eigen::VectorXd q(model.nq);
    for (int i = 0; i < model.nq; ++i) q[i] = u(rng);
    world.setJointPositions(robot, q);
    forwardKinematics(model, q, data);
    for (size_t l = 0; l < model.links.size(); ++l) {
      const Eigen::Isometry3d B = world.linkPose(robot, static_cast<int>(l)), E = T_world_root * data.T_root_link[l];
      worst_p = std::max(worst_p, (B.translation() - E.translation()).norm());
      worst_r = std::max(worst_r, angleBetween(B.linear(), E.linear()));
    }
    EXPECT_TRUE(world.jointPositions(robot).isApprox(q, 1e-15));
  }
  EXPECT_LT(worst_p, 1e-9) << model.name << ": position (m)";
  EXPECT_LT(worst_r, 1e-9) << model.name << ": rotation (rad)";
}

TEST(Kinematics, EigenFkMatchesBulletLinkPosesOnOurArm) {
  OurArm arm;
  std::mt19937 rng(7);
  expectEigenFkMatchesBullet(arm.model, 200, rng);
}

TEST(Kinematics, EigenFkMatchesBulletLinkPosesOnKinovasTree) {
  FEEDSIM_REQUIRE_KINOVA_FIXTURE();
  UrdfOptions opt;
  opt.packages.dirs = {test::kinovaFixture()};
  opt.load_meshes = false;
  auto m = loadUrdfFile(test::kinovaUrdf(), opt);
  ASSERT_TRUE(m) << m.error().message;
  ASSERT_EQ(m->nq, 12);  // 6 arm joints and 6 finger joints
  std::mt19937 rng(11);
  expectEigenFkMatchesBullet(m.value(), 50, rng);
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  OurArm arm;
  const RobotModel& m = arm.model;
  const int tip = m.linkIndex("spoon_tip");
  ASSERT_GE(tip, 0);
  Eigen::VectorXd q(6);
  q << 0.3, 2.9, 1.2, -0.7, 1.9, 0.4;
  KinematicsData d0, d1;
  forwardKinematics(m, q, d0);
  const Eigen::MatrixXd J = jacobian(m, d0, tip);
  const double h = 1e-7;
  for (int i = 0; i < 6; ++i) {
    Eigen::VectorXd qh = q;
    qh[i] += h;
    forwardKinematics(m, qh, d1);
    const Eigen::Vector3d v = (d1.T_root_link[tip].translation() - d0.T_root_link[tip].translation()) / h;
    const Eigen::AngleAxisd w(d0.T_root_link[tip].linear().transpose() * d1.T_root_link[tip].linear());
    const Eigen::Vector3d omega = d0.T_root_link[tip].linear() * (w.axis() * w.angle() / h);
    EXPECT_LT((J.block<3, 1>(0, i) - v).norm(), 1e-6) << "joint " << i;
    EXPECT_LT((J.block<3, 1>(3, i) - omega).norm(), 1e-6) << "joint " << i;
  }
}

}  // namespace
}  // namespace feedsim
