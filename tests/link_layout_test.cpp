// How URDF links become Bullet links (engine/src/physics/link_layout.cpp): with fixed links merged
// into their parents the JACO2 is one Bullet link per moving joint, every URDF link sits where
// the model puts it, and the arm's joint-space inertia is the same as with a Bullet link per URDF
// link (so the merged arm is the same machine, with fewer links for each contact row to walk).
#include <gtest/gtest.h>

#include "feedsim/kinematics.hpp"
#include "feedsim/urdf.hpp"
#include "physics/link_layout.hpp"
#include "test_util.hpp"

namespace feedsim {
namespace {

struct LinkLayoutTest : ::testing::Test {
  RobotModel model = loadUrdfFile(test::kOurUrdf).value();

  // M⁻¹ of the arm at q (N m → rad/s²), column k for joint k: one step of the articulated-body
  // algorithm from rest, without gravity, under a unit torque on joint k.
  Eigen::MatrixXd inverseInertia(const physics::LinkLayout& L, const Eigen::VectorXd& q) {
    Eigen::MatrixXd Minv(model.nq, model.nq);
    for (int k = 0; k < model.nq; ++k) {
      std::unique_ptr<btMultiBody> mb = physics::buildMultiBody(model, L, Eigen::Isometry3d::Identity());
      std::vector<int> joint_link(static_cast<size_t>(model.nq), -1);
      for (size_t i = 1; i < model.links.size(); ++i) {
        const Joint& j = model.joints[static_cast<size_t>(model.links[i].parent_joint)];
        if (j.q_index < 0) continue;
        joint_link[static_cast<size_t>(j.q_index)] = L.bt_link[i];
        mb->setJointPos(L.bt_link[i], q[j.q_index]);
      }
      mb->clearForcesAndTorques();
      mb->addJointTorque(joint_link[static_cast<size_t>(k)], 1.0);
      btAlignedObjectArray<btScalar> r;
      btAlignedObjectArray<btVector3> v;
      btAlignedObjectArray<btMatrix3x3> m;
      mb->computeAccelerationsArticulatedBodyAlgorithmMultiDof(1.0, r, v, m, false, false, false);
      for (int c = 0; c < model.nq; ++c) Minv(c, k) = mb->getJointVel(joint_link[static_cast<size_t>(c)]);
    }
    return Minv;
  }
};

TEST_F(LinkLayoutTest, FixedLinksRideOnTheirMovingParent) {
  const physics::LinkLayout merged = physics::linkLayout(model, true).value(), every = physics::linkLayout(model, false).value();
  EXPECT_EQ(merged.btLinks(), model.nq);
  EXPECT_EQ(every.btLinks(), static_cast<int>(model.links.size()) - 1);
  const int l6 = model.linkIndex("j2n6s300_link_6");
  for (const char* name : {"j2n6s300_end_effector", "tool_holder", "spoon", "spoon_tip", "pusher", "pusher_tip"}) {
    const size_t l = static_cast<size_t>(model.linkIndex(name));
    EXPECT_EQ(merged.body_of[l], l6) << name;
    EXPECT_EQ(every.body_of[l], static_cast<int>(l)) << name;
  }
  // The masses add up; each link's frame in its body's COM frame is where the model puts it.
  double total = 0.0, total_every = 0.0;
  for (int b : merged.bodies) total += merged.mass[static_cast<size_t>(b)];
  for (int b : every.bodies) total_every += every.mass[static_cast<size_t>(b)];
  EXPECT_NEAR(total, total_every, 1e-12);
  KinematicsData kin;
  forwardKinematics(model, Eigen::VectorXd::Constant(model.nq, 0.4), kin);
  for (size_t l = 0; l < model.links.size(); ++l) {
    const size_t b = static_cast<size_t>(merged.body_of[l]);
    const Eigen::Isometry3d T_root_com = kin.T_root_link[b] * merged.com[b].T_link_com;
    EXPECT_LT(((T_root_com * merged.T_com_link[l]).matrix() - kin.T_root_link[l].matrix()).norm(), 1e-12) << model.links[l].name;
  }
}

TEST_F(LinkLayoutTest, TheMergedArmHasTheSameJointSpaceInertia) {
  const physics::LinkLayout merged = physics::linkLayout(model, true).value(), every = physics::linkLayout(model, false).value();
  Eigen::VectorXd q(6);
  for (const Eigen::VectorXd& at : {Eigen::VectorXd(Eigen::VectorXd::Constant(6, 0.3)),
                                    Eigen::VectorXd((q << 4.80, 2.92, 1.00, 4.19, 1.44, 1.31).finished())}) {
    const Eigen::MatrixXd a = inverseInertia(merged, at), b = inverseInertia(every, at);
    EXPECT_LT((a - b).norm(), 1e-9 * b.norm()) << "merged\n" << a << "\nevery link\n" << b;
  }
}

// Bullet needs each link after its parent; a model in another order is refused, not built wrong.
TEST_F(LinkLayoutTest, ALinkBeforeItsParentIsAnError) {
  RobotModel bad;
  bad.name = "bad";
  bad.links.resize(3);
  bad.links[0].name = "root";
  bad.links[1].name = "hand";
  bad.links[2].name = "arm";
  bad.joints.resize(2);
  bad.joints[0].parent_link = 2;  // hand hangs on arm, which comes after it
  bad.joints[0].child_link = 1;
  bad.joints[1].parent_link = 0;
  bad.joints[1].child_link = 2;
  bad.links[1].parent_joint = 0;
  bad.links[2].parent_joint = 1;
  for (bool merge : {true, false}) {
    const auto L = physics::linkLayout(bad, merge);
    ASSERT_FALSE(L);
    EXPECT_EQ(L.error().message, "link 'hand' comes before its parent 'arm'");
  }
}

}  // namespace
}  // namespace feedsim
