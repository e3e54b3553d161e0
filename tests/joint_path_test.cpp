// Joint-space paths of the tip (feedsim/joint_path.hpp): the pose is the forward kinematics of the
// joints in proportion, its derivatives match the pose's change, continuous joints go the short
// way round, and the joints' velocity limits bound the rate.
#include <gtest/gtest.h>

#include <cmath>

#include "feedsim/joint_path.hpp"
#include "feedsim/kinematics.hpp"
#include "feedsim/urdf.hpp"
#include "test_util.hpp"

namespace feedsim {
namespace {

RobotModel ourArm() {
  auto m = loadUrdfFile(test::kOurUrdf);
  if (!m) throw std::runtime_error(m.error().message);
  return std::move(m.value());
}

TEST(JointPath, ThePoseIsTheJointsInProportionAndItsDerivativesItsChange) {
  const RobotModel model = ourArm();
  const int tip = model.linkIndex("spoon_tip");
  ASSERT_GE(tip, 0);
  Eigen::VectorXd q0(6), q1(6);
  q0 << 4.8, 2.9, 1.0, 4.2, 1.4, 1.3;
  q1 << 3.9, 3.6, 1.6, 2.0, 2.1, 4.4;
  Eigen::Isometry3d T_world_root = Eigen::Isometry3d::Identity();
  T_world_root.translation() << 0.25, -0.5, 0.72;
  T_world_root.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto path = motion::jointPath(model, tip, T_world_root, q0, q1);
  ASSERT_EQ(path->length(), 1.0);
  KinematicsData data;
  for (double u : {0.0, 0.37, 1.0}) {
    forwardKinematics(model, q0 + u * (q1 - q0), data);
    const Eigen::Isometry3d want = T_world_root * data.T_root_link[static_cast<size_t>(tip)];
    EXPECT_LE((path->at(u).T.translation() - want.translation()).norm(), 1e-12) << u;
    EXPECT_LE(Eigen::AngleAxisd(path->at(u).T.linear().transpose() * want.linear()).angle(), 1e-12) << u;
  }
  const double h = 1e-6, u = 0.5;
  const motion::PathPoint a = path->at(u - h), b = path->at(u + h), m = path->at(u);
  EXPECT_LE((m.dp - (b.T.translation() - a.T.translation()) / (2 * h)).norm(), 1e-6);
  const Eigen::AngleAxisd turn(b.T.linear() * a.T.linear().transpose());
  EXPECT_LE((m.dw - turn.axis() * turn.angle() / (2 * h)).norm(), 1e-6);
  EXPECT_EQ(path->at(-1.0).T.translation(), path->at(0.0).T.translation()) << "u is clamped to [0, 1]";
}

TEST(JointPath, ContinuousJointsGoTheShortWayRoundAndLimitedOnesAsThey) {
  const RobotModel model = ourArm();
  Eigen::VectorXd q0(6), q1(6);
  q0 << 0.1, 2.0, 1.0, 0.2, 3.0, -3.0;
  q1 << 6.2, 5.0, 5.5, 0.2 + 4 * M_PI, 3.0 - 2 * M_PI + 0.1, 3.0;
  const Eigen::VectorXd q = motion::nearestEquivalent(model, q0, q1);
  EXPECT_NEAR(q[0], 6.2 - 2 * M_PI, 1e-12);  // continuous: -0.083 rad from 0.1, not +6.1
  EXPECT_EQ(q[1], 5.0);                      // joints 2 and 3 have position limits: as given
  EXPECT_EQ(q[2], 5.5);
  EXPECT_NEAR(q[3], 0.2, 1e-12);
  EXPECT_NEAR(q[4], 3.1, 1e-12);
  EXPECT_NEAR(q[5], 3.0 - 2 * M_PI, 1e-12);
}

TEST(JointPath, TheRateKeepsEveryJointWithinItsShareOfItsVelocityLimit) {
  const RobotModel model = ourArm();
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(6), q1 = Eigen::VectorXd::Zero(6);
  q1[0] = 2.0;  // 0.628 rad/s
  q1[5] = 1.0;  // 0.838 rad/s
  EXPECT_NEAR(motion::jointPathRateLimit(model, q0, q1, 0.9), 0.9 * 0.6283185307179586 / 2.0, 1e-12);
  q1[0] = 0.5;
  EXPECT_NEAR(motion::jointPathRateLimit(model, q0, q1, 0.9), 0.9 * 0.8377580409572781 / 1.0, 1e-12);
  EXPECT_EQ(motion::jointPathRateLimit(model, q0, q0, 0.9), 1e9) << "no joint moves: no bound";
}

}  // namespace
}  // namespace feedsim
