// The food's contact material rule (engine/src/physics/contact_material.cpp): no spinning
// resistance against a robot link, everything else as Bullet combined it.
#include <gtest/gtest.h>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include "physics/contact_material.hpp"

namespace feedsim {
namespace {

struct ContactMaterial : ::testing::Test {
  btSphereShape sphere{0.003};
  btBoxShape box{btVector3(0.1, 0.1, 0.01)};
  btRigidBody food{btRigidBody::btRigidBodyConstructionInfo(2e-4, nullptr, &sphere)};
  btCollisionObject plate;
  btMultiBody arm{1, 1.0, btVector3(1, 1, 1), true, false};
  btMultiBodyLinkCollider link{&arm, 0};

  btManifoldPoint touch(btCollisionObject* other, bool food_first) {
    btManifoldPoint cp;
    cp.m_combinedFriction = 0.45;
    cp.m_combinedRollingFriction = 4e-6;
    cp.m_combinedSpinningFriction = 4e-6;
    const btTransform I = btTransform::getIdentity();
    btCollisionObjectWrapper f(nullptr, &sphere, &food, I, -1, -1), o(nullptr, &box, other, I, -1, 3);
    EXPECT_TRUE(food_first ? physics::contactMaterial(cp, &f, -1, -1, &o, -1, 3)
                           : physics::contactMaterial(cp, &o, -1, 3, &f, -1, -1));
    return cp;
  }
};

TEST_F(ContactMaterial, FoodOnALinkLosesOnlyItsSpinningResistance) {
  for (bool food_first : {true, false}) {
    const btManifoldPoint cp = touch(&link, food_first);
    EXPECT_EQ(cp.m_combinedSpinningFriction, 0.0);
    EXPECT_EQ(cp.m_combinedRollingFriction, 4e-6);
    EXPECT_EQ(cp.m_combinedFriction, 0.45);
  }
}

TEST_F(ContactMaterial, FoodOnThePlateOrOnFoodKeepsIt) {
  plate.setCollisionShape(&box);
  for (bool food_first : {true, false}) {
    EXPECT_EQ(touch(&plate, food_first).m_combinedSpinningFriction, 4e-6);
    EXPECT_EQ(touch(&food, food_first).m_combinedSpinningFriction, 4e-6);
  }
}

}  // namespace
}  // namespace feedsim
